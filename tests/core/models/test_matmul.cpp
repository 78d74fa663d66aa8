// oneDNN's products (core/models/Matmul.h) against a double-precision product, for the views
// the models hand them: transposed and strided operands, a bias, accumulation, packed right
// matrices, empty inner dimensions.
#include "core/models/Matmul.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

using namespace twh;

namespace {

std::vector<float> randomValues(std::size_t count, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  std::vector<float> v(count);
  for (float& x : v)
    x = uniform(random);
  return v;
}

float at(const MatrixRef& m, std::int64_t i, std::int64_t j) {
  return m.data[i * m.rowStride + j * m.columnStride];
}

/// The largest difference between out and `before` + a * b (+ bias), in double precision.
double largestError(const MatrixRef& a, const MatrixRef& b, const MatrixRef& out,
                    const std::vector<float>& before, const float* bias) {
  double largest = 0.0;
  for (std::int64_t i = 0; i < out.rows; ++i)
    for (std::int64_t j = 0; j < out.columns; ++j) {
      double expected = before.empty() ? 0.0 : before[std::size_t(i * out.columns + j)];
      if (bias) expected += bias[j];
      for (std::int64_t k = 0; k < a.columns; ++k)
        expected += double(at(a, i, k)) * double(at(b, k, j));
      largest = std::max(largest, std::fabs(expected - double(at(out, i, j))));
    }
  return largest;
}

} // namespace

TEST_CASE("multiply matches a double product for plain, transposed and strided views") {
  const std::int64_t m = 37, k = 53, n = 29;
  std::vector<float> a = randomValues(std::size_t(m * k), 1);
  std::vector<float> bT = randomValues(std::size_t(n * k), 2); // stored n x k: b transposed
  std::vector<float> out(std::size_t(m * n), 7.0f);
  const MatrixRef left{a.data(), m, k, k, 1};
  const MatrixRef right = MatrixRef{bT.data(), n, k, k, 1}.transposed();
  const MatrixRef product{out.data(), m, n, n, 1};
  multiply(left, right, product);
  CHECK(largestError(left, right, product, {}, nullptr) < 1e-4);

  // Every other row of a wider matrix, a bias, and accumulation into what is there.
  std::vector<float> wide = randomValues(std::size_t(2 * m * (k + 5)), 3);
  const MatrixRef strided{wide.data() + 2, m, k, 2 * (k + 5), 1};
  const std::vector<float> bias = randomValues(std::size_t(n), 4);
  const std::vector<float> before = out;
  multiply(strided, right, product, true, bias.data());
  CHECK(largestError(strided, right, product, before, bias.data()) < 1e-4);
  // A wrong bias or a lost accumulation would be off by about 1 somewhere.
  CHECK(largestError(strided, right, product, {}, bias.data()) > 0.5);
}

TEST_CASE("multiply of an empty inner dimension is the bias, or what was there") {
  std::vector<float> out(6, 3.0f);
  const MatrixRef product{out.data(), 2, 3, 3, 1};
  const std::vector<float> bias{1.0f, 2.0f, 4.0f};
  multiply({nullptr, 2, 0, 0, 1}, {nullptr, 0, 3, 3, 1}, product, false, bias.data());
  CHECK(out == std::vector<float>{1, 2, 4, 1, 2, 4});
  multiply({nullptr, 2, 0, 0, 1}, {nullptr, 0, 3, 3, 1}, product, true);
  CHECK(out == std::vector<float>{1, 2, 4, 1, 2, 4});
}

TEST_CASE("a packed right matrix multiplies as multiply does, step after step") {
  // A recurrence's shapes: 16 rows of hidden states (row stride of a batch x frames x r
  // tensor) against a 4r x r weight seen transposed, into 4r-wide gates that it adds to.
  const std::int64_t rows = 16, r = 40, frames = 5;
  std::vector<float> weight = randomValues(std::size_t(4 * r * r), 5);
  const MatrixRef weightT = MatrixRef{weight.data(), 4 * r, r, r, 1}.transposed();
  std::vector<float> hidden = randomValues(std::size_t(rows * frames * r), 6);
  const PackedRightMatrix adding(weightT, rows, frames * r, 4 * r, true);
  const PackedRightMatrix overwriting(weightT, rows, frames * r, 4 * r, false);
  for (std::int64_t t = 0; t < frames; ++t) {
    const MatrixRef left{hidden.data() + t * r, rows, r, frames * r, 1};
    std::vector<float> gates = randomValues(std::size_t(rows * 4 * r), 7 + std::uint32_t(t));
    const std::vector<float> before = gates;
    const MatrixRef out{gates.data(), rows, 4 * r, 4 * r, 1};
    adding.multiply(left.data, gates.data());
    CHECK(largestError(left, weightT, out, before, nullptr) < 1e-4);
    overwriting.multiply(left.data, gates.data());
    CHECK(largestError(left, weightT, out, {}, nullptr) < 1e-4);
  }
  // Packing copies: changing the source afterwards changes nothing.
  std::vector<float> gates(std::size_t(rows * 4 * r));
  overwriting.multiply(hidden.data(), gates.data());
  const std::vector<float> first = gates;
  weight.assign(weight.size(), 0.0f);
  overwriting.multiply(hidden.data(), gates.data());
  CHECK(gates == first);
}

TEST_CASE("the oneDNN matmul rate and kernels are reported") {
  CHECK(measureOnednnMatmulGflops(200, 2) > 0.1);
  CHECK_FALSE(matmulKernels().empty());
}
