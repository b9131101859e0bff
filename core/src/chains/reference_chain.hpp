// Which nodes a curve takes, decided from the curve and the reference mesh
// alone, so that the answer does not depend on the path the curves took to
// get there (time coherence). A curve's chain is the cheapest path
// of mesh edges through the nodes near it, node v costing
//   c_v = (d_v / h_v)^2 + lambda,
// d_v the distance from v's reference position to the curve and h_v its
// element size: the chain keeps to the nodes the curve passes closest to,
// and lambda (Tuning::Chains::node_cost) makes a staircase of short edges
// dearer than a straight run of long ones. A node near the middle of a
// body (as far from one side as from the other) costs more
// (Tuning::Chains::medial_cost): it would hop across the body. A
// node-weighted cheapest path never holds three consecutive nodes of one
// triangle (the middle one can always be skipped more cheaply), so no
// triangle of the chain is flat.
//
// The curve is cut at its pinned points (ends, corners, prescribed points;
// a closed curve without any at two virtual cuts) into sections; each
// section's path runs through the nodes whose closest curve point lies in
// it, and the nodes taking the pinned points are chosen with the paths,
// by dynamic programming over the candidates near each point. Curves are
// taken in order; a node is on one curve only.
//
// Changing the curve a little changes the chain only where two paths cost
// the same: the hand-over of one node to another. The margin of a node
// off the chain (what the cheapest path through it costs more than the
// chain) says how close it is to such a hand-over.
#pragma once

#include <string>
#include <vector>

#include "curves/segment_index.hpp"
#include "ralign/alignment_state.hpp"
#include "ralign/spline.hpp"
#include "ralign/tuning.hpp"
#include "state/reference_mesh.hpp"

namespace ralign {

// Curve place of point p of curve c (segment p, t = 0; the last point of
// an open curve is the end of the last segment), with its pin if pinned.
CurvePlace point_place(const Curve& curve, int c, int p);

struct ChainLink {
  int node = -1;
  double key = 0;  // curve key (segment + t) of the closest point to its reference position
  int point = -1;  // >= 0: the node takes this pinned point of the curve
};

struct CurveChain {
  int curve = -1;
  std::vector<ChainLink> links;  // in curve order (closed curves: cyclic)
};

// A node near a hand-over: off the chains, near a curve, or one that may
// take a pinned point another node has.
struct NearNode {
  int node = -1;
  int curve = -1;
  double key = 0;     // its closest curve point
  double margin = 0;  // cost of the cheapest path through it above the chain's
  int point = -1;     // >= 0: it may take this pinned point (key is the point's)
};

struct ReferenceChains {
  std::vector<CurveChain> chains;  // one per curve, in curve order
  std::vector<NearNode> near;      // nodes off the chains with margin below Chains::watch
  std::string failure;             // empty when every curve has a chain
};

// Makes the keys strictly increase along the chain (a closed curve's once
// around), each as near its own as that allows; pinned links keep theirs.
void order_keys(std::vector<ChainLink>& links, bool closed, double S);

// `movable[v]`: v may take a curve (a free node of the reference state).
ReferenceChains reference_chains(const ReferenceMesh& ref, const std::vector<Curve>& curves,
                                 const SegmentIndex& index, const std::vector<char>& movable,
                                 const Tuning& tuning);

}  // namespace ralign
