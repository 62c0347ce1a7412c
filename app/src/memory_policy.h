// How the process keeps freed memory. Every frame allocates and frees buffers
// of megabytes: camera images and their textures, the rendered frame read back,
// Mesa's software renderer's own vertex and tile storage. By default glibc
// hands a block over its mmap threshold back to the kernel when it is freed, and
// trims the top of the heap, so the next frame faults all those pages in again.
// On the virtual machines measured here a page fault costs about 12 µs: a
// 1280×720 face frame faulted 1 300 pages and took 27 ms instead of 10
// (tests/bench/bench_render.cpp). Called once at the start of main().
#pragma once

namespace speechface::app {

// Freed blocks up to 32 MB (glibc's largest mmap threshold) stay in the heap
// for reuse, and the heap is trimmed only past 256 MB free.
void keep_freed_memory_for_reuse();

}  // namespace speechface::app
