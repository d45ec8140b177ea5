#include "util/allocator.h"

#include <malloc.h>

namespace game {

void keep_freed_memory() {
  constexpr int kOneGiB = 1 << 30;
  mallopt(M_MMAP_THRESHOLD, kOneGiB);  // serve large blocks from the heap, reusable
  mallopt(M_TRIM_THRESHOLD, kOneGiB);  // and do not return the heap's top to the kernel
}

}  // namespace game
