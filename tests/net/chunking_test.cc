// Tests of src/net/chunking.*: messages that fit are never cut; TAR / PREF / XPREF that do not
// fit are cut into parts of at most 512 bytes that reassemble, from any order, with repeats
// dropped, a lost part noticed and made good by a re-send, and contradictions refused.
#include "net/chunking.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace garcia::net {
namespace {

const std::string kHost = "127.0.0.2";
const std::string kRobot = "127.0.0.210";

Message tar_of(int n) {
  ControlTar t;
  for (int j = 0; j < n; ++j) t.targets.push_back({j % 40, (j * 7) % 40});
  return Message{kHost, t};
}

// A PREF of n entries sorted by value, values exact in the thesis format (multiples of 1/4).
Message pref_of(int n, int iteration = -1) {
  std::vector<PrefEntry> e;
  for (int j = 0; j < n; ++j) {
    int t = (j * 37) % n;  // keys out of index order, as a sorted PREF has them
    e.push_back({static_cast<float>(10 + j) + 0.25f, "t" + std::to_string(t), t});
  }
  if (iteration < 0) return Message{kRobot, QueryPref{e}};
  return Message{kRobot, QueryIterPref{iteration, e}};
}

std::vector<Message> parsed(const std::vector<std::string>& pieces) {
  std::vector<Message> out;
  for (const std::string& p : pieces) {
    ParseResult r = parse_message(p);
    EXPECT_TRUE(r.ok()) << p << ": " << r.reason;
    out.push_back(r.message);
  }
  return out;
}

TEST(Chunking, MessagesThatFitAreSentAsTheThesisBytes) {
  for (const Message& m : {tar_of(4), tar_of(89), pref_of(4), pref_of(30), pref_of(20, 3),
                           Message{kRobot, QueryWhat{}}}) {
    std::vector<std::string> w = format_wire(m);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0], format_message(m));
    ParseResult r = parse_wire(w);
    ASSERT_TRUE(r.ok()) << r.reason;
    EXPECT_EQ(r.message, m);
  }
}

TEST(Chunking, LongMessagesAreCutIntoPartsThatReassemble) {
  for (const Message& m :
       {tar_of(150), tar_of(200), tar_of(1000), pref_of(55), pref_of(200), pref_of(200, 7)}) {
    const std::string whole = format_message(m);
    ASSERT_GT(whole.size(), kMaxMessageBytes);
    std::vector<std::string> w = format_wire(m);
    ASSERT_GE(w.size(), 2u) << whole.size();
    // No more parts than needed: the parts hold little beyond the whole's bytes.
    EXPECT_LE(w.size(), whole.size() / (kMaxMessageBytes - 64) + 1);
    for (const std::string& p : w) EXPECT_LE(p.size(), kMaxMessageBytes) << p;
    ParseResult r = parse_wire(w);
    ASSERT_TRUE(r.ok()) << r.reason;
    EXPECT_EQ(r.message, m);
    EXPECT_EQ(r.type, qualified_type_name(m.body));
    // Every part names the whole's id, its number and the part count.
    std::vector<Message> parts = parsed(w);
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const Body& b = parts[i].body;
      if (const auto* t = std::get_if<ControlTarPart>(&b)) {
        EXPECT_EQ(t->id, fnv1a32(whole));
        EXPECT_EQ(t->part, static_cast<int>(i));
        EXPECT_EQ(t->parts, static_cast<int>(w.size()));
      } else {
        const auto& q = std::get<QueryPrefPart>(b);
        EXPECT_EQ(q.id, fnv1a32(whole));
        EXPECT_EQ(q.part, static_cast<int>(i));
        EXPECT_EQ(q.parts, static_cast<int>(w.size()));
      }
    }
  }
}

TEST(Chunking, TheChunkedFormHasALimit) {
  EXPECT_THROW(format_wire(tar_of(kMaxChunkedEntries + 1)), std::invalid_argument);
  EXPECT_NO_THROW(format_wire(tar_of(kMaxChunkedEntries)));
}

TEST(Reassembler, AnyOrderAndRepeats) {
  std::vector<Message> parts = parsed(format_wire(pref_of(200)));
  ASSERT_GE(parts.size(), 4u);
  std::reverse(parts.begin(), parts.end());
  Reassembler r;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    Reassembler::Outcome o = r.add(parts[i]);
    EXPECT_FALSE(o.whole);
    EXPECT_TRUE(o.problems.empty());
    EXPECT_FALSE(r.add(parts[i]).whole);  // a repeat changes nothing
  }
  EXPECT_EQ(r.pending(), 1u);
  Reassembler::Outcome o = r.add(parts.back());
  ASSERT_TRUE(o.whole);
  EXPECT_EQ(*o.whole, pref_of(200));
  EXPECT_EQ(r.pending(), 0u);
}

TEST(Reassembler, ALostPartIsMadeGoodByAResendAndAnOlderGapIsReported) {
  std::vector<Message> parts = parsed(format_wire(tar_of(300)));
  ASSERT_GE(parts.size(), 3u);
  Reassembler r;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i != 1) {
      EXPECT_FALSE(r.add(parts[i]).whole);  // part 1 lost
    }
  }
  // The host's re-send: the whole TAR again; the held parts count, the repeats change nothing.
  std::optional<Message> whole;
  for (const Message& p : parts) {
    Reassembler::Outcome o = r.add(p);
    if (o.whole) whole = o.whole;
  }
  ASSERT_TRUE(whole);
  EXPECT_EQ(*whole, tar_of(300));
  // The re-sent parts after part 1 start a new set, which now lacks part 1 only.
  EXPECT_EQ(r.pending(), 1u);
  EXPECT_FALSE(r.add(parts[0]).whole);
  std::vector<Message> other = parsed(format_wire(tar_of(301)));
  Reassembler::Outcome last;
  for (const Message& p : other) last = r.add(p);
  ASSERT_TRUE(last.whole);
  ASSERT_EQ(last.problems.size(), 1u);
  EXPECT_NE(last.problems[0].find("missing 1)"), std::string::npos) << last.problems[0];
  EXPECT_EQ(r.pending(), 0u);
}

TEST(Reassembler, PartsOfDifferentSendersAndIterationsStayApart) {
  std::vector<Message> a = parsed(format_wire(pref_of(100, 0)));
  std::vector<Message> b = parsed(format_wire(pref_of(100, 1)));
  std::vector<Message> c = parsed(format_wire(pref_of(100, 0)));
  for (Message& m : c) m.sender = "127.0.0.211";
  Reassembler r;
  int wholes = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (const Message* m : {&a[i], &b[i], &c[i]}) wholes += r.add(*m).whole ? 1 : 0;
  }
  EXPECT_EQ(wholes, 3);
}

TEST(Reassembler, ContradictionsAreRefused) {
  std::vector<Message> parts = parsed(format_wire(pref_of(100)));
  Reassembler r;
  ASSERT_FALSE(r.add(parts[0]).whole);
  Message odd = parts[1];
  std::get<QueryPrefPart>(odd.body).parts += 1;
  Reassembler::Outcome o = r.add(odd);
  EXPECT_FALSE(o.whole);
  ASSERT_EQ(o.problems.size(), 1u);
  EXPECT_NE(o.problems[0].find("refused"), std::string::npos) << o.problems[0];
  // A key that two parts both name: the set is dropped with a reason, never delivered.
  Reassembler r2;
  Message twice = parts[1];
  std::get<QueryPrefPart>(twice.body).entries[0] =
      std::get<QueryPrefPart>(parts[0].body).entries[0];
  r2.add(parts[0]);
  r2.add(twice);
  Reassembler::Outcome end;
  for (std::size_t i = 2; i < parts.size(); ++i) end = r2.add(parts[i]);
  EXPECT_FALSE(end.whole);
  ASSERT_FALSE(end.problems.empty());
  EXPECT_NE(end.problems[0].find("twice"), std::string::npos) << end.problems[0];
  // TAR parts that do not tile 0..n-1.
  std::vector<Message> t = parsed(format_wire(tar_of(200)));
  std::get<ControlTarPart>(t[1].body).first += 1;
  Reassembler r3;
  Reassembler::Outcome tend;
  for (const Message& m : t) tend = r3.add(m);
  EXPECT_FALSE(tend.whole);
  ASSERT_FALSE(tend.problems.empty());
  EXPECT_NE(tend.problems[0].find("starts at"), std::string::npos) << tend.problems[0];
}

TEST(Reassembler, HoldsAFewSetsPerSender) {
  Reassembler r(2);
  std::vector<Message> first;
  for (int n : {100, 101, 102}) {
    std::vector<Message> p = parsed(format_wire(pref_of(n)));
    Reassembler::Outcome o = r.add(p[0]);
    if (n == 102) {
      ASSERT_EQ(o.problems.size(), 1u);  // the oldest set is given up to make room
      EXPECT_NE(o.problems[0].find("given up"), std::string::npos);
    }
  }
  EXPECT_EQ(r.pending(), 2u);
}

TEST(Reassembler, HoldsAtMostKMaxSetsOverAllSenders) {
  Reassembler r;
  const Message first = parsed(format_wire(pref_of(100)))[0];
  for (std::size_t i = 0; i < Reassembler::kMaxSets + 5; ++i) {
    Message m = first;
    m.sender = "10." + std::to_string(i / 250) + "." + std::to_string(i % 250) + ".1";
    r.add(m);
  }
  EXPECT_EQ(r.pending(), Reassembler::kMaxSets);
}

TEST(ParseWire, RefusesWhatDoesNotMakeOneMessage) {
  std::vector<std::string> w = format_wire(pref_of(100));
  w.pop_back();
  EXPECT_FALSE(parse_wire(w).ok());
  EXPECT_FALSE(parse_wire({}).ok());
  std::vector<std::string> mixed = format_wire(pref_of(100));
  mixed.push_back(format_message(pref_of(3)));
  mixed.erase(mixed.begin());
  EXPECT_FALSE(parse_wire(mixed).ok());
}

}  // namespace
}  // namespace garcia::net
