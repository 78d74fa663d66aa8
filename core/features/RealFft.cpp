#include "core/features/RealFft.h"

#include <cassert>
#include <fftw3.h>
#include <mutex>

namespace twh {

namespace {

// FFTW's planner is not thread-safe; executing a plan is.
std::mutex& plannerMutex() {
  static std::mutex mutex;
  return mutex;
}

} // namespace

struct RealFft::State {
  int size = 0;
  float* input = nullptr;
  fftwf_complex* output = nullptr;
  fftwf_plan plan = nullptr;

  ~State() {
    std::lock_guard lock(plannerMutex());
    if (plan) fftwf_destroy_plan(plan);
    fftwf_free(output);
    fftwf_free(input);
  }
};

RealFft::RealFft(int size) : state_(std::make_unique<State>()) {
  assert(size >= 2 && (size & (size - 1)) == 0);
  State& s = *state_;
  s.size = size;
  std::lock_guard lock(plannerMutex());
  s.input = fftwf_alloc_real(std::size_t(size));
  s.output = fftwf_alloc_complex(std::size_t(size / 2 + 1));
  s.plan = fftwf_plan_dft_r2c_1d(size, s.input, s.output, FFTW_ESTIMATE | FFTW_PRESERVE_INPUT);
  for (int i = 0; i < size; ++i)
    s.input[i] = 0.0f;
}

RealFft::RealFft(RealFft&&) noexcept = default;
RealFft& RealFft::operator=(RealFft&&) noexcept = default;
RealFft::~RealFft() = default;

int RealFft::size() const {
  return state_->size;
}

std::span<float> RealFft::input() {
  return {state_->input, std::size_t(state_->size)};
}

void RealFft::powerSpectrum(std::span<float> power) {
  State& s = *state_;
  assert(power.size() <= std::size_t(s.size / 2 + 1));
  fftwf_execute(s.plan);
  for (std::size_t k = 0; k < power.size(); ++k) {
    const float re = s.output[k][0];
    const float im = s.output[k][1];
    power[k] = re * re + im * im;
  }
}

} // namespace twh
