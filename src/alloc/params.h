// Reads an allocator's --param key=value pairs: typed, range-checked, unknown keys rejected.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "alloc/allocator.h"

namespace garcia::alloc {

// Splits "key=value" into `params`; throws std::invalid_argument without '=' or with an empty key.
void parse_param_assignment(const std::string& text, Params& params);

class ParamReader {
 public:
  ParamReader(const Params& params, std::string allocator)  // `allocator` names it in errors
      : params_(params), allocator_(std::move(allocator)) {}
  // Overwrites *out with the key's value if present; throws std::invalid_argument if the
  // value is not a finite number or lies outside [lo, hi].
  void get(const std::string& key, double* out, double lo, double hi);
  void get(const std::string& key, float* out, double lo, double hi);      // as double
  void get(const std::string& key, int* out, long long lo, long long hi);  // integers
  void get(const std::string& key, std::uint64_t* out);                    // any uint64
  // A word from `choices`; throws std::invalid_argument naming them for any other value.
  void get(const std::string& key, std::string* out, const std::vector<std::string>& choices);
  void finish() const;  // throws std::invalid_argument for keys no get() asked for

 private:
  const Params& params_;        // as given
  std::string allocator_;       // for messages
  std::set<std::string> used_;  // keys asked for
};

}  // namespace garcia::alloc
