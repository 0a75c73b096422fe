#pragma once

namespace lookout {

// Keeps memory that frame buffers free inside the process for the next frame. By default glibc
// serves each multi-megabyte image with its own mmap and trims freed heap back to the kernel,
// so every frame page-faults its buffers in again: about 20 ms per 1080p stereo frame on two
// cores (measurement_bench), a third of the measurement. Raising the mmap and trim thresholds
// makes the heap keep them; memory use then stays at the largest frame's working set.
// Idempotent and thread-safe; a no-op outside glibc.
void RetainFrameMemory();

}  // namespace lookout
