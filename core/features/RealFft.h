#pragma once

#include <memory>
#include <span>

namespace twh {

/// Unnormalised real-input FFT of a fixed size (FFTW, single precision, an estimated plan
/// so results are reproducible run to run), giving the power spectrum |X[k]|^2. Owns its
/// aligned buffers; movable, not copyable; use one instance per thread. Creating and
/// destroying instances is safe from several threads (the FFTW planner is locked).
class RealFft {
public:
  /// An FFT of `size` points; size must be a power of two >= 2 (a programming error
  /// otherwise). The input buffer starts zeroed.
  explicit RealFft(int size);
  RealFft(RealFft&&) noexcept;
  RealFft& operator=(RealFft&&) noexcept;
  ~RealFft();

  int size() const;
  /// The `size` input samples. The transform does not modify them, so zero padding
  /// written once stays in place.
  std::span<float> input();
  /// Transforms input() and writes |X[k]|^2 for k = 0 .. power.size() - 1; power.size()
  /// may be anything up to size / 2 + 1 (only the bins a caller needs are squared).
  void powerSpectrum(std::span<float> power);

private:
  struct State;
  std::unique_ptr<State> state_;
};

} // namespace twh
