#include "net/address_range.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "net/address.h"

namespace garcia::net {
namespace {

std::uint32_t ip(const char* s) {
  return parse_ipv4(s).value();
}

TEST(AddressRangeTest, ParsesRangeAndSingleAddress) {
  const AddressRange r = parse_address_range("10.77.0.10-10.77.0.19");
  EXPECT_EQ(r.first, ip("10.77.0.10"));
  EXPECT_EQ(r.last, ip("10.77.0.19"));
  EXPECT_EQ(r.size(), 10u);
  EXPECT_EQ(r.to_string(), "10.77.0.10-10.77.0.19");
  const AddressRange one = parse_address_range("192.168.3.7");
  EXPECT_EQ(one.size(), 1u);
  EXPECT_EQ(one.to_string(), "192.168.3.7");
}

TEST(AddressRangeTest, RangeMayCrossAnOctet) {
  const AddressRange r = parse_address_range("10.0.0.254-10.0.1.1");
  EXPECT_EQ(r.take(4),
            (std::vector<std::string>{"10.0.0.254", "10.0.0.255", "10.0.1.0", "10.0.1.1"}));
}

TEST(AddressRangeTest, TakeGivesTheFirstAddressesOrExplains) {
  const AddressRange r = parse_address_range("10.77.0.10-10.77.0.12");
  EXPECT_EQ(r.take(2), (std::vector<std::string>{"10.77.0.10", "10.77.0.11"}));
  EXPECT_TRUE(r.take(0).empty());
  try {
    r.take(4);
    FAIL() << "a range of 3 cannot hold 4 robots";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("widen the range"), std::string::npos) << e.what();
  }
}

TEST(AddressRangeTest, RejectsMalformedAndReservedRanges) {
  for (const char* bad :
       {"", "-", "10.77.0.10-", "-10.77.0.10", "10.77.0.19-10.77.0.10", "10.77.0.10-10.77.0.19-",
        "10.77.0.10--10.77.0.19", "10.77.0.10 - 10.77.0.19", "10.77.0.x", "0.0.0.0",
        "0.0.0.1-0.0.0.5", "224.0.0.1", "239.255.255.250", "255.255.255.255", "10.0.0.0-10.1.0.0",
        "223.255.255.255-224.0.0.0"}) {
    EXPECT_THROW(parse_address_range(bad), std::invalid_argument) << "'" << bad << "'";
  }
}

TEST(AddressRangeTest, BindableUnicast) {
  EXPECT_TRUE(is_bindable_unicast(ip("127.0.0.10")));
  EXPECT_TRUE(is_bindable_unicast(ip("223.1.2.3")));
  EXPECT_FALSE(is_bindable_unicast(ip("0.1.2.3")));
  EXPECT_FALSE(is_bindable_unicast(ip("224.0.0.1")));
  EXPECT_FALSE(is_bindable_unicast(ip("255.255.255.255")));
}

TEST(AddressRangeTest, BroadcastPrefixIsTheSmallestSubnetHoldingAll) {
  const std::vector<std::uint32_t> team = {ip("10.77.0.10"), ip("10.77.0.19"), ip("10.77.0.20")};
  EXPECT_EQ(broadcast_prefix_length(ip("10.77.0.255"), team), 24);
  EXPECT_EQ(broadcast_prefix_length(ip("10.77.255.255"), team), 16);
  EXPECT_EQ(broadcast_prefix_length(ip("10.77.0.31"), team), 27);
  EXPECT_EQ(broadcast_prefix_length(ip("255.255.255.255"), team), 0);
  EXPECT_EQ(broadcast_prefix_length(ip("127.255.255.255"), {ip("127.0.0.10"), ip("127.0.0.2")}), 8);
}

TEST(AddressRangeTest, BroadcastThatMissesAnAddressIsRejected) {
  // No /p network with broadcast 10.77.0.15 holds 10.77.0.20.
  EXPECT_EQ(broadcast_prefix_length(ip("10.77.0.15"), {ip("10.77.0.10"), ip("10.77.0.20")}), -1);
  EXPECT_EQ(broadcast_prefix_length(ip("10.77.0.254"), {ip("10.77.0.10")}), -1);  // not all ones
  EXPECT_EQ(broadcast_prefix_length(ip("10.77.2.255"), {ip("10.77.0.10")}), -1);  // other subnet
  // A bound address equal to the broadcast or network address is no host of that subnet.
  EXPECT_EQ(broadcast_prefix_length(ip("10.77.0.255"), {ip("10.77.0.255")}), -1);
  EXPECT_EQ(broadcast_prefix_length(ip("10.77.0.3"), {ip("10.77.0.0")}), -1);
  // The loopback broadcast is 0.0.0.0/1's too, but no network is shorter than /8.
  EXPECT_EQ(broadcast_prefix_length(ip("127.255.255.255"), {ip("10.77.0.10")}), -1);
}

TEST(AddressRangeTest, CheckBroadcastExplainsWhatWouldWork) {
  EXPECT_EQ(check_broadcast("10.77.0.255", {"10.77.0.10", "10.77.0.20"}), ip("10.77.0.255"));
  EXPECT_EQ(check_broadcast("127.255.255.255", {"127.0.0.10"}), ip("127.255.255.255"));
  try {
    check_broadcast("10.77.0.255", {"10.77.0.10", "10.77.3.20"});
    FAIL() << "10.77.3.20 is not reached by 10.77.0.255";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("does not reach 10.77.3.20"), std::string::npos) << what;
    EXPECT_NE(what.find("10.77.3.255 for a /24"), std::string::npos) << what;
  }
  EXPECT_THROW(check_broadcast("10.77.0", {"10.77.0.10"}), std::invalid_argument);
  EXPECT_THROW(check_broadcast("10.77.0.255", {"10.77.0.1O"}), std::invalid_argument);
}

}  // namespace
}  // namespace garcia::net
