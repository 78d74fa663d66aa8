#pragma once

#include "render/FxaaPass.h"

#include <QImage>
#include <cstdint>
#include <span>
#include <vector>

namespace twh::render {

/// FXAA on the CPU, over an image already read back: the edge test and blend of
/// fxaa.frag (the GPU pass the studio's viewport uses), computed on bytes. Exports use it
/// because on llvmpipe the GPU pass is a second scene a frame, with its own flush, wait
/// and read-backs, that costs several times what this loop does. Keeps its scratch
/// buffers between calls; one instance per thread.
class CpuFxaa {
public:
  /// Smooths the regions (OpenGL's convention: row 0 is the image's first row, as
  /// glReadPixels leaves it) of `image`, a Format_RGBX8888 image, in place; an image of
  /// another format is left alone. Pixels outside the regions are not touched; those
  /// inside read their neighbours as they were before the call.
  void apply(QImage& image, std::span<const FxaaPass::Region> regions);

private:
  void applyRegion(QImage& image, const FxaaPass::Region& region);

  std::vector<std::uint8_t> source_; ///< the region and its margin, before smoothing
  std::vector<float> luma_;          ///< luma of each pixel of source_
  std::vector<std::uint8_t> edges_;  ///< a row's edge test: 1 where FXAA blends
};

} // namespace twh::render
