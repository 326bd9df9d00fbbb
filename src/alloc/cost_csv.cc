#include "alloc/cost_csv.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace garcia::alloc {

namespace {

[[noreturn]] void fail(const std::string& source, std::size_t line, std::size_t col,
                       const std::string& what) {
  throw std::invalid_argument(source + ":" + std::to_string(line) + ":" + std::to_string(col) +
                              ": " + what);
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

}  // namespace

CostMatrix parse_cost_csv(std::string_view text, const std::string& source) {
  std::vector<std::vector<double>> rows;
  std::size_t first_line = 0;  // line of the first data row
  std::size_t line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    ++line_no;
    std::size_t first = 0;
    while (first < line.size() && is_space(line[first])) ++first;
    const bool skip = first == line.size() || line[first] == '#';
    if (!skip) {
      std::vector<double> row;
      std::size_t start = 0;
      while (true) {
        std::size_t comma = line.find(',', start);
        if (comma == std::string_view::npos) comma = line.size();
        std::size_t b = start, e = comma;
        while (b < e && is_space(line[b])) ++b;
        while (e > b && is_space(line[e - 1])) --e;
        const std::size_t col = b + 1;
        if (b == e) fail(source, line_no, col, "empty field: expected a number");
        std::string_view field = line.substr(b, e - b);
        if (field.front() == '+') field.remove_prefix(1);
        double v = 0;
        auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
        const std::string text_field(line.substr(b, e - b));
        if (ec != std::errc() || ptr != field.data() + field.size())
          fail(source, line_no, col, "'" + text_field + "' is not a number");
        if (std::isnan(v) || v == -INFINITY)  // +inf is a forbidden pair (forbidden.h)
          fail(source, line_no, col,
               "'" + text_field + "' is not a cost: give a number, or inf for a forbidden pair");
        row.push_back(v);
        if (comma == line.size()) break;
        start = comma + 1;
      }
      if (rows.empty()) {
        first_line = line_no;
      } else if (row.size() != rows.front().size()) {
        fail(source, line_no, 1,
             "row has " + std::to_string(row.size()) + " values, the first row (line " +
                 std::to_string(first_line) + ") has " + std::to_string(rows.front().size()) +
                 ": every robot needs one cost per target");
      }
      rows.push_back(std::move(row));
    }
    if (eol == text.size()) break;
    pos = eol + 1;
  }
  if (rows.empty())
    fail(source, 1, 1, "no cost rows: expected one line of comma-separated costs per robot");
  return CostMatrix::from_rows(rows);
}

CostMatrix read_cost_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read cost file '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_cost_csv(ss.str(), path);
}

}  // namespace garcia::alloc
