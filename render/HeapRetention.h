#pragma once

namespace twh::render {

/// Keeps freed heap memory in the process between frames instead of returning it to the
/// system. Mesa's software rasteriser (llvmpipe) allocates and frees its per-frame bins,
/// and our frames' pixels, on every frame; with glibc's default thresholds the top of the
/// heap goes back to the kernel after each frame and is faulted in again on the next
/// (`twh bench render`: the 2x2 grid took 95-100 ms of CPU a frame, 47-51 with the heap
/// kept). Call once at start in a process that renders.
void retainHeapBetweenFrames();

} // namespace twh::render
