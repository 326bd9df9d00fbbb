// Where garcia-arena reads its data (robot model, arenas, scenarios, schemas, scripts), found at
// run time and never through a path compiled in. In order:
//  1. installed: beside the running program or library, <prefix>/bin/arena (or the Python
//     module under <prefix>/lib/...) -> <prefix>/share/garcia-arena;
//  2. $GARCIA_MODELS_DIR: a models directory (garcia.xml, arenas/) given by the user;
//  3. the build tree: a program inside the build tree it was built in reads the source tree
//     that tree was configured from (named by the tree's marker file, not by the binary).
#pragma once

#include <string>

namespace garcia {

struct DataLocation {
  std::string root;    // holds models/, scenarios/, schemas/, scripts/; "" for GARCIA_MODELS_DIR
  std::string models;  // garcia.xml and arenas/; "" when nothing was found
  std::string how;     // "installed", "GARCIA_MODELS_DIR", "build tree" or "" (none found)
  std::string looked;  // every place searched, for messages
};

DataLocation find_data();             // the search above; never throws
std::string models_dir_or_throw();    // find_data().models, else std::runtime_error saying what to do
std::string data_file(const std::string& relative);  // root/relative, "" without a root
const char* garcia_version();         // the project's version, e.g. "0.1.0"
std::string version_text();           // `arena --version`: version, data and models directories
                                      // (lines without a final newline)

}  // namespace garcia
