// SPDX-License-Identifier: MIT
#include "core/memory.h"

#include <malloc.h>

namespace graspkit {

void KeepFreedMemory() {
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

}  // namespace graspkit
