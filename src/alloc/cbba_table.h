// CBBA's conflict resolution (Choi, Brunet and How, "Consensus-Based Decentralized Auctions
// for Robust Task Allocation", IEEE T-RO 2009): the receiver's action for one task when agent
// i receives agent k's winning bids y_k, winners z_k and timestamps s_k, as the paper's Table I.
#pragma once

#include <span>

namespace garcia::alloc {

inline constexpr int kNoWinner = -1;  // z entry of a task nobody is known to win

// What the receiver does with its entry for the task (Table I; the default is leave).
enum class CbbaAction {
  kLeave,   // keep y_ij, z_ij
  kUpdate,  // y_ij = y_kj, z_ij = z_kj
  kReset,   // y_ij = 0, z_ij = none
};

// True when bid `y1` of winner `z1` beats bid `y2` of winner `z2`: a higher bid, or on equal
// bids the lower agent index. Any bid beats "no winner" only if it is above `y2` (0 after a
// reset), as the paper's strict y > y. Used for every "y_kj > y_ij" of the table and for
// the bundle's h_ij = I(c_ij > y_ij), so ties break the same way everywhere.
bool cbba_outbids(double y1, int z1, double y2, int z2);

// Table I for one task j: receiver `i`, sender `k`; y_kj/z_kj as sent, y_ij/z_ij as held;
// s_k, s_i the sender's and the receiver's timestamp vectors (one per agent) before this
// message updates them. z entries are agent indices or kNoWinner.
CbbaAction cbba_receiver_action(int i, int k, double y_kj, int z_kj, double y_ij, int z_ij,
                                std::span<const double> s_k, std::span<const double> s_i);

}  // namespace garcia::alloc
