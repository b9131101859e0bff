#include "memory_estimate.hpp"

namespace ralign::server {

namespace {

// At rest, a node: its reference position (24), topology offsets and the
// boundary flag (9), its size (8), and position, role and curve place
// (24 + 1 + 24) in each of three states: committed, reference (the cold
// start) and pending.
constexpr long kRestPerNode = 24 + 9 + 8 + 3 * 49;
// At rest, a triangle: its indices (12), topology (triangles at nodes,
// neighbours, edges: 36), the point locator's grid (about 18), and a
// quality in the reference and in each state (4 x 8).
constexpr long kRestPerTriangle = 12 + 36 + 18 + 32;
// A step, a node: the workspace (positions, roles, places, relaxations,
// marks, slide directions: about 80), the new state (49), the previous
// committed state kept to undo a window's opening (49), the base and the
// reached positions handed to the reply (48), the reply's positions when
// asked for (48), the encoded state written to the database (45), and a
// cold fall-back's workspace and state while the warm result is held
// (129).
constexpr long kStepPerNode = 80 + 49 + 49 + 48 + 48 + 45 + 129;
// A step, a triangle: the new qualities (8), the fall-back's (8), the
// encoded qualities (8), the quality summaries' work (8).
constexpr long kStepPerTriangle = 32;
// With relax_reference, the relaxed reference mesh beside the reference: a
// node's position, topology, size and cold-start state (24 + 9 + 8 + 49),
// a triangle's indices, topology, locator and quality (12 + 36 + 18 + 8).
constexpr long kRelaxedPerNode = 24 + 9 + 8 + 49;
constexpr long kRelaxedPerTriangle = 12 + 36 + 18 + 8;
// Small things a session holds whatever its size (curves, reports, maps).
constexpr long kPerSession = 512 * 1024;

}  // namespace

long estimate_session_bytes(long nodes, long triangles, bool relaxed) {
  return kPerSession + (kRestPerNode + kStepPerNode + (relaxed ? kRelaxedPerNode : 0)) * nodes +
         (kRestPerTriangle + kStepPerTriangle + (relaxed ? kRelaxedPerTriangle : 0)) * triangles;
}

long server_base_bytes() { return 32L << 20; }

}  // namespace ralign::server
