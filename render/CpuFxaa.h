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
  /// A region clipped to the image, and its copy with a margin around it (clamp to edge,
  /// as the GPU pass's texture samples), so that no read needs a bounds check.
  struct Copy {
    int x = 0, y = 0, width = 0, height = 0;
    std::vector<std::uint8_t> pixels; ///< RGBX, (width + 2 margins) x (height + 2 margins)
    std::vector<float> luma;          ///< of each pixel of `pixels`
  };
  static void copyRegion(const QImage& image, const FxaaPass::Region& region, Copy& out);
  void smoothRegion(QImage& image, const Copy& copy);

  std::vector<Copy> copies_;        ///< one a region, kept between calls
  std::vector<std::uint8_t> edges_; ///< a row's edge test: 1 where FXAA blends
};

} // namespace twh::render
