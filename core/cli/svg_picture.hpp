// An SVG picture of an aligned mesh, written as plain text:
//   - triangles shaded by quality (red below 0.3 fading to white at 0.85 and
//     above; inverted triangles dark purple),
//   - mesh edges in grey,
//   - the curves as sampled splines, one colour a curve,
//   - the nodes on a curve as bold dots.
// The whole mesh is drawn in a first panel; with a zoom box a second panel
// below it shows that box enlarged (and the first panel outlines the box).
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "ralign/mesh.hpp"
#include "ralign/spline.hpp"
#include "ralign/types.hpp"

namespace ralign::cli {

struct SvgScene {
  const Mesh& mesh;                  // positions to draw
  const std::vector<Curve>& curves;  // splines to draw
  const std::vector<int>& on_curve;  // #V curve index of each node, -1 if on none
  std::string title;                 // drawn above the first panel
};

void write_svg(std::ostream& out, const SvgScene& scene, const std::optional<Box2>& zoom = {});
// As write_svg into a file; std::runtime_error naming the path on failure.
void write_svg_file(const std::string& path, const SvgScene& scene,
                    const std::optional<Box2>& zoom = {});

// Bounding box of the curves, padded by `pad` times its larger side.
Box2 curves_box(const std::vector<Curve>& curves, double pad);

}  // namespace ralign::cli
