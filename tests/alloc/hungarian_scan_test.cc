#include "alloc/hungarian_scan.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "core/rng.h"

namespace garcia::alloc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Case {
  std::vector<double> c, v, d;
  std::vector<int> pred;
  double u1 = 0;
};

// Costs with ties (values on a coarse grid), some settled columns (v = -inf), some distances
// still +inf, lengths that are not multiples of the vector width.
Case random_case(Rng& rng, int n) {
  Case k;
  for (int j = 0; j < n; ++j) {
    k.c.push_back(static_cast<double>(rng.uniform_int(0, 20)) * 0.5);
    k.v.push_back(rng.uniform() < 0.1 ? -kInf : static_cast<double>(rng.uniform_int(-4, 4)));
    k.d.push_back(rng.uniform() < 0.2 ? kInf : static_cast<double>(rng.uniform_int(0, 30)) * 0.5);
    k.pred.push_back(-1);
  }
  k.u1 = static_cast<double>(rng.uniform_int(-3, 3));
  return k;
}

// The scalar loop as the kernels document it, written out here.
int expected(Case& k, int row) {
  double best = kInf;
  int jb = -1;
  for (std::size_t j = 0; j < k.c.size(); ++j) {
    const double h = (k.c[j] - k.v[j]) - k.u1;
    if (h < k.d[j]) k.d[j] = h, k.pred[j] = row;
    if (k.d[j] < best) best = k.d[j], jb = static_cast<int>(j);
  }
  return jb;
}

TEST(HungarianScan, EveryKernelMatchesTheScalarLoopBitForBit) {
  ASSERT_TRUE(scan_kernel_available(ScanKernel::kScalar));
  std::vector<ScanKernel> kernels = {ScanKernel::kAuto, ScanKernel::kScalar};
  for (ScanKernel k : {ScanKernel::kAvx2, ScanKernel::kAvx512})
    if (scan_kernel_available(k)) kernels.push_back(k);
  Rng rng(7);
  for (int t = 0; t < 400; ++t) {
    const int n = static_cast<int>(rng.uniform_int(1, 70));
    const Case base = random_case(rng, n);
    Case want = base;
    const int jb = expected(want, 5);
    for (ScanKernel k : kernels) {
      Case got = base;
      EXPECT_EQ(relax_row_with(k, got.c.data(), got.v.data(), got.u1, got.d.data(), got.pred.data(),
                               5, n),
                jb)
          << "kernel " << static_cast<int>(k) << " n " << n;
      EXPECT_EQ(got.d, want.d) << "kernel " << static_cast<int>(k);
      EXPECT_EQ(got.pred, want.pred) << "kernel " << static_cast<int>(k);
    }
  }
}

TEST(HungarianScan, AllInfiniteGivesMinusOne) {
  std::vector<double> c(9, 1.0), v(9, -kInf), d(9, kInf);
  std::vector<int> pred(9, -1);
  EXPECT_EQ(relax_row(c.data(), v.data(), 0.0, d.data(), pred.data(), 0, 9), -1);
  EXPECT_EQ(pred, std::vector<int>(9, -1));
  EXPECT_NE(std::string(scan_kernel_name()), "");
}

}  // namespace
}  // namespace garcia::alloc
