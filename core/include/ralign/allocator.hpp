// Process-wide allocator settings for programs that run many steps on one
// large mesh (the server, the `ralign` command, the benchmarks).
#pragma once

namespace ralign {

// Every step allocates and frees vectors of the mesh's size (the new state,
// the workspace). glibc maps each such block (above 128 KiB at first) with
// mmap and unmaps it on free, so every step pays a page fault per 4 KiB
// page touched: on a large mesh that costs several times the step itself
// (bench/README.md, ralign_bench_large).
// This keeps blocks up to 32 MiB on the heap and lets the heap keep up to
// 2 GiB free instead of returning it at once (with less, the heap is still
// trimmed and grown again every few steps): the resident size stays at its
// peak rather than following each step. No effect outside glibc.
void keep_step_buffers_on_heap();

// Gives the heap's free memory back to the system now (glibc's
// malloc_trim, which ignores the trim threshold above): for a server once a
// large session is gone, so that its memory does not stay resident until
// the next step of another session happens to reuse it. It costs a walk
// over the free blocks, and the next steps of the other sessions fault
// their buffers in again, once. No effect outside glibc.
void release_free_memory();

}  // namespace ralign
