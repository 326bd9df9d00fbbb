#include "net/address.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace garcia::net {
namespace {

TEST(AddressLess, NumericOrderThenTextAfterAddresses) {
  EXPECT_TRUE(address_less("127.0.0.9", "127.0.0.10"));  // not "1" < "9" as text
  EXPECT_FALSE(address_less("127.0.0.10", "127.0.0.9"));
  EXPECT_TRUE(address_less("10.0.0.1", "127.0.0.1"));
  EXPECT_FALSE(address_less("127.0.0.9", "127.0.0.9"));
  EXPECT_TRUE(address_less("127.0.0.9", "robot-a")) << "addresses before other text";
  EXPECT_FALSE(address_less("robot-a", "127.0.0.9"));
  EXPECT_TRUE(address_less("robot-a", "robot-b"));
  std::vector<std::string> v{"x", "127.0.0.100", "127.0.0.11", "127.0.0.9", "1.2.3"};
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return address_less(a, b); });
  EXPECT_EQ(v, (std::vector<std::string>{"127.0.0.9", "127.0.0.11", "127.0.0.100", "1.2.3", "x"}));
}

}  // namespace
}  // namespace garcia::net
