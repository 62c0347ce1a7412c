#include "memory_policy.h"

#include <malloc.h>

namespace speechface::app {

void keep_freed_memory_for_reuse() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

}  // namespace speechface::app
