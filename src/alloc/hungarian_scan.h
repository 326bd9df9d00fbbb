// The inner loop of the Hungarian (Jonker-Volgenant) solver: one row's relaxation of the
// shortest-path distances, over contiguous arrays, in SIMD where the CPU has it. Every kernel
// gives bit-identical results (same arithmetic, same first-index tie rule), so robots on
// different CPUs still compute the same assignment.
#pragma once

namespace garcia::alloc {

// Which implementation relax_row() uses; kAuto picks the widest the CPU runs.
enum class ScanKernel { kAuto, kScalar, kAvx2, kAvx512 };

// For j in [0, n): h = (c[j] - v[j]) - u1; where h < d[j], sets d[j] = h and pred[j] = row.
// Returns the first j with the smallest d[j] afterwards (-1 when every d[j] is +inf).
// c: the row's costs; v: column duals (-inf marks a column that must not be lowered).
int relax_row(const double* c, const double* v, double u1, double* d, int* pred, int row, int n);
int relax_row_with(ScanKernel k, const double* c, const double* v, double u1, double* d, int* pred,
                   int row, int n);        // as relax_row(), forcing a kernel (tests)
bool scan_kernel_available(ScanKernel k);  // this CPU can run k
const char* scan_kernel_name();            // the kernel relax_row() uses: "avx512", ...

}  // namespace garcia::alloc
