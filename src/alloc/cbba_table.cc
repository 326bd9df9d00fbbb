#include "alloc/cbba_table.h"

namespace garcia::alloc {

bool cbba_outbids(double y1, int z1, double y2, int z2) {
  if (z1 == kNoWinner) return false;  // "no winner" beats nothing
  if (y1 != y2 || z2 == kNoWinner) return y1 > y2;
  return z1 < z2;
}

namespace {

using A = CbbaAction;

// Row group "sender thinks it wins itself" (z_kj = k).
A sender_wins(int i, int k, double y_kj, double y_ij, int z_ij, std::span<const double> s_k,
              std::span<const double> s_i) {
  if (z_ij == i) return cbba_outbids(y_kj, k, y_ij, i) ? A::kUpdate : A::kLeave;
  if (z_ij == k || z_ij == kNoWinner) return A::kUpdate;
  const auto m = static_cast<std::size_t>(z_ij);  // a third agent m
  return s_k[m] > s_i[m] || cbba_outbids(y_kj, k, y_ij, z_ij) ? A::kUpdate : A::kLeave;
}

// Row group "sender thinks the receiver wins" (z_kj = i).
A sender_says_receiver(int i, int k, int z_ij, std::span<const double> s_k,
                       std::span<const double> s_i) {
  if (z_ij == i || z_ij == kNoWinner) return A::kLeave;
  if (z_ij == k) return A::kReset;
  const auto m = static_cast<std::size_t>(z_ij);
  return s_k[m] > s_i[m] ? A::kReset : A::kLeave;
}

// Row group "sender thinks a third agent m wins" (z_kj = m, m not i or k).
A sender_says_third(int i, int k, double y_kj, int z_kj, double y_ij, int z_ij,
                    std::span<const double> s_k, std::span<const double> s_i) {
  const auto m = static_cast<std::size_t>(z_kj);
  const bool fresher_m = s_k[m] > s_i[m];
  if (z_ij == i) return fresher_m && cbba_outbids(y_kj, z_kj, y_ij, i) ? A::kUpdate : A::kLeave;
  if (z_ij == k) return fresher_m ? A::kUpdate : A::kReset;
  if (z_ij == z_kj || z_ij == kNoWinner) return fresher_m ? A::kUpdate : A::kLeave;
  const auto n = static_cast<std::size_t>(z_ij);  // a fourth agent n
  const bool fresher_n = s_k[n] > s_i[n];
  if (fresher_m && fresher_n) return A::kUpdate;
  if (fresher_m && cbba_outbids(y_kj, z_kj, y_ij, z_ij)) return A::kUpdate;
  if (fresher_n && s_i[m] > s_k[m]) return A::kReset;
  return A::kLeave;
}

// Row group "sender knows no winner" (z_kj = none).
A sender_knows_none(int i, int k, int z_ij, std::span<const double> s_k,
                    std::span<const double> s_i) {
  if (z_ij == i || z_ij == kNoWinner) return A::kLeave;
  if (z_ij == k) return A::kUpdate;
  const auto m = static_cast<std::size_t>(z_ij);
  return s_k[m] > s_i[m] ? A::kUpdate : A::kLeave;
}

}  // namespace

CbbaAction cbba_receiver_action(int i, int k, double y_kj, int z_kj, double y_ij, int z_ij,
                                std::span<const double> s_k, std::span<const double> s_i) {
  if (z_kj == k) return sender_wins(i, k, y_kj, y_ij, z_ij, s_k, s_i);
  if (z_kj == i) return sender_says_receiver(i, k, z_ij, s_k, s_i);
  if (z_kj == kNoWinner) return sender_knows_none(i, k, z_ij, s_k, s_i);
  return sender_says_third(i, k, y_kj, z_kj, y_ij, z_ij, s_k, s_i);
}

}  // namespace garcia::alloc
