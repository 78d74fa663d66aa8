#include "core/models/Matmul.h"

#include <algorithm>
#include <chrono>
#include <oneapi/dnnl/dnnl.hpp>
#include <unordered_map>
#include <vector>

namespace twh {

namespace {

using dnnl::memory;

const dnnl::engine& cpuEngine() {
  static const dnnl::engine engine(dnnl::engine::kind::cpu, 0);
  return engine;
}

/// Each thread its own in-order stream: a stream is not for concurrent use.
dnnl::stream& threadStream() {
  thread_local dnnl::stream stream(cpuEngine());
  return stream;
}

memory::desc descOf(const MatrixRef& m) {
  return memory::desc({m.rows, m.columns}, memory::data_type::f32,
                      memory::dims{m.rowStride, m.columnStride});
}

memory::desc biasDesc(std::int64_t columns) {
  return memory::desc({1, columns}, memory::data_type::f32, memory::format_tag::ab);
}

dnnl::primitive_attr accumulating(bool accumulate) {
  dnnl::primitive_attr attr;
  if (accumulate) {
    dnnl::post_ops ops;
    ops.append_sum(1.0f);
    attr.set_post_ops(ops);
  }
  return attr;
}

} // namespace

void multiply(const MatrixRef& a, const MatrixRef& b, const MatrixRef& out, bool accumulate,
              const float* bias) {
  if (out.rows == 0 || out.columns == 0) return;
  if (a.columns == 0) { // an empty sum: oneDNN refuses zero-sized inner dimensions
    for (std::int64_t i = 0; i < out.rows; ++i)
      for (std::int64_t j = 0; j < out.columns; ++j) {
        float& value = out.data[i * out.rowStride + j * out.columnStride];
        value = (accumulate ? value : 0.0f) + (bias ? bias[j] : 0.0f);
      }
    return;
  }
  const dnnl::engine& engine = cpuEngine();
  const memory::desc aDesc = descOf(a), bDesc = descOf(b), outDesc = descOf(out);
  // oneDNN's primitive cache makes a repeated shape's creation a lookup (a few microseconds).
  const dnnl::matmul::desc desc =
      bias ? dnnl::matmul::desc(aDesc, bDesc, biasDesc(b.columns), outDesc)
           : dnnl::matmul::desc(aDesc, bDesc, outDesc);
  const dnnl::matmul product(dnnl::matmul::primitive_desc(desc, accumulating(accumulate), engine));
  std::unordered_map<int, memory> arguments{{DNNL_ARG_SRC, memory(aDesc, engine, a.data)},
                                            {DNNL_ARG_WEIGHTS, memory(bDesc, engine, b.data)},
                                            {DNNL_ARG_DST, memory(outDesc, engine, out.data)}};
  if (bias)
    arguments.emplace(DNNL_ARG_BIAS, memory(biasDesc(b.columns), engine, const_cast<float*>(bias)));
  dnnl::stream& stream = threadStream();
  product.execute(stream, arguments);
  stream.wait();
}

struct PackedRightMatrix::Impl {
  memory::desc left, out;
  memory packed;
  dnnl::matmul product;
};

PackedRightMatrix::PackedRightMatrix(const MatrixRef& b, std::int64_t rows,
                                     std::int64_t leftRowStride, std::int64_t outRowStride,
                                     bool accumulate)
    : impl_(std::make_unique<Impl>()) {
  const dnnl::engine& engine = cpuEngine();
  impl_->left = descOf({nullptr, rows, b.rows, leftRowStride, 1});
  impl_->out = descOf({nullptr, rows, b.columns, outRowStride, 1});
  const memory::desc anyLayout({b.rows, b.columns}, memory::data_type::f32,
                               memory::format_tag::any);
  const dnnl::matmul::primitive_desc pd(dnnl::matmul::desc(impl_->left, anyLayout, impl_->out),
                                        accumulating(accumulate), engine);
  impl_->product = dnnl::matmul(pd);
  impl_->packed = memory(pd.weights_desc(), engine);
  memory plain(descOf(b), engine, b.data);
  dnnl::stream& stream = threadStream();
  dnnl::reorder(plain, impl_->packed).execute(stream, plain, impl_->packed);
  stream.wait();
}

PackedRightMatrix::~PackedRightMatrix() = default;

void PackedRightMatrix::multiply(const float* a, float* out) const {
  const dnnl::engine& engine = cpuEngine();
  dnnl::stream& stream = threadStream();
  impl_->product.execute(stream,
                         {{DNNL_ARG_SRC, memory(impl_->left, engine, const_cast<float*>(a))},
                          {DNNL_ARG_WEIGHTS, impl_->packed},
                          {DNNL_ARG_DST, memory(impl_->out, engine, out)}});
  stream.wait();
}

double measureOnednnMatmulGflops(int n, int repeats) {
  std::vector<float> a(std::size_t(n) * std::size_t(n), 0.5f), b(a.size(), 0.25f), c(a.size());
  const MatrixRef left{a.data(), n, n, n, 1}, right{b.data(), n, n, n, 1},
      out{c.data(), n, n, n, 1};
  const auto warmUp = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - warmUp < std::chrono::milliseconds(1500))
    multiply(left, right, out);
  double best = 0.0;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    multiply(left, right, out);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    best = std::max(best, 2.0 * double(n) * n * n / seconds / 1e9);
  }
  return best;
}

std::string matmulKernels() {
  const MatrixRef square{nullptr, 2000, 2000, 2000, 1};
  const memory::desc desc = descOf(square);
  const dnnl::matmul::primitive_desc pd(dnnl::matmul::desc(desc, desc, desc), cpuEngine());
  return pd.impl_info_str();
}

} // namespace twh
