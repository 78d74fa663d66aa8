#pragma once

#include "render/FxaaRegion.h"

#include <QImage>
#include <cstdint>
#include <span>
#include <vector>

namespace twh::render {

/// FXAA on the CPU, over an image already read back (after Lottes' FXAA): where the luma
/// of the four diagonal neighbours shows an edge, blends along the edge's direction;
/// elsewhere leaves the pixel alone. On llvmpipe a GPU pass is a second scene a frame, with its own
/// flush, wait and read-backs, that costs several times what this loop does. Keeps its scratch
/// buffers between calls; one instance per thread.
class CpuFxaa {
public:
  /// Smooths the regions (OpenGL's convention: row 0 is the image's first row, as
  /// glReadPixels leaves it) of `image`, a Format_RGBX8888 image, in place; an image of
  /// another format is left alone. Pixels outside the regions are not touched; those
  /// inside read their neighbours as they were before the call.
  void apply(QImage& image, std::span<const FxaaRegion> regions);

private:
  /// A region clipped to the image, and its copy with a margin around it (clamp to edge,
  /// as a texture sampled with GL_CLAMP_TO_EDGE), so that no read needs a bounds check.
  struct Copy {
    int x = 0, y = 0, width = 0, height = 0;
    std::vector<std::uint8_t> pixels; ///< RGBX, (width + 2 margins) x (height + 2 margins)
    std::vector<float> luma;          ///< of each pixel of `pixels`
  };
  static void copyRegion(const QImage& image, const FxaaRegion& region, Copy& out);
  void smoothRegion(QImage& image, const Copy& copy);

  std::vector<Copy> copies_;        ///< one a region, kept between calls
  std::vector<std::uint8_t> edges_; ///< a row's edge test: 1 where FXAA blends
};

} // namespace twh::render
