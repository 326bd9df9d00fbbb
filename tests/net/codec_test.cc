// Tests of src/net/codec.*: round trips, byte-exact agreement with the thesis listings, and a
// table of malformed inputs that must each be rejected with a reason.
#include "net/codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "core/rng.h"

namespace garcia::net {
namespace {

const std::string kHost = "192.168.3.1";
const std::string kRobot = "192.168.3.17";

// What the listings put on the wire: base + msg + '\0', then sent with strlen() (every
// message but the BEACON).
std::string thesis_strlen_send(std::string base, const std::string& msg) {
  base.append(msg);
  base.append(1, '\0');
  return std::string(base.c_str(), std::strlen(base.c_str()));
}

// Appendix C, UDPBroadcastThread: "BEACON|ip" [+ "|LOC|r|c|d"] + '\0', sent with length().
std::string thesis_beacon(const std::string& ip, bool with_loc, int row, int col,
                          const std::string& dir) {
  std::string echo = "BEACON|" + ip;
  if (with_loc) {
    std::stringstream msg;
    msg << "|LOC|" << row << "|" << col << "|" << dir;
    echo.append(msg.str());
  }
  echo.append(1, '\0');
  return std::string(echo.c_str(), echo.length());
}

// Appendix C, DetermineOwnPrefs: 1 - d/max for each target, in target order.
std::vector<std::pair<float, std::string>> thesis_prefs(int myrow, int mycol,
                                                        const std::vector<Cell>& targets) {
  std::vector<std::pair<float, std::string>> prefs;
  float max = 0;
  for (std::size_t j = 0; j < targets.size(); ++j) {
    float distance = std::sqrt((std::pow(static_cast<float>(myrow) - targets[j].row, 2)) +
                               (std::pow(static_cast<float>(mycol) - targets[j].col, 2)));
    max = std::max(max, distance);
    std::stringstream key;
    key << "t" << j;
    prefs.emplace_back(distance, key.str());
  }
  for (auto& p : prefs) p.first = 1 - (p.first / max);
  return prefs;
}

Message msg(const std::string& sender, Body body) {
  return Message{sender, std::move(body)};
}

TEST(CodecExact, HostMessagesMatchAppendixA) {
  std::string base = "CONTROL|" + kHost + "|";
  {
    std::stringstream umsg;
    umsg << "MAP|" << std::size_t{12} << "|" << std::size_t{7};
    EXPECT_EQ(format_message(msg(kHost, ControlMap{12, 7})), thesis_strlen_send(base, umsg.str()));
  }
  {
    std::stringstream umsg;
    unsigned rows = 3, cols = 4;
    std::string direction = "NE";
    umsg << "LOC|" << rows << "|" << cols << "|" << direction;
    EXPECT_EQ(format_message(msg(kHost, ControlLoc{{3, 4}, Dir::kNE})),
              thesis_strlen_send(base, umsg.str()));
  }
  {
    std::vector<Cell> targets = {{1, 2}, {0, 0}, {9, 11}};
    std::stringstream umsg;
    umsg << "TAR|" << targets.size();
    for (const Cell& t : targets) umsg << "|" << t.row << "|" << t.col;
    EXPECT_EQ(format_message(msg(kHost, ControlTar{targets})),
              thesis_strlen_send(base, umsg.str()));
  }
  // sendUDP/sendTCP upper-case the typed command.
  EXPECT_EQ(format_message(msg(kHost, ControlBegin{})), thesis_strlen_send(base, "BEGIN"));
  EXPECT_EQ(format_message(msg(kHost, ControlStop{})), thesis_strlen_send(base, "STOP"));
  EXPECT_EQ(format_message(msg(kHost, ControlQuit{})), thesis_strlen_send(base, "QUIT"));
}

TEST(CodecExact, BeaconCarriesTheTrailingNul) {
  std::string plain = format_message(msg(kRobot, Beacon{}));
  EXPECT_EQ(plain, thesis_beacon(kRobot, false, 0, 0, ""));
  ASSERT_EQ(plain.size(), std::strlen("BEACON|192.168.3.17") + 1);
  EXPECT_EQ(plain.back(), '\0');
  EXPECT_EQ(format_message(msg(kRobot, Beacon{ControlLoc{{5, 6}, Dir::kS}})),
            thesis_beacon(kRobot, true, 5, 6, "S"));
  FormatOptions no_nul;
  no_nul.beacon_nul = false;
  EXPECT_EQ(format_message(msg(kRobot, Beacon{}), no_nul), "BEACON|192.168.3.17");
}

TEST(CodecExact, RobotMessagesMatchAppendixC) {
  std::string base = "Q|" + kRobot + "|";
  EXPECT_EQ(format_message(msg(kRobot, QueryWhere{})), thesis_strlen_send(base, "WHERE"));
  EXPECT_EQ(format_message(msg(kRobot, QueryWhat{})), thesis_strlen_send(base, "WHAT"));
  {
    std::stringstream m;
    m << "LOC|" << 8 << "|" << 0 << "|"
      << "W";
    EXPECT_EQ(format_message(msg(kRobot, QueryLoc{{8, 0}, Dir::kW})),
              thesis_strlen_send(base, m.str()));
  }
  // SendOwnPrefs with the preferences DetermineOwnPrefs computes (irrational values that use
  // all six significant digits, a 0 and a 1e-05-like small value).
  std::vector<Cell> targets = {{0, 0}, {3, 4}, {7, 1}, {2, 9}, {9, 9}};
  auto prefs = thesis_prefs(1, 2, targets);
  prefs.emplace_back(1e-5f, "t5");
  prefs.emplace_back(123456789.0f, "t6");
  std::stringstream m;
  m << "PREF|" << prefs.size();
  QueryPref q;
  for (const auto& [value, key] : prefs) {
    m << "|" << value << "|" << key;
    q.entries.push_back({value, key, std::stoi(key.substr(1))});
  }
  std::string bytes = format_message(msg(kRobot, q));
  EXPECT_EQ(bytes, thesis_strlen_send(base, m.str()));
  EXPECT_NE(bytes.find("|1e-05|t5"), std::string::npos) << bytes;
  EXPECT_NE(bytes.find("|1.23457e+08|t6"), std::string::npos) << bytes;
}

TEST(CodecExact, ThesisFloatFormatEqualsStreamForManyValues) {
  Rng rng(7);
  for (int i = 0; i < 20000; ++i) {
    float v = static_cast<float>(rng.uniform(-2, 2) * std::pow(10.0, rng.uniform_int(-8, 8)));
    std::stringstream want;
    want << "Q|1.2.3.4|PREF|1|" << v << "|t0";
    QueryPref q{{{v, "t0", 0}}};
    ASSERT_EQ(format_message(msg("1.2.3.4", q)), want.str()) << v;
  }
}

TEST(CodecRoundTrip, EveryMessageType) {
  FormatOptions wide;
  wide.float_format = FloatFormat::kRoundTrip;
  std::vector<Message> all = {
      msg(kHost, ControlMap{1, 100}),
      msg(kHost, ControlLoc{{0, 99}, Dir::kNW}),
      msg(kHost, ControlLoc{{4, 4}, Dir::kUnknown}),
      msg(kHost, ControlTar{{{1, 2}, {3, 4}, {99, 0}}}),
      msg(kHost, ControlBegin{}),
      msg(kHost, ControlStop{}),
      msg(kHost, ControlQuit{}),
      msg(kRobot, Beacon{}),
      msg(kRobot, Beacon{ControlLoc{{2, 3}, Dir::kSE}}),
      msg(kRobot, QueryWhere{}),
      msg(kRobot, QueryWhat{}),
      msg(kRobot, QueryLoc{{7, 8}, Dir::kE}),
      msg(kRobot, QueryPref{{{0.25f, "t1", 1}, {1.0f, "t0", 0}, {0.5f, "t2", 2}}}),
      msg(kRobot, QueryIterPref{17, {{0.125f, "t0", 0}, {0.875f, "t1", 1}}}),
      msg(kRobot, QueryBid{3, 2, 0.1 + 0.2}),
      msg(kRobot, QueryBid{4, -1, 0}),
      msg(kHost, ControlTarPart{0xdeadbeef, 1, 3, 7, 2, {{5, 6}, {0, 0}}}),
      msg(kRobot, QueryPrefPart{0x0000002a, -1, 0, 2, 3, {{0.5f, "t2", 2}, {1.25f, "t0", 0}}}),
      msg(kRobot, QueryPrefPart{0xffffffff, 9, 1, 2, 2, {{0.75f, "t1", 1}}}),
      msg(kRobot, QueryDone{{3, 7}}),
      msg(kRobot, QueryDone{{0, 99}}),
      msg(kRobot, QueryIdle{0}),
      msg(kRobot, QueryIdle{1'000'000'000}),
      msg(kRobot, QueryCbba{7, {"127.0.0.10", "127.0.0.11"}, {1.5, 0}, {3012, 0, 17}, {1, -1, 0}}),
      msg(kRobot, QueryCbba{0, {}, {}, {0}, {-1}}),
      msg(kRobot, QueryVfc{"127.0.0.10"}),
      msg(kRobot, QueryRelay{2, "Q|127.0.0.12|PREF|2|0.5|t0|1.25|t1"}),
      msg(kRobot, QueryRelay{5, "BEACON|127.0.0.12|LOC|3|4|N"}),
  };
  for (Dir d : {Dir::kN, Dir::kNE, Dir::kE, Dir::kSE, Dir::kS, Dir::kSW, Dir::kW, Dir::kNW}) {
    all.push_back(msg(kRobot, QueryLoc{{1, 1}, d}));
  }
  for (const Message& m : all) {
    for (const FormatOptions& o : {FormatOptions{}, wide}) {
      std::string bytes = format_message(m, o);
      ParseResult r = parse_message(bytes);
      ASSERT_TRUE(r.ok()) << bytes << ": " << r.reason;
      EXPECT_EQ(r.message, m) << bytes;
      EXPECT_EQ(r.type, qualified_type_name(m.body));
      // Also accepted with a trailing NUL and with garbage after the NUL.
      ParseResult with_nul = parse_message(bytes + std::string(1, '\0') + "\x01garbage");
      ASSERT_TRUE(with_nul.ok()) << with_nul.reason;
      EXPECT_EQ(with_nul.message, m);
    }
  }
}

TEST(CodecRoundTrip, WideFloatsAreExact) {
  FormatOptions wide;
  wide.float_format = FloatFormat::kRoundTrip;
  Rng rng(11);
  for (int i = 0; i < 5000; ++i) {
    float v = static_cast<float>(rng.uniform(0, 1));
    QueryPref q{{{v, "t3", 3}}};
    ParseResult r = parse_message(format_message(msg(kRobot, q), wide));
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(std::get<QueryPref>(r.message.body).entries[0].value, v);
  }
  // The thesis format keeps 6 digits: close, but not always exact.
  float v = 0.1234567f;
  ParseResult r = parse_message(format_message(msg(kRobot, QueryPref{{{v, "t0", 0}}})));
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(std::get<QueryPref>(r.message.body).entries[0].value, v, 1e-6);
}

TEST(CodecExtensions, WireFormats) {
  EXPECT_EQ(format_message(msg(kRobot, QueryIterPref{2, {{0.5f, "t0", 0}, {0.25f, "t1", 1}}})),
            "Q|192.168.3.17|XPREF|2|2|0.5|t0|0.25|t1");
  EXPECT_EQ(format_message(msg(kRobot, QueryBid{5, 3, 1.5})), "Q|192.168.3.17|BID|5|3|1.5");
  EXPECT_EQ(format_message(msg(kRobot, QueryBid{0, -1, 0})), "Q|192.168.3.17|BID|0|-1|0");
  EXPECT_EQ(format_message(msg(kRobot, QueryDone{{3, 7}})), "Q|192.168.3.17|DONE|3|7");
  EXPECT_EQ(format_message(msg(kRobot, QueryIdle{4})), "Q|192.168.3.17|IDLE|4");
  EXPECT_STREQ(qualified_type_name(QueryDone{}), "Q.DONE");
  EXPECT_STREQ(qualified_type_name(QueryIdle{}), "Q.IDLE");
  EXPECT_STREQ(type_name(QueryIdle{}), "IDLE");
  EXPECT_FALSE(is_control(QueryDone{}));
}

TEST(CodecExtensions, ConsensusAndRelayWireFormats) {
  EXPECT_EQ(format_message(msg(kRobot, QueryCbba{3, {"127.0.0.10"}, {2.25}, {4000, 0}, {0, -1}})),
            "Q|192.168.3.17|CBBA|3|1|127.0.0.10|2.25|2|4000|0|0|-1");
  EXPECT_EQ(format_message(msg(kRobot, QueryVfc{"10.0.0.1"})), "Q|192.168.3.17|VFC|10.0.0.1");
  EXPECT_EQ(format_message(msg(kRobot, QueryRelay{3, "Q|10.0.0.2|BID|0|1|2.5"})),
            "Q|192.168.3.17|RELAY|3|Q|10.0.0.2|BID|0|1|2.5");
  EXPECT_TRUE(is_relayable(QueryPref{}));
  EXPECT_TRUE(is_relayable(Beacon{}));
  EXPECT_FALSE(is_relayable(QueryRelay{}));
  EXPECT_FALSE(is_relayable(QueryWhat{}));
  EXPECT_FALSE(is_relayable(ControlBegin{}));
}

TEST(CodecParse, MalformedConsensusAndRelaysAreRejectedWithAReason) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"Q|1.2.3.4|CBBA|0|1|1.2.3.5|1|1|5|1", "winner"},                 // index beyond k
      {"Q|1.2.3.4|CBBA|0|1|1.2.3.5|-1|1|5|0", "negative"},              // a timestamp below 0
      {"Q|1.2.3.4|CBBA|0|1|1.2.3.5|1|1|-5|0", "negative"},              // a bid below 0
      {"Q|1.2.3.4|CBBA|0|1|nope|1|1|5|0", "IPv4"},                      // an agent not an address
      {"Q|1.2.3.4|CBBA|0|2|1.2.3.5|1|1|5|0", "IPv4"},                   // fewer agents than k
      {"Q|1.2.3.4|CBBA|0|0|2|5|-1", "fields"},                          // fewer targets than m
      {"Q|1.2.3.4|CBBA|0|0|1|nan|-1", "finite"},                        // a bid that is not a number
      {"Q|1.2.3.4|VFC|x", "IPv4"},                                      // a centre not an address
      {"Q|1.2.3.4|VFC", "fields"},                                      // no centre
      {"Q|1.2.3.4|RELAY|1|Q|1.2.3.5|PREF|1|0.5|t0", "hops"},            // 1 hop is not relayed
      {"Q|1.2.3.4|RELAY|2|Q|1.2.3.5|WHAT|x", "RELAY's message"},        // inner malformed
      {"Q|1.2.3.4|RELAY|2|CONTROL|1.2.3.5|BEGIN|x", "RELAY's message"},  // inner malformed
      {"Q|1.2.3.4|RELAY|2|CONTROL|1.2.3.5|BEGIN", "not a BEACON"},      // a command relayed
      {"Q|1.2.3.4|RELAY|2|Q|1.2.3.5|RELAY|2|BEACON|1.2.3.6", "not a BEACON"},  // nested
      {"Q|1.2.3.4|RELAY|2|Q|1.2.3.5|WHERE", "not a BEACON"},            // a query relayed
  };
  for (const auto& [text, why] : bad) {
    const ParseResult r = parse_message(text);
    EXPECT_EQ(r.status, ParseStatus::kRejected) << text;
    EXPECT_NE(r.reason.find(why), std::string::npos) << text << ": " << r.reason;
  }
}

TEST(CodecExtensions, PartWireFormats) {
  EXPECT_EQ(format_message(msg(kHost, ControlTarPart{0xdeadbeef, 1, 3, 7, 2, {{5, 6}, {0, 0}}})),
            "CONTROL|192.168.3.1|TARC|deadbeef|1|3|7|2|2|5|6|0|0");
  EXPECT_EQ(format_message(msg(kRobot, QueryPrefPart{0x2a, -1, 0, 2, 3, {{0.5f, "t2", 2}}})),
            "Q|192.168.3.17|PREFC|0000002a|0|2|3|1|0.5|t2");
  EXPECT_EQ(format_message(msg(kRobot, QueryPrefPart{0x2a, 4, 1, 2, 3, {{1e-06f, "t0", 0}}})),
            "Q|192.168.3.17|XPREFC|0000002a|4|1|2|3|1|1e-06|t0");
  EXPECT_TRUE(is_control(ControlTarPart{}));
  EXPECT_TRUE(is_part(ControlTarPart{}));
  EXPECT_TRUE(is_part(QueryPrefPart{}));
  EXPECT_FALSE(is_part(ControlTar{}));
  EXPECT_STREQ(qualified_type_name(QueryPrefPart{}), "Q.PREFC");
  QueryPrefPart x;
  x.iteration = 0;
  EXPECT_STREQ(qualified_type_name(x), "Q.XPREFC");
}

TEST(CodecFormat, CallerBugsThrow) {
  QueryPref nan_pref{{{std::nanf(""), "t0", 0}}};
  EXPECT_THROW(format_message(msg(kRobot, nan_pref)), std::invalid_argument);
  QueryBid inf_bid{0, 0, INFINITY};
  EXPECT_THROW(format_message(msg(kRobot, inf_bid)), std::invalid_argument);
  QueryPref bad_key{{{0.5f, "t|0", 0}}};
  EXPECT_THROW(format_message(msg(kRobot, bad_key)), std::invalid_argument);
}

TEST(CodecParse, ContextLimitsCellsAndTargets) {
  ParseContext ctx;
  ctx.map_rows = 5;
  ctx.map_cols = 8;
  ctx.target_count = 3;
  EXPECT_TRUE(parse_message("CONTROL|1.2.3.4|LOC|4|7|N", ctx).ok());
  EXPECT_FALSE(parse_message("CONTROL|1.2.3.4|LOC|5|7|N", ctx).ok());
  EXPECT_FALSE(parse_message("CONTROL|1.2.3.4|LOC|4|8|N", ctx).ok());
  EXPECT_FALSE(parse_message("CONTROL|1.2.3.4|TAR|1|5|0", ctx).ok());
  EXPECT_TRUE(parse_message("CONTROL|1.2.3.4|TAR|1|99|99").ok());  // no map known: 0..99
  EXPECT_TRUE(parse_message("Q|1.2.3.4|PREF|1|0.5|t2", ctx).ok());
  EXPECT_FALSE(parse_message("Q|1.2.3.4|PREF|1|0.5|t3", ctx).ok());
  EXPECT_FALSE(parse_message("Q|1.2.3.4|BID|0|3|1", ctx).ok());
  EXPECT_TRUE(parse_message("Q|1.2.3.4|BID|0|-1|1", ctx).ok());
  EXPECT_TRUE(parse_message("Q|1.2.3.4|DONE|4|7", ctx).ok());  // DONE's cell is in the map
  EXPECT_FALSE(parse_message("Q|1.2.3.4|DONE|5|7", ctx).ok());
  EXPECT_FALSE(parse_message("Q|1.2.3.4|DONE|4|8", ctx).ok());
  // MAP itself is not limited by the known map: it replaces it.
  EXPECT_TRUE(parse_message("CONTROL|1.2.3.4|MAP|100|100", ctx).ok());
}

// Appendix H's DetermineOwnPrefs writes the keys as bare indices ("0", "1"); Appendix C writes
// "t0". Both parse, to the same entries, so a robot running either listing can be heard.
TEST(CodecParse, AppendixHBareKeysParseLikeTKeys) {
  ParseContext ctx;
  ctx.target_count = 12;
  const ParseResult bare = parse_message("Q|1.2.3.4|PREF|3|1.004|2|2.236|0|3.01|10", ctx);
  const ParseResult tkey = parse_message("Q|1.2.3.4|PREF|3|1.004|t2|2.236|t0|3.01|t10", ctx);
  ASSERT_TRUE(bare.ok()) << bare.reason;
  ASSERT_TRUE(tkey.ok()) << tkey.reason;
  const auto& a = std::get<QueryPref>(bare.message.body).entries;
  const auto& b = std::get<QueryPref>(tkey.message.body).entries;
  ASSERT_EQ(a.size(), 3u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].target, b[k].target);
    EXPECT_EQ(a[k].key, b[k].key);
    EXPECT_DOUBLE_EQ(a[k].value, b[k].value);
  }
  EXPECT_EQ(a[2].target, 10);
  EXPECT_EQ(a[2].key, "t10");
  EXPECT_FALSE(parse_message("Q|1.2.3.4|PREF|1|0.5|12", ctx).ok()) << "index past the targets";
}

TEST(CodecParse, UnknownTypesAreIgnoredNotRejected) {
  for (const char* s : {"HELLO|1.2.3.4", "MAP|0|5", "MAP|101|5", "CONTROL|1.2.3.4|DANCE",
                        "Q|1.2.3.4|WHO|x", "control|1.2.3.4|BEGIN", "X|y|z"}) {
    ParseResult r = parse_message(s);
    EXPECT_EQ(r.status, ParseStatus::kIgnoredUnknownType) << s;
    EXPECT_FALSE(r.reason.empty()) << s;
  }
}

struct Bad {
  std::string bytes;     // the input
  std::string contains;  // a word the reason must contain
};

std::vector<Bad> malformed_table() {
  const std::string ip = "10.0.0.1";
  std::vector<Bad> t = {
      {"", "empty"},
      {std::string(1, '\0'), "empty"},
      {std::string(513, 'A'), "512"},
      {"Q|" + ip + "|PREF|1|0.5|t0|" + std::string(513, '0'), "512"},
      {"CONTROL|" + ip + "|MAP|x|y", "rows"},
      {"CONTROL|" + ip + "|MAP|0|5", "rows"},
      {"CONTROL|" + ip + "|MAP|101|5", "rows"},
      {"CONTROL|" + ip + "|MAP|5|0", "cols"},
      {"CONTROL|" + ip + "|MAP|5", "fields"},
      {"CONTROL|" + ip + "|MAP|5|5|5", "fields"},
      {"CONTROL|" + ip + "|MAP|5x|5", "integer"},
      {"CONTROL|" + ip + "|MAP| 5|5", "integer"},
      {"CONTROL|" + ip + "|MAP|99999999999|5", "integer"},
      {"CONTROL|" + ip + "|TAR|3|1|2", "3 targets"},
      {"CONTROL|" + ip + "|TAR|-1", "target count"},
      {"CONTROL|" + ip + "|TAR|0", "target count"},
      {"CONTROL|" + ip + "|TAR|1|1", "1 targets"},
      {"CONTROL|" + ip + "|TAR", "target count"},
      {"CONTROL|" + ip + "|TAR|1|-1|2", "row"},
      {"CONTROL|" + ip + "|LOC|1|2", "fields"},
      {"CONTROL|" + ip + "|LOC|1|2|X", "direction"},
      {"CONTROL|" + ip + "|LOC|1|2|n", "direction"},
      {"CONTROL|" + ip + "|LOC|9999|9999|u", "row"},
      {"CONTROL|" + ip + "|LOC|1|2|", "direction"},
      {"CONTROL|" + ip + "|BEGIN|now", "fields"},
      {"CONTROL|" + ip, "command"},
      {"CONTROL|" + ip + "|MAP|5|5\n", "printable"},
      {"CONTROL|300.1.2.3|BEGIN", "IPv4"},
      {"CONTROL|1.2.3|BEGIN", "IPv4"},
      {"CONTROL|1.2.3.4.5|BEGIN", "IPv4"},
      {"CONTROL|01.2.3.4|BEGIN", "IPv4"},
      {"CONTROL|localhost|BEGIN", "IPv4"},
      {"CONTROL||BEGIN", "IPv4"},
      {"Q|" + ip + "|PREF|2|nan|t0|0.5|t1", "finite"},
      {"Q|" + ip + "|PREF|1|inf|t0", "finite"},
      {"Q|" + ip + "|PREF|1|1e99|t0", "finite"},
      {"Q|" + ip + "|PREF|1|0.5.5|t0", "finite"},
      {"Q|" + ip + "|PREF|2|0.5|t0", "2 entries"},
      {"Q|" + ip + "|PREF|1|0.5|t0|0.5|t1", "1 entries"},
      {"Q|" + ip + "|PREF|1|0.5|x0", "t<j>"},
      {"Q|" + ip + "|PREF|1|0.5|t", "t<j>"},
      {"Q|" + ip + "|PREF|1|0.5|t-1", "t<j>"},
      {"Q|" + ip + "|PREF|1|0.5|tx", "target index"},
      {"Q|" + ip + "|PREF|1|0.5|01", "t<j>"},
      {"Q|" + ip + "|PREF|1|0.5|1x", "t<j>"},
      {"Q|" + ip + "|PREF|2|0.5|1|0.2|t1", "twice"},
      {"Q|" + ip + "|PREF|2|0.5|t1|0.2|t1", "twice"},
      {"Q|" + ip + "|PREF|0", "entry count"},
      {"Q|" + ip + "|PREF", "entry count"},
      {"Q|" + ip + "|XPREF|-1|1|0.5|t0", "iteration"},
      {"Q|" + ip + "|XPREF|0|2|0.5|t0", "2 entries"},
      {"Q|" + ip + "|BID|0|-2|1", "bid target"},
      // chunked parts: id, numbering, totals, keys below the total, exact field counts
      {"CONTROL|" + ip + "|TARC|deadbeef|0|2|3|0|1|1", "announces 1 targets"},
      {"CONTROL|" + ip + "|TARC|deadbeef|0|2|3|0", "TARC needs"},
      {"CONTROL|" + ip + "|TARC|DEADBEEF|0|2|3|0|1|1|1", "8 lowercase hex"},
      {"CONTROL|" + ip + "|TARC|deadbee|0|2|3|0|1|1|1", "8 lowercase hex"},
      {"CONTROL|" + ip + "|TARC|deadbeeg|0|2|3|0|1|1|1", "8 lowercase hex"},
      {"CONTROL|" + ip + "|TARC|deadbeef|2|2|3|0|1|1|1", "part number"},
      {"CONTROL|" + ip + "|TARC|deadbeef|0|4|3|0|1|1|1", "part count"},
      {"CONTROL|" + ip + "|TARC|deadbeef|0|0|3|0|1|1|1", "part count"},
      {"CONTROL|" + ip + "|TARC|deadbeef|0|1|0|0|1|1|1", "total count"},
      {"CONTROL|" + ip + "|TARC|deadbeef|0|1|10001|0|1|1|1", "total count"},
      {"CONTROL|" + ip + "|TARC|deadbeef|0|2|3|3|1|1|1", "first target"},
      {"CONTROL|" + ip + "|TARC|deadbeef|0|2|3|2|2|1|1|1|1", "target count"},
      {"CONTROL|" + ip + "|TARC|deadbeef|0|2|3|0|2|1|1", "announces 2 targets"},
      {"CONTROL|" + ip + "|TARC|deadbeef|0|2|3|0|1|100|1", "row"},
      {"Q|" + ip + "|PREFC|0000002a|0|2|3|1|0.5", "fields"},
      {"Q|" + ip + "|PREFC|0000002a|0|2|3", "PREFC needs"},
      {"Q|" + ip + "|PREFC|0000002a|0|2|3|1|0.5|t3", "target index"},
      {"Q|" + ip + "|PREFC|0000002a|0|2|3|4|0.5|t0|0.5|t1|0.5|t2|0.5|t2", "entry count"},
      {"Q|" + ip + "|PREFC|0000002a|0|2|3|2|0.5|t1|0.6|t1", "twice"},
      {"Q|" + ip + "|PREFC|0000002a|0|2|3|1|x|t1", "finite"},
      {"Q|" + ip + "|XPREFC|0000002a|-1|0|2|3|1|0.5|t1", "iteration"},
      {"Q|" + ip + "|XPREFC|0000002a|0|0|2|3", "XPREFC needs"},
      {"Q|" + ip + "|BID|0|1|nan", "finite"},
      {"Q|" + ip + "|BID|0|1", "fields"},
      // autonomous missions: DONE carries one cell, IDLE one round count
      {"Q|" + ip + "|DONE|1", "DONE needs 5 fields"},
      {"Q|" + ip + "|DONE|1|2|3", "DONE needs 5 fields"},
      {"Q|" + ip + "|DONE", "DONE needs 5 fields"},
      {"Q|" + ip + "|DONE|-1|2", "row"},
      {"Q|" + ip + "|DONE|1|100", "col"},
      {"Q|" + ip + "|DONE|1|x", "integer"},
      {"Q|" + ip + "|IDLE", "IDLE needs 4 fields"},
      {"Q|" + ip + "|IDLE|1|2", "IDLE needs 4 fields"},
      {"Q|" + ip + "|IDLE|-1", "rounds"},
      {"Q|" + ip + "|IDLE|1000000001", "rounds"},
      {"Q|" + ip + "|IDLE|two", "integer"},
      {"Q|" + ip + "|IDLE|", "integer"},
      {"Q|" + ip + "|WHERE|now", "fields"},
      {"Q|" + ip, "query"},
      {"Q|" + ip + "|LOC|1|2|3|4", "fields"},
      {"BEACON|" + ip + "|", "LOC"},
      {"BEACON|" + ip + "|LOC|1|2", "fields"},
      {"BEACON|" + ip + "|HERE|1|2|N", "LOC"},
      {std::string("BEA\0CON|", 8) + ip, "sender"},
      {"BEACON", "sender"},
      {"|", "type"},
      {"|1.2.3.4|BEGIN", "type"},
      {std::string("BEACON|") + ip + "\x80", "printable"},
      {std::string("\x01\x02\xff\xfe|\x10", 6), "printable"},
  };
  // Random binary: every one must be rejected (a printable-only draw is vanishingly unlikely).
  Rng rng(1234);
  for (int i = 0; i < 8; ++i) {
    std::string b(static_cast<std::size_t>(rng.uniform_int(1, 512)), '\0');
    for (char& c : b) c = static_cast<char>(rng.uniform_int(1, 255));
    b[0] = static_cast<char>(0x80 + i);
    t.push_back({b, "printable"});
  }
  return t;
}

TEST(CodecParse, MalformedInputsAreRejectedWithAReason) {
  std::vector<Bad> table = malformed_table();
  ASSERT_GE(table.size(), 30u);
  for (const Bad& b : table) {
    ParseResult r = parse_message(b.bytes);
    EXPECT_EQ(r.status, ParseStatus::kRejected) << "input: " << b.bytes;
    EXPECT_NE(r.reason.find(b.contains), std::string::npos)
        << "input: " << b.bytes << " reason: " << r.reason;
  }
}

TEST(CodecParse, ThesisHostStringsParse) {
  // A host that sent with length() instead of strlen() (NUL included) is accepted too.
  std::string s = "CONTROL|192.168.3.1|MAP|10|10";
  s.append(1, '\0');
  ParseResult r = parse_message(s);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(std::get<ControlMap>(r.message.body), (ControlMap{10, 10}));
  EXPECT_EQ(r.message.sender, "192.168.3.1");
  EXPECT_TRUE(is_control(r.message.body));
  EXPECT_STREQ(type_name(r.message.body), "MAP");
}

}  // namespace
}  // namespace garcia::net
