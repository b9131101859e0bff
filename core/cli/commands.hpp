// The subcommands of `ralign`. Each returns the process exit code:
//   0  done (align: every curve aligned; track: every step aligned)
//   1  align: not aligned (incomplete: the valid mesh is still written;
//      rejected: no untangled mesh reached, no mesh written); track: some
//      step not aligned (its file shows the mesh it left)
//   2  bad input: ralign::InputError (mesh, curve document, file names)
//   3  other failure (e.g. an output file cannot be written)
// Bad input is thrown as ralign::InputError; main() turns it into exit 2.
#pragma once

#include <string>
#include <vector>

#include "ralign/options.hpp"

namespace ralign::cli {

struct AlignArgs {
  std::string mesh, out;
  std::string curves;           // a triangle mesh's curve document ...
  std::string surfaces;         // ... or a tetrahedral mesh's surface document (or surface file)
  std::string report, picture;  // empty: not written
  std::vector<double> zoom;     // empty, or x0 y0 x1 y1 of a zoomed panel in the picture
  std::vector<double> cut;      // empty, or x y z nx ny nz: the cut plane of a 3-D picture
  AlignOptions options;
};

struct TrackArgs {
  std::string mesh, frames;
  std::string out_dir;  // empty: no step files (a long run needs only the report)
  std::string report;   // empty: not written
  AlignOptions options;
};

struct QualityArgs {
  std::string mesh;
  std::string reference;  // empty: the mesh measured on itself (mesh_qualities)
  bool json = false;
};

struct DemoArgs {
  std::string out_dir = "ralign-demo";
  bool surface = false;  // the surface demos (terrain, sphere) instead of NACA0012
  bool tets = false;     // the tetrahedral demos (surfaces in a cube) instead
  std::string data_dir;  // where turek_hron.msh and square.msh are (else the installed/source ones)
};

int run_align(const AlignArgs& args);
int run_track(const TrackArgs& args);
int run_quality(const QualityArgs& args);
int run_demo(const DemoArgs& args);
// The demo's second part: the Turek-Hron flag and curve junctions.
int run_touch_demo(const DemoArgs& args);

}  // namespace ralign::cli
