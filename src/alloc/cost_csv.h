// Reads a cost matrix from CSV text: one robot per line, comma-separated numbers, one column
// per target. Blank lines and lines starting with '#' are ignored; spaces around
// numbers are allowed. Errors name the line and column (1-based; column = character position).
#pragma once

#include <string>
#include <string_view>

#include "alloc/cost_matrix.h"

namespace garcia::alloc {

// Parses `text`. A field is a number or inf (also +inf, infinity: a forbidden pair). Throws
// std::invalid_argument("<source>:<line>:<col>: <what>") for an empty input, a field that is
// not a number, NaN or -inf, or a row whose length differs from the first's.
CostMatrix parse_cost_csv(std::string_view text, const std::string& source = "costs");
// Reads and parses a file; throws std::runtime_error if it cannot be read.
CostMatrix read_cost_csv(const std::string& path);

}  // namespace garcia::alloc
