#include "alloc/cost_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace garcia::alloc {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_cost_csv(text, "f.csv");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(CostCsv, ParsesRowsWithSpacesCommentsAndCrLf) {
  const CostMatrix c = parse_cost_csv("# robots x targets\n1, 2.5 ,3\r\n\n4,5,+6e0\n\n");
  ASSERT_EQ(c.rows(), 2);
  ASSERT_EQ(c.cols(), 3);
  EXPECT_DOUBLE_EQ(c.at(0, 1), 2.5);
  EXPECT_DOUBLE_EQ(c.at(1, 2), 6.0);
}

TEST(CostCsv, InfIsAForbiddenPairInAnySpelling) {
  const CostMatrix c = parse_cost_csv("inf, 1, +inf\nInfinity, 2, INF\n");
  for (int j : {0, 2}) {
    EXPECT_TRUE(std::isinf(c.at(0, j)) && c.at(0, j) > 0);
    EXPECT_TRUE(std::isinf(c.at(1, j)) && c.at(1, j) > 0);
  }
  EXPECT_DOUBLE_EQ(c.at(1, 1), 2.0);
}

TEST(CostCsv, EmptyInputNamesLineOne) {
  EXPECT_EQ(error_of(""),
            "f.csv:1:1: no cost rows: expected one line of comma-separated costs per robot");
  EXPECT_NE(error_of("\n# only a comment\n").find("f.csv:1:1:"), std::string::npos);
}

TEST(CostCsv, NonNumberNamesLineAndColumn) {
  EXPECT_EQ(error_of("1,2\n3,abc\n"), "f.csv:2:3: 'abc' is not a number");
  EXPECT_EQ(error_of("1,nan\n"),
            "f.csv:1:3: 'nan' is not a cost: give a number, or inf for a forbidden pair");
  EXPECT_EQ(error_of("1, -inf\n"),
            "f.csv:1:4: '-inf' is not a cost: give a number, or inf for a forbidden pair");
  EXPECT_EQ(error_of("1,2x\n"), "f.csv:1:3: '2x' is not a number");
  EXPECT_EQ(error_of("1,,2\n"), "f.csv:1:3: empty field: expected a number");
}

TEST(CostCsv, RaggedRowNamesItsLine) {
  const std::string e = error_of("1,2,3\n4,5,6\n\n7,8\n");
  EXPECT_EQ(e.rfind("f.csv:4:1: row has 2 values, the first row (line 1) has 3", 0), 0u) << e;
}

TEST(CostCsv, MissingFileIsARuntimeError) {
  EXPECT_THROW(read_cost_csv("no/such/costs.csv"), std::runtime_error);
}

}  // namespace
}  // namespace garcia::alloc
