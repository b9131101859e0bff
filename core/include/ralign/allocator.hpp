// Process-wide allocator settings for programs that run many steps on one
// large mesh (the server, the benchmarks).
#pragma once

namespace ralign {

// Every step allocates and frees vectors of the mesh's size (the new state,
// the workspace). glibc maps each such block (above 128 KiB at first) with
// mmap and unmaps it on free, so every step pays a page fault per 4 KiB
// page touched: on a 980,000-triangle mesh 65-75 ms a step instead of 14.
// This keeps blocks up to 32 MiB on the heap and lets the heap keep up to
// 2 GiB free instead of returning it at once (with less, the heap is still
// trimmed and grown again every few steps): the resident size stays at its
// peak rather than following each step. No effect outside glibc.
void keep_step_buffers_on_heap();

}  // namespace ralign
