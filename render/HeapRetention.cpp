#include "render/HeapRetention.h"

#include <malloc.h>

namespace twh::render {

void retainHeapBetweenFrames() {
  // Setting either threshold fixes both (glibc stops adapting them), so both are set:
  // blocks up to 32 MB, glibc's largest (a 1920x1080 frame is 8 MB), come from the heap,
  // and up to 256 MB of free heap top stays mapped.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

} // namespace twh::render
