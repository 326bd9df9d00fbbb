#include "agents/map_drawing.h"

#include <iomanip>
#include <map>
#include <sstream>
#include <utility>

namespace garcia::agents {

std::string draw_map(int rows, int cols, const std::vector<net::Cell>& robots,
                     const std::vector<net::Cell>& targets) {
  std::ostringstream out;
  if (rows < 1 || cols < 1) {
    out << "\n\nNo valid map exists. You will need to build one before a map can be shown\n";
    return out.str();
  }
  // mapRobotsTargets(): targets first, then robots; insert() keeps the first label of a cell.
  std::map<std::pair<int, int>, std::string> label;
  for (size_t j = 0; j < targets.size(); ++j) {
    label.insert({{targets[j].row, targets[j].col}, "t" + std::to_string(j)});
  }
  for (size_t i = 0; i < robots.size(); ++i) {
    label.insert({{robots[i].row, robots[i].col}, "r" + std::to_string(i)});
  }
  out << "\nMap Size: " << rows << " X " << cols << "\n";
  out << std::string(static_cast<size_t>(cols) * 3, '-') << "\n";
  out << "   ";
  for (int j = 0; j < cols; ++j) out << std::setw(3) << j;
  out << "\n";
  for (int i = 0; i < rows; ++i) {
    out << std::setw(3) << i;
    for (int j = 0; j < cols; ++j) {
      auto it = label.find({i, j});
      out << "|" << (it != label.end() ? it->second : "  ");
    }
    out << "|\n   " << std::string(static_cast<size_t>(cols) * 3 + 1, '-') << "\n";
  }
  return out.str();
}

}  // namespace garcia::agents
