// SPDX-License-Identifier: MIT
// The allocator setting of the image-heavy commands (and of `graspkit.keep_freed_memory()`).
#pragma once

namespace graspkit {

// Keeps freed buffers (glibc malloc: no mmap below 64 MB, no trim below 256 MB) for the
// next image instead of returning them to the kernel and faulting them in again (measured
// in bench/augment/RESULTS.md and bench/python/RESULTS.md). Process-wide; for programs
// that make and drop many image-sized buffers.
void KeepFreedMemory();

}  // namespace graspkit
