// One CBBA agent: the paper's Table I cell by cell, the tie rule, bundle building by marginal
// score on a path, the release after an outbid task, the message text and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "alloc/cbba_agent.h"
#include "alloc/cbba_table.h"

namespace garcia::alloc {
namespace {

using A = CbbaAction;
constexpr int kI = 0, kK = 1, kM = 2, kN = 3, kNone = kNoWinner;  // receiver, sender, others

// Table I for one task, receiver 0 and sender 1 of four agents. `km`/`im`: the sender's and
// the receiver's timestamp of agent 2 (m), `kn`/`in`: of agent 3 (n).
A act(int z_kj, int z_ij, double y_kj, double y_ij, double km = 0, double im = 0, double kn = 0,
      double in = 0) {
  const std::vector<double> s_k{0, 0, km, kn}, s_i{0, 0, im, in};
  return cbba_receiver_action(kI, kK, y_kj, z_kj, y_ij, z_ij, s_k, s_i);
}

TEST(CbbaTable, SenderThinksItWins) {
  EXPECT_EQ(act(kK, kI, 5, 4), A::kUpdate);  // z_ij = i: update if y_kj > y_ij
  EXPECT_EQ(act(kK, kI, 4, 5), A::kLeave);
  EXPECT_EQ(act(kK, kI, 5, 5), A::kLeave);  // tie: the lower index (the receiver, 0) keeps it
  EXPECT_EQ(act(kK, kK, 1, 9), A::kUpdate);  // z_ij = k: update
  EXPECT_EQ(act(kK, kNone, 1, 0), A::kUpdate);  // z_ij = none: update
  EXPECT_EQ(act(kK, kM, 1, 9, 2, 1), A::kUpdate);  // z_ij = m: s_km > s_im ...
  EXPECT_EQ(act(kK, kM, 9, 1, 1, 2), A::kUpdate);  // ... or y_kj > y_ij
  EXPECT_EQ(act(kK, kM, 1, 9, 1, 2), A::kLeave);
  EXPECT_EQ(act(kK, kM, 5, 5, 1, 1), A::kUpdate);  // tie: sender 1 beats m = 2
}

TEST(CbbaTable, SenderThinksTheReceiverWins) {
  EXPECT_EQ(act(kI, kI, 5, 5), A::kLeave);
  EXPECT_EQ(act(kI, kK, 5, 5), A::kReset);
  EXPECT_EQ(act(kI, kM, 5, 5, 2, 1), A::kReset);  // s_km > s_im
  EXPECT_EQ(act(kI, kM, 5, 5, 1, 1), A::kLeave);
  EXPECT_EQ(act(kI, kNone, 5, 0), A::kLeave);
}

TEST(CbbaTable, SenderThinksAThirdAgentWins) {
  EXPECT_EQ(act(kM, kI, 6, 5, 2, 1), A::kUpdate);  // z_ij = i: s_km > s_im and y_kj > y_ij
  EXPECT_EQ(act(kM, kI, 6, 5, 1, 1), A::kLeave);
  EXPECT_EQ(act(kM, kI, 4, 5, 2, 1), A::kLeave);
  EXPECT_EQ(act(kM, kK, 1, 9, 2, 1), A::kUpdate);  // z_ij = k: s_km > s_im update, else reset
  EXPECT_EQ(act(kM, kK, 9, 1, 1, 1), A::kReset);
  EXPECT_EQ(act(kM, kM, 1, 9, 2, 1), A::kUpdate);  // z_ij = m: s_km > s_im update
  EXPECT_EQ(act(kM, kM, 9, 1, 1, 2), A::kLeave);
  // z_ij = n: update if both newer; update if m newer and y_kj > y_ij; reset if n newer and
  // the receiver's m newer; else leave.
  EXPECT_EQ(act(kM, kN, 1, 9, 2, 1, 2, 1), A::kUpdate);
  EXPECT_EQ(act(kM, kN, 9, 1, 2, 1, 1, 1), A::kUpdate);
  EXPECT_EQ(act(kM, kN, 1, 9, 2, 1, 1, 1), A::kLeave);
  EXPECT_EQ(act(kM, kN, 9, 1, 1, 2, 2, 1), A::kReset);
  EXPECT_EQ(act(kM, kN, 9, 1, 1, 1, 2, 1), A::kLeave);  // s_im = s_km: neither rule
  EXPECT_EQ(act(kM, kNone, 1, 0, 2, 1), A::kUpdate);  // z_ij = none: s_km > s_im update
  EXPECT_EQ(act(kM, kNone, 1, 0, 1, 1), A::kLeave);
}

TEST(CbbaTable, SenderKnowsNoWinner) {
  EXPECT_EQ(act(kNone, kI, 0, 5), A::kLeave);
  EXPECT_EQ(act(kNone, kK, 0, 5), A::kUpdate);
  EXPECT_EQ(act(kNone, kM, 0, 5, 2, 1), A::kUpdate);
  EXPECT_EQ(act(kNone, kM, 0, 5, 1, 2), A::kLeave);
  EXPECT_EQ(act(kNone, kNone, 0, 0), A::kLeave);
}

TEST(CbbaTable, OutbidsBreaksTiesByLowerIndex) {
  EXPECT_TRUE(cbba_outbids(2, 5, 1, 0));
  EXPECT_TRUE(cbba_outbids(1, 0, 1, 5));
  EXPECT_FALSE(cbba_outbids(1, 5, 1, 0));
  EXPECT_FALSE(cbba_outbids(1, 3, 1, 3));
  EXPECT_TRUE(cbba_outbids(0.5, 3, 0, kNone));
  EXPECT_FALSE(cbba_outbids(0, 3, 0, kNone));  // a zero bid wins nothing
  EXPECT_FALSE(cbba_outbids(9, kNone, 1, 2));
}

CbbaConfig linear(int bundle_length, double c_max) {
  CbbaConfig c;
  c.bundle_length = bundle_length;
  c.c_max = c_max;
  c.scale = 1;
  return c;
}

// A robot at 0 on a line, tasks at 1, 2 and 10. Linear rewards 11 - arrival.
CbbaAgent line_agent(int bundle_length, int agents = 2, int self = 0) {
  const std::vector<double> pos{1, 2, 10};
  CostMatrix tt(3, 3);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      tt.at(a, b) = std::fabs(pos[static_cast<std::size_t>(a)] - pos[static_cast<std::size_t>(b)]);
  return CbbaAgent(self, agents, pos, tt, linear(bundle_length, 10));
}

TEST(CbbaAgent, BuildsByMarginalScoreOnItsPath) {
  CbbaAgent a = line_agent(0);
  EXPECT_TRUE(a.build_bundle(1));
  // First task 0 (reward 10); then task 1 after it (arrival 2, reward 9); then task 2 at the
  // end (arrival 10, reward 1). Bids are the marginal scores.
  EXPECT_EQ(a.bundle(), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(a.path(), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(a.bids(), (std::vector<double>{10, 9, 1}));
  EXPECT_EQ(a.winners(), (std::vector<int>{0, 0, 0}));
  EXPECT_DOUBLE_EQ(a.path_score(), 20);
  EXPECT_FALSE(a.build_bundle(2));  // nothing left to add
  CbbaAgent b = line_agent(2);
  b.build_bundle(1);
  EXPECT_EQ(b.bundle(), (std::vector<int>{0, 1}));  // full at 2
}

TEST(CbbaAgent, InsertsWhereTheScoreIsBest) {
  // Robot at 0, task 0 at 4, task 1 at 5. Agent 1 first holds task 0 with a bid agent 0
  // cannot beat, so agent 0 takes task 1; once agent 1 drops task 0, agent 0 inserts it in
  // front of task 1 (arrival 4, reward 7, no detour) rather than after it (reward 5).
  const CostMatrix tt = CostMatrix::from_rows({{0, 1}, {1, 0}});
  CbbaAgent a(0, 2, std::vector<double>{4, 5}, tt, linear(0, 10));
  a.receive(1, {{100, 0}, {1, kNone}, {0, 1}}, 1);
  a.build_bundle(1);
  EXPECT_EQ(a.bundle(), (std::vector<int>{1}));
  a.receive(1, {{0, 0}, {kNone, kNone}, {0, 2}}, 2);  // z_kj = none, z_ij = k: update
  EXPECT_EQ(a.winners()[0], kNone);
  a.build_bundle(2);
  EXPECT_EQ(a.bundle(), (std::vector<int>{1, 0}));  // in the order added
  EXPECT_EQ(a.path(), (std::vector<int>{0, 1}));    // in the order driven
  EXPECT_EQ(a.bids(), (std::vector<double>{7, 6}));
}

TEST(CbbaAgent, ReleasesEverythingAfterAnOutbidTask) {
  CbbaAgent a = line_agent(0);
  a.build_bundle(1);  // bundle {0, 1, 2}, bids {10, 9, 1}
  CbbaMessage from1{{0, 9.5, 0}, {kNone, 1, kNone}, {0, 1}};  // agent 1 wins task 1 at 9.5
  EXPECT_TRUE(a.receive(1, from1, 1));
  EXPECT_EQ(a.bundle(), (std::vector<int>{0}));
  EXPECT_EQ(a.path(), (std::vector<int>{0}));
  EXPECT_EQ(a.winners(), (std::vector<int>{0, 1, kNone}));  // task 2 reset: bid on the old path
  EXPECT_EQ(a.bids(), (std::vector<double>{10, 9.5, 0}));
  EXPECT_EQ(a.timestamps(), (std::vector<double>{1, 1}));
  EXPECT_TRUE(a.build_bundle(2));  // task 2 again, now straight after task 0 (arrival 10)
  EXPECT_EQ(a.bundle(), (std::vector<int>{0, 2}));
  EXPECT_EQ(a.bids()[2], 1);
  EXPECT_FALSE(a.converged(2, 1));
  EXPECT_TRUE(a.converged(3, 1));
}

TEST(CbbaAgent, TimestampsTakeTheSenderNowAndTheNewerOfTheRest) {
  CbbaAgent a = line_agent(1, 3);
  a.build_bundle(1);
  CbbaMessage m{{0, 0, 0}, {kNone, kNone, kNone}, {7, 2, 4}};
  a.receive(1, m, 3);
  EXPECT_EQ(a.timestamps(), (std::vector<double>{3, 3, 4}));
  m.timestamps = {9, 9, 1};
  a.receive(1, m, 5);
  EXPECT_EQ(a.timestamps(), (std::vector<double>{5, 5, 4}));
}

TEST(CbbaAgent, AnAgentJoiningBelowShiftsWinnersTimestampsAndSelf) {
  CbbaAgent a = line_agent(1, 3, 1);  // agent 1 of 3
  a.build_bundle(1);                  // wins task 0
  CbbaMessage m{{0, 0, 7}, {kNone, kNone, 2}, {0, 0, 4}};
  a.receive(2, m, 3);  // agent 2 holds task 2
  a.add_agent(0);      // a new agent 0: self becomes 2, agent 2 becomes 3
  EXPECT_EQ(a.self(), 2);
  EXPECT_EQ(a.agents(), 4);
  EXPECT_EQ(a.winners(), (std::vector<int>{2, kNone, 3}));
  EXPECT_EQ(a.timestamps(), (std::vector<double>{0, 0, 3, 3}));  // self and sender at 3
  a.add_agent(4);  // at the end: nothing moves
  EXPECT_EQ(a.winners(), (std::vector<int>{2, kNone, 3}));
  EXPECT_EQ(a.agents(), 5);
  // The newcomer outbids it on task 0 (10.5 > 10): the task goes, and with it the bundle.
  CbbaMessage from_new{{10.5, 0, 7}, {0, kNone, 3}, {5, 0, 0, 4, 0}};
  EXPECT_TRUE(a.receive(0, from_new, 6));
  EXPECT_EQ(a.winners()[0], 0);
  EXPECT_TRUE(a.bundle().empty());
  EXPECT_THROW(a.add_agent(6), std::invalid_argument);
  EXPECT_THROW(a.add_agent(-1), std::invalid_argument);
}

TEST(CbbaAgent, RefusesBadMessagesAndKeepsItsState) {
  CbbaAgent a = line_agent(1, 3);
  a.build_bundle(1);
  const CbbaMessage before = a.message();
  const CbbaMessage good{{0, 0, 0}, {kNone, kNone, kNone}, {0, 0, 0}};
  EXPECT_THROW(a.receive(0, good, 2), std::invalid_argument);   // itself
  EXPECT_THROW(a.receive(3, good, 2), std::invalid_argument);   // no such agent
  EXPECT_THROW(a.receive(1, good, 0), std::invalid_argument);   // time must be > 0
  EXPECT_THROW(a.receive(1, good, std::nan("")), std::invalid_argument);
  CbbaMessage bad = good;
  bad.bids.pop_back();
  EXPECT_THROW(a.receive(1, bad, 2), std::invalid_argument);
  bad = good;
  bad.winners[0] = 3;
  EXPECT_THROW(a.receive(1, bad, 2), std::invalid_argument);
  bad = good;
  bad.bids[1] = -1;
  EXPECT_THROW(a.receive(1, bad, 2), std::invalid_argument);
  bad = good;
  bad.timestamps[2] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(a.receive(1, bad, 2), std::invalid_argument);
  EXPECT_EQ(a.message(), before);
  EXPECT_THROW(CbbaAgent(2, 2, std::vector<double>{1}, CostMatrix(), linear(1, 1)),
               std::invalid_argument);
  EXPECT_THROW(CbbaAgent(0, 1, std::vector<double>{1, std::nan("")}, CostMatrix(), linear(1, 1)),
               std::invalid_argument);
  EXPECT_THROW(CbbaAgent(0, 1, std::vector<double>{1, 2}, CostMatrix(), linear(2, 1)),
               std::invalid_argument);  // longer bundles need the task-to-task costs
  EXPECT_THROW(CbbaAgent(0, 1, std::vector<double>{1}, CostMatrix(), CbbaConfig{}),
               std::invalid_argument);  // unresolved c_max
}

TEST(CbbaMessage, RoundTripsExactly) {
  const CbbaMessage m{{0, 0.1, 1e-300, 12345.678901234567}, {-1, 0, 2, 1}, {0, 1.5, 3}};
  const std::string text = encode_cbba_message(m);
  EXPECT_EQ(text, "4|3|0|0.1|1e-300|12345.678901234567|-1|0|2|1|0|1.5|3");
  EXPECT_EQ(decode_cbba_message(text), m);
}

TEST(CbbaMessage, RefusesMalformedText) {
  for (const char* bad :
       {"", "x", "1", "1|1|0|-1", "1|1|0|-1|0|9", "1|1|-1|-1|0", "1|1|inf|-1|0", "1|1|0|1|0",
        "1|1|0|-2|0", "1|1|0|-1|nan", "-1|1|0", "1|0|0|-1", "1|1|0||0", "1|1|0|-1|0 "}) {
    EXPECT_THROW(decode_cbba_message(bad), std::invalid_argument) << "'" << bad << "'";
  }
}

}  // namespace
}  // namespace garcia::alloc
