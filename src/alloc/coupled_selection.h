// Coupled selection (Molnar and Starke), the selection equations as published:
//   dx_ij/dt = kappa x_ij (1 - x_ij^2 - beta sum_{i'!=i} x_i'j^2 - beta sum_{j'!=j} x_ij'^2)
// run distributed: robot i integrates its own row from the round's matrix (every robot's row as
// received, its own included) and publishes it (XPREF) until the matrix has converged.
//  - Stability: at a permutation matrix a 0 entry grows at kappa(1 - 2 beta), so beta > 1/2
//    suffices for square problems; an entry whose column (or row) is unmatched grows at
//    kappa(1 - beta), so rectangular problems need beta > 1. The default beta = 1.5 serves
//    both (a robot with no free target then settles at all zeros; a free target pulls in a
//    robot that holds none).
//  - Step: exponential Euler, x <- x exp(kappa dt g) with g the bracket above, which is the
//    equation's exact solution over dt with g frozen: x stays positive, same fixed points.
//    kappa*dt must be in (0, 1); at the 1 entries the step contracts by (1 - 2 kappa dt).
//    Values never drop below `floor`, so float rounding on the wire cannot pin one at 0, and
//    shrink by at most a factor exp(max_shrink) per step: with many robots the inhibition
//    terms start large (every entry ~0.5) and would otherwise flatten the whole matrix to the
//    floor in one step, erasing who led. Near the fixed points |kappa dt g| is small and the
//    limit is inactive, so fixed points and their stability are the equation's.
//  - Start: the thesis's 1 - d/d_max (d_max = the robot's farthest target), mapped into
//    [init_low, init_high] so that no entry starts at the fixed point 0, plus a deterministic
//    jitter below `jitter` from hash_draw(seed, row, target) that breaks exact symmetry.
//  - Converged: every entry within `tolerance` of 0 or 1. The robots evaluate that on the same
//    matrix, so they stop in the same round with the same answer: the 1 entries if they form
//    a valid assignment; otherwise (or at max_iterations) converged = false and the entries
//    above 1/2 (the first per row and column) are taken.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "alloc/allocator.h"

namespace garcia::alloc {

struct CoupledSelectionConfig {
  double kappa = 1.0;         // time scale
  double beta = 1.5;          // coupling strength (> 1/2 square, > 1 rectangular)
  double dt = 0.5;            // step; kappa*dt in (0, 1)
  int max_iterations = 5000;  // rounds before giving up
  double tolerance = 1e-3;    // distance to 0 or 1 that counts as converged
  double floor = 1e-6;        // smallest value an entry may take
  double max_shrink = 1.0;    // largest decrease of log(x) in one step
  double init_low = 0.1;      // initial value of the farthest target
  double init_high = 0.9;     // initial value of a target at distance 0
  double jitter = 1e-3;       // size of the deterministic symmetry-breaking perturbation
  std::uint64_t seed = 0;     // seed of that perturbation (same on every robot)
};
CoupledSelectionConfig coupled_selection_config_from(const Params& params);  // throws

// The published right-hand side's bracket for entry (i, j) of a rows x cols matrix.
double selection_growth(std::span<const double> x, int rows, int cols, int i, int j, double beta);

class CoupledSelectionRobot : public DistributedAllocator {
 public:
  explicit CoupledSelectionRobot(CoupledSelectionConfig config = {});
  WireFormat wire() const override { return WireFormat::kXPref; }
  std::vector<double> begin(int robots, int self_row, std::span<const double> own_costs) override;
  Step advance(int round, const std::vector<std::vector<double>>& received) override;

 private:
  CoupledSelectionConfig config_;  // parameters
  int rows_ = 0;                   // robots n
  int cols_ = 0;                   // targets m
  int self_ = 0;                   // this robot's row
};

}  // namespace garcia::alloc
