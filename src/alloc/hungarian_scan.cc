// Row relaxation kernels for hungarian.cc. Same loop three ways: scalar, AVX2 (4 doubles) and
// AVX-512 (8 doubles, masked stores). The vector ones write d and pred branch-free and leave
// the vector loop only when a lane drops below the best distance so far (rare: a running
// minimum improves O(log n) times), then settle that block lane by lane in order, which keeps
// the scalar loop's "first index of the minimum" exactly. Compiled with per-function target
// attributes and chosen at run time, so the build needs no -march flag.
#include "alloc/hungarian_scan.h"

#include <limits>
#include <stdexcept>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define GARCIA_X86_KERNELS 1
#include <immintrin.h>
#endif

namespace garcia::alloc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Lanes [j, end) in scalar, continuing a running minimum (best, jb).
inline void relax_tail(const double* c, const double* v, double u1, double* d, int* pred, int row,
                       int j, int end, double& best, int& jb) {
  for (; j < end; ++j) {
    const double h = (c[j] - v[j]) - u1;
    double dj = d[j];
    if (h < dj) {
      dj = h;
      d[j] = h;
      pred[j] = row;
    }
    if (dj < best) {
      best = dj;
      jb = j;
    }
  }
}

int relax_scalar(const double* c, const double* v, double u1, double* d, int* pred, int row,
                 int n) {
  double best = kInf;
  int jb = -1;
  relax_tail(c, v, u1, d, pred, row, 0, n, best, jb);
  return jb;
}

#ifdef GARCIA_X86_KERNELS
// The block [j, j + w) holds a lane below best: settle it in index order (d already updated).
inline void settle_block(const double* d, int j, int w, double& best, int& jb) {
  for (int k = j; k < j + w; ++k)
    if (d[k] < best) {
      best = d[k];
      jb = k;
    }
}

__attribute__((target("avx2"))) int relax_avx2(const double* c, const double* v, double u1,
                                               double* d, int* pred, int row, int n) {
  const __m256d vu1 = _mm256_set1_pd(u1);
  const __m128i vrow = _mm_set1_epi32(row);
  const __m256i odd_lanes = _mm256_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6);  // 64-bit masks -> 32
  double best = kInf;
  int jb = -1;
  __m256d vbest = _mm256_set1_pd(kInf);
  int j = 0;
  for (; j + 4 <= n; j += 4) {
    const __m256d h =
        _mm256_sub_pd(_mm256_sub_pd(_mm256_loadu_pd(c + j), _mm256_loadu_pd(v + j)), vu1);
    const __m256d dold = _mm256_loadu_pd(d + j);
    const __m256d lower = _mm256_cmp_pd(h, dold, _CMP_LT_OQ);
    const __m256d dnew = _mm256_blendv_pd(dold, h, lower);
    _mm256_storeu_pd(d + j, dnew);
    const __m128i mask32 =
        _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(_mm256_castpd_si256(lower), odd_lanes));
    _mm_maskstore_epi32(pred + j, mask32, vrow);
    if (_mm256_movemask_pd(_mm256_cmp_pd(dnew, vbest, _CMP_LT_OQ))) {
      settle_block(d, j, 4, best, jb);
      vbest = _mm256_set1_pd(best);
    }
  }
  relax_tail(c, v, u1, d, pred, row, j, n, best, jb);
  return jb;
}

__attribute__((target("avx512f,avx512vl"))) int relax_avx512(const double* c, const double* v,
                                                             double u1, double* d, int* pred,
                                                             int row, int n) {
  const __m512d vu1 = _mm512_set1_pd(u1);
  const __m256i vrow = _mm256_set1_epi32(row);
  double best = kInf;
  int jb = -1;
  __m512d vbest = _mm512_set1_pd(kInf);
  int j = 0;
  for (; j + 8 <= n; j += 8) {
    const __m512d h =
        _mm512_sub_pd(_mm512_sub_pd(_mm512_loadu_pd(c + j), _mm512_loadu_pd(v + j)), vu1);
    const __m512d dold = _mm512_loadu_pd(d + j);
    const __mmask8 lower = _mm512_cmp_pd_mask(h, dold, _CMP_LT_OQ);
    _mm512_mask_storeu_pd(d + j, lower, h);
    _mm256_mask_storeu_epi32(pred + j, lower, vrow);
    const __m512d dnew = _mm512_mask_blend_pd(lower, dold, h);
    if (_mm512_cmp_pd_mask(dnew, vbest, _CMP_LT_OQ)) {
      settle_block(d, j, 8, best, jb);
      vbest = _mm512_set1_pd(best);
    }
  }
  relax_tail(c, v, u1, d, pred, row, j, n, best, jb);
  return jb;
}
#endif

using RelaxFn = int (*)(const double*, const double*, double, double*, int*, int, int);

RelaxFn kernel_fn(ScanKernel k) {
  switch (k) {
    case ScanKernel::kScalar:
      return relax_scalar;
#ifdef GARCIA_X86_KERNELS
    case ScanKernel::kAvx2:
      return relax_avx2;
    case ScanKernel::kAvx512:
      return relax_avx512;
#endif
    default:
      return nullptr;
  }
}

ScanKernel best_kernel() {
#ifdef GARCIA_X86_KERNELS
  __builtin_cpu_init();  // may run before other constructors
#endif
  if (scan_kernel_available(ScanKernel::kAvx512)) return ScanKernel::kAvx512;
  if (scan_kernel_available(ScanKernel::kAvx2)) return ScanKernel::kAvx2;
  return ScanKernel::kScalar;
}

ScanKernel chosen() {  // decided once, on first use
  static const ScanKernel k = best_kernel();
  return k;
}

}  // namespace

bool scan_kernel_available(ScanKernel k) {
  switch (k) {
    case ScanKernel::kAuto:
    case ScanKernel::kScalar:
      return true;
#ifdef GARCIA_X86_KERNELS
    case ScanKernel::kAvx2:
      return __builtin_cpu_supports("avx2");
    case ScanKernel::kAvx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
#endif
    default:
      return false;
  }
}

const char* scan_kernel_name() {
  switch (chosen()) {
    case ScanKernel::kAvx512:
      return "avx512";
    case ScanKernel::kAvx2:
      return "avx2";
    default:
      return "scalar";
  }
}

int relax_row(const double* c, const double* v, double u1, double* d, int* pred, int row, int n) {
  static const RelaxFn fn = kernel_fn(chosen());
  return fn(c, v, u1, d, pred, row, n);
}

int relax_row_with(ScanKernel k, const double* c, const double* v, double u1, double* d, int* pred,
                   int row, int n) {
  if (k == ScanKernel::kAuto) return relax_row(c, v, u1, d, pred, row, n);
  if (!scan_kernel_available(k)) throw std::invalid_argument("scan kernel not available here");
  return kernel_fn(k)(c, v, u1, d, pred, row, n);
}

}  // namespace garcia::alloc
