#pragma once

#include <cstdint>
#include <memory>
#include <string>

// Matrix products by oneDNN's matmul (its brgemm kernels), for the models' training steps.
// OpenBLAS multiplies with the kernels OPENBLAS_CORETYPE names (this machine's environment
// pins AVX2 ones, which older OpenBLAS builds need on some processors); oneDNN picks its
// kernels from the processor itself, and with weights packed once it keeps its rate at the
// 16-row products of a recurrence step, where OpenBLAS packs the weights on every call.
// A product runs on the calling thread's OpenMP thread count (torch::set_num_threads).
// No torch or oneDNN types here: this header is included by the architecture files.

namespace twh {

/// A float matrix in memory: element (i, j) at data[i * rowStride + j * columnStride], so a
/// transposed view of a row-major matrix swaps the two strides.
struct MatrixRef {
  float* data = nullptr;
  std::int64_t rows = 0, columns = 0;
  std::int64_t rowStride = 0, columnStride = 1;

  MatrixRef transposed() const { return {data, columns, rows, columnStride, rowStride}; }
};

/// out = a * b (+ bias, n values added to every row), or out += that with `accumulate`;
/// a: m x k, b: k x n, out: m x n.
void multiply(const MatrixRef& a, const MatrixRef& b, const MatrixRef& out, bool accumulate = false,
              const float* bias = nullptr);

/// A right-hand matrix packed once into the kernels' layout, for many products with
/// left-hand matrices of one shape and strides (a recurrence's steps): each product reads
/// the packed copy where multiply() would lay the matrix out again.
class PackedRightMatrix {
public:
  /// Packs b (k x n) for products a * b with a of `rows` rows and row stride
  /// `leftRowStride`, into outputs of row stride `outRowStride` that the products overwrite,
  /// or add to with `accumulate`.
  PackedRightMatrix(const MatrixRef& b, std::int64_t rows, std::int64_t leftRowStride,
                    std::int64_t outRowStride, bool accumulate);
  ~PackedRightMatrix();
  PackedRightMatrix(const PackedRightMatrix&) = delete;
  PackedRightMatrix& operator=(const PackedRightMatrix&) = delete;

  /// out (rows x n) = a * b, or += a * b; a and out of the constructor's shape and strides,
  /// only their data pointers new.
  void multiply(const float* a, float* out) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The best rate of `repeats` n x n products by multiply(), in GFLOP/s, after 1.5 s of
/// warm-up products (as measureMatmulGflops does for libtorch's mm).
double measureOnednnMatmulGflops(int n, int repeats);

/// The kernels oneDNN runs a 2000 x 2000 product with, as it names them (e.g.
/// "brg:avx512_core"), for benchmark reports.
std::string matmulKernels();

} // namespace twh
