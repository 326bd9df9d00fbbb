#include "net/allow_list.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "net/address.h"

namespace garcia::net {
namespace {

std::uint32_t ip(const char* s) {
  return parse_ipv4(s).value();
}

TEST(AllowListTest, DefaultAllowsEveryone) {
  const AllowList all;
  EXPECT_TRUE(all.allow_all());
  EXPECT_TRUE(all.allows(ip("10.77.0.2")));
  EXPECT_TRUE(all.allows(ip("192.168.3.7")));
  EXPECT_TRUE(all.allows("garbage"));  // no restriction configured: the thesis behaviour
  EXPECT_EQ(all.to_string(), "all");
}

TEST(AllowListTest, ParsesCidrAndBareAddress) {
  EXPECT_EQ(parse_cidr("10.77.0.0/24"), (Cidr{ip("10.77.0.0"), 24}));
  EXPECT_EQ(parse_cidr("10.77.0.2"), (Cidr{ip("10.77.0.2"), 32}));
  EXPECT_EQ(parse_cidr("0.0.0.0/0"), (Cidr{0, 0}));
  EXPECT_EQ(parse_cidr("10.77.0.2/32").to_string(), "10.77.0.2/32");
}

TEST(AllowListTest, RejectsMalformedCidr) {
  for (const char* bad :
       {"", "/24", "10.77.0/24", "10.77.0.0/", "10.77.0.0/33", "10.77.0.0/-1", "10.77.0.0/+8",
        "10.77.0.0/08", "10.77.0.0/24x", "10.77.0.256", "10.77.0.0//24", "host.example/24"}) {
    EXPECT_THROW(parse_cidr(bad), std::invalid_argument) << bad;
  }
}

TEST(AllowListTest, HostBitsSetSuggestsTheNetwork) {
  try {
    parse_cidr("10.77.0.5/24");
    FAIL() << "host bits set must be rejected";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 10.77.0.0/24"), std::string::npos)
        << e.what();
  }
}

TEST(AllowListTest, MatchesInsideBlocksOnly) {
  const AllowList list = AllowList::parse("10.77.0.2/32, 10.77.1.0/24");
  EXPECT_FALSE(list.allow_all());
  EXPECT_TRUE(list.allows(ip("10.77.0.2")));
  EXPECT_FALSE(list.allows(ip("10.77.0.3")));
  EXPECT_FALSE(list.allows(ip("10.77.0.1")));
  EXPECT_TRUE(list.allows(ip("10.77.1.0")));
  EXPECT_TRUE(list.allows(ip("10.77.1.255")));
  EXPECT_FALSE(list.allows(ip("10.77.2.0")));
  EXPECT_FALSE(list.allows(ip("10.76.255.255")));
  EXPECT_TRUE(list.allows("10.77.1.9"));
  EXPECT_FALSE(list.allows("10.77.1"));      // not an address: never allowed under a list
  EXPECT_FALSE(list.allows("10.77.1.009"));  // not how inet_ntoa writes it
  EXPECT_EQ(list.to_string(), "10.77.0.2/32,10.77.1.0/24");
}

TEST(AllowListTest, ZeroPrefixAllowsEveryAddress) {
  const AllowList list = AllowList::parse("0.0.0.0/0");
  EXPECT_FALSE(list.allow_all());
  EXPECT_TRUE(list.allows(ip("0.0.0.0")));
  EXPECT_TRUE(list.allows(ip("255.255.255.255")));
  EXPECT_FALSE(list.allows("not-an-address"));
}

TEST(AllowListTest, EmptyBlockListAllowsNobody) {
  const AllowList none(std::vector<Cidr>{});
  EXPECT_FALSE(none.allows(ip("127.0.0.2")));
}

TEST(AllowListTest, RejectsEmptyListsAndItems) {
  for (const char* bad :
       {"", "  ", ",", "10.77.0.2,", ",10.77.0.2", "10.77.0.2,,10.77.0.3", "10.77.0.2;10.77.0.3"}) {
    EXPECT_THROW(AllowList::parse(bad), std::invalid_argument) << "'" << bad << "'";
  }
}

}  // namespace
}  // namespace garcia::net
