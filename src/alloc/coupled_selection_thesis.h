// Coupled selection as Appendix C lists it (ComputeOwnCoupledSelectionPrefs, TaskDecision,
// DetermineConvergedNumber, DetermineOwnPrefs), to reproduce the thesis's convergence failures.
//  - Start: x_j = 1 - d_j / d_max in float (the farthest target starts at 0 and stays there).
//  - Update of the own row, in place and in target order (later entries see earlier new ones):
//      if x == 1: skip (and the row counts as converged);
//      x += kappa x (1 - (x^2 - B colsum^2 - B2 rowsum^2))   -- the listing's parenthesis
//    with colsum = sum of the column without this row, rowsum = sum of the row without this
//    column; then x <= 0.00001 -> 0, x >= 0.99999 -> 1. kappa = B = B2 = 1 as listed.
//  - Decided = (own row had a 1 before the update) + the number of 1 entries in the other rows
//    of this robot's matrix (its new row, the others' received ones); done when decided equals
//    min(n, m) exactly. A single robot with a single target takes it without iterating.
//  - Arithmetic in float throughout, as the listing compiled in 2008 (C++98: pow(float, int)
//    is float); the clamps compare with double constants, as listed.
//  - On the wire (WireFormat::kThesisPref) it speaks Appendix C: the round-0 vector is the
//    initial PREF, every later one a plain PREF; its matrix puts itself last. Row order changes
//    no value here (the sums run over all other rows), only the order of the assignment.
//  - Each robot decides on its own matrix, so robots may stop in different rounds or disagree.
//    Where a thesis robot that stopped would leave the others waiting for a PREF that never
//    comes, ours keeps answering with its final row; the rest stop at max_iterations at worst.
#pragma once

#include <span>
#include <vector>

#include "alloc/allocator.h"

namespace garcia::alloc {

struct ThesisSelectionConfig {
  float kappa = 1.0f;         // the listing's kappa
  float beta = 1.0f;          // B (column coupling)
  float beta2 = 1.0f;         // B2 (row coupling)
  int max_iterations = 1000;  // rounds before giving up (the thesis waited for STOP)
};
ThesisSelectionConfig thesis_selection_config_from(const Params& params);  // throws

class ThesisCoupledSelectionRobot : public DistributedAllocator {
 public:
  explicit ThesisCoupledSelectionRobot(ThesisSelectionConfig config = {}) : config_(config) {}
  WireFormat wire() const override { return WireFormat::kThesisPref; }
  std::vector<double> begin(int robots, int self_row, std::span<const double> own_costs) override;
  Step advance(int round, const std::vector<std::vector<double>>& received) override;

 private:
  ThesisSelectionConfig config_;  // parameters
  int rows_ = 0;                  // robots n
  int cols_ = 0;                  // targets m
  int self_ = 0;                  // this robot's row
  bool done_ = false;             // decided already
  int last_decided_ = 0;          // the last round's decided count (for the detail)
  Step final_;                    // the answer once decided
};

}  // namespace garcia::alloc
