// ralign align for a tetrahedral mesh (align_tets.cpp).
#pragma once

#include "commands.hpp"
#include "ralign/io/volume_mesh_io.hpp"
#include "ralign/tet_aligner.hpp"
#include "svg_cut_picture.hpp"

namespace ralign::cli {

int run_align_tets(const AlignArgs& args, const io::VolumeReadResult& in);

// The fields of an aligned tetrahedral mesh: per node on_surface, role and
// displacement_x/_y/_z, per tetrahedron its quality.
io::MeshFields tet_fields(const TetMesh& reference, const AlignmentState& state);

// The picture of a plane cut through the aligned mesh, with the surfaces'
// traces.
void write_tet_picture(const std::string& path, const TetMesh& reference, const Alignment& a,
                       const std::vector<SurfaceSpec>& specs, const CutPlane& plane,
                       const std::string& title);

// ralign demo --tets (tet_demo.cpp).
int run_tet_demo(const DemoArgs& args);

}  // namespace ralign::cli
