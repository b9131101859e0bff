// The memory a session costs the server, estimated from its mesh's size
// for --max-memory-mb. Counted from the data structures the session holds
// (bytes a node and bytes a triangle, memory_estimate.cpp lists them), at
// the peak of a step: at rest a session holds less. bench/session_memory.cpp
// checks the estimate against the resident size measured on the real server.
#pragma once

namespace ralign::server {

// Bytes of one session on a mesh of `nodes` nodes and `triangles` triangles;
// `relaxed`: its options relax the reference (a second reference mesh).
long estimate_session_bytes(long nodes, long triangles, bool relaxed = false);

// Bytes of the server itself without sessions (gRPC, threads, the
// database's cache), counted once against the limit.
long server_base_bytes();

}  // namespace ralign::server
