// How far a step moved the mesh and the curves (the mesh velocity): an
// ALE solver feels the mesh through its nodes' speed, which should stay a
// small multiple of the curves' own. Distances in mesh units.
#pragma once

#include <vector>

#include "ralign/report.hpp"
#include "ralign/spline.hpp"
#include "ralign/types.hpp"

namespace ralign {

// The largest move of a curve point between two curve sets, curves matched
// by id (a curve only in one set does not count); curves with as many
// points by their points, others at equal arc-length fractions.
double largest_curve_move(const std::vector<Curve>& from, const std::vector<Curve>& to);

// The largest distance between a[v] and b[v], over every node or `nodes`.
double largest_node_move(const std::vector<Vec3>& a, const std::vector<Vec3>& b);
double largest_node_move(const std::vector<Vec3>& a, const std::vector<Vec3>& b,
                         const std::vector<int>& nodes);

// Fills the report's largest_node_move, largest_curve_move and motion_ratio.
void set_motion(double node_move, double curve_move, AlignReport& r);

}  // namespace ralign
