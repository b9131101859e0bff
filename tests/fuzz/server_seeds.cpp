// Writes the seeds of corpus/server_request: binary ServerInput messages
// (server_input.proto) that the handlers accept, so that the fuzzer starts
// from requests that reach an alignment.
//   ralign_fuzz_server_seeds tests/fuzz/corpus/server_request
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>

#include "ralign/io/mesh_io.hpp"
#include "server_input.pb.h"

namespace {

using namespace ralign;

// An n x n grid over [0,1]^2 with z = bump * x (1 - x) y (1 - y).
Mesh grid(int n, double bump = 0) {
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = double(i) / n, y = double(j) / n;
      m.nodes.emplace_back(x, y, bump * x * (1 - x) * y * (1 - y));
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      m.triangles.push_back({a, a + 1, a + n + 2});
      m.triangles.push_back({a, a + n + 2, a + n + 1});
    }
  return m;
}

void set_mesh(const Mesh& m, v1::Mesh* out) {
  for (const Vec3& p : m.nodes) out->mutable_node_xyz()->Add(p.data(), p.data() + 3);
  for (const Triangle& t : m.triangles) out->mutable_triangles()->Add(t.begin(), t.end());
}

void add_circle(v1::CurveSet* set, double cx, double cy, double r, int points) {
  v1::Curve* c = set->add_curves();
  c->set_id("circle");
  c->set_closed(true);
  for (int k = 0; k < points; ++k) {
    c->add_xy(cx + r * std::cos(2 * M_PI * k / points));
    c->add_xy(cy + r * std::sin(2 * M_PI * k / points));
  }
}

// A symmetric profile of chord 0.6 and thickness 0.09 (over an element of
// grid(16)) about (0.5, 0.5), turned by `degrees`: its sharp trailing edge
// a corner, its nose a prescribed point.
void add_profile(v1::CurveSet* set, double degrees) {
  v1::Curve* c = set->add_curves();
  c->set_id("profile");
  c->set_closed(true);
  const int half = 10;
  const double a = degrees * M_PI / 180;
  for (int i = 0; i < 2 * half; ++i) {
    const int k = i <= half ? i : 2 * half - i;
    const double x = 0.5 * (1 + std::cos(M_PI * k / half));  // 1 at the trailing edge
    const double y = (i <= half ? 1 : -1) * 0.2 * (1 - x) * std::sqrt(x);
    const double px = 0.6 * (x - 0.5), py = 0.6 * y;
    c->add_xy(0.5 + px * std::cos(a) + py * std::sin(a));
    c->add_xy(0.5 - px * std::sin(a) + py * std::cos(a));
  }
  c->add_corners(0);
  c->add_prescribed(half);
}

void add_wave(v1::CurveSet* set) {
  v1::Curve* c = set->add_curves();
  c->set_id("wave");
  for (int k = 0; k <= 8; ++k) {
    c->add_xy(0.2 + 0.075 * k);
    c->add_xy(0.5 + 0.1 * std::sin(k));
  }
  c->add_prescribed(4);
}

v1::AlignRequest* step(fuzz::ServerInput& in, long window, bool positions = false) {
  v1::AlignRequest* r = in.add_steps();
  r->set_window(window);
  r->set_include_positions(positions);
  r->set_include_total(positions);
  return r;
}

void write(const std::string& dir, const std::string& name, const fuzz::ServerInput& in) {
  std::ofstream out(dir + "/" + name, std::ios::binary);
  in.SerializeToOstream(&out);
  if (!out) throw std::runtime_error("cannot write " + dir + "/" + name);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: ralign_fuzz_server_seeds DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  {  // arrays, a circle moving over two windows
    fuzz::ServerInput in;
    set_mesh(grid(8), in.mutable_create()->mutable_mesh());
    add_circle(step(in, 0, true)->mutable_curves(), 0.5, 0.5, 0.25, 10);
    add_circle(step(in, 1)->mutable_curves(), 0.52, 0.5, 0.25, 10);
    write(dir, "seed-arrays-circle", in);
  }
  {  // an OBJ file, an open curve with a prescribed point, options, reset
    fuzz::ServerInput in;
    v1::MeshFile* f = in.mutable_create()->mutable_file();
    f->set_format("obj");
    f->set_name("grid.obj");
    f->set_content(io::format_mesh(grid(6), io::MeshFormat::Obj));
    v1::Options* o = in.mutable_create()->mutable_options();
    o->set_n(2);
    o->set_slide_boundary(true);
    o->set_max_iterations(6);
    add_wave(step(in, 0)->mutable_curves());
    in.set_reset(true);
    write(dir, "seed-obj-wave-reset", in);
  }
  {  // the largest exponent n, and a step that moves the circle far
    fuzz::ServerInput in;
    set_mesh(grid(8), in.mutable_create()->mutable_mesh());
    in.mutable_create()->mutable_options()->set_n(8);
    add_circle(step(in, 0)->mutable_curves(), 0.5, 0.5, 0.25, 10);
    add_circle(step(in, 1)->mutable_curves(), 0.62, 0.45, 0.2, 10);
    write(dir, "seed-exponent-8", in);
  }
  {  // the global phase (its Newton steps, CG's coarse level) on reference
     // chains, the boundary sliding, and a step that moves the circle
    fuzz::ServerInput in;
    set_mesh(grid(8), in.mutable_create()->mutable_mesh());
    v1::Options* o = in.mutable_create()->mutable_options();
    o->set_smoothing(v1::Options::GLOBAL);
    o->set_chain(v1::Options::REFERENCE_CHAIN);
    o->set_slide_boundary(true);
    o->set_n(4);
    add_circle(step(in, 0)->mutable_curves(), 0.5, 0.5, 0.25, 10);
    add_circle(step(in, 1)->mutable_curves(), 0.55, 0.47, 0.25, 10);
    write(dir, "seed-global-chain-reference", in);
  }
  {  // a thin body on reference chains (the medial price of nodes inside
     // it, the pull to its trailing edge's corner), turned by 6 degrees
    fuzz::ServerInput in;
    set_mesh(grid(16), in.mutable_create()->mutable_mesh());
    in.mutable_create()->mutable_options()->set_chain(v1::Options::REFERENCE_CHAIN);
    add_profile(step(in, 0)->mutable_curves(), 0.0);
    add_profile(step(in, 1)->mutable_curves(), 6.0);
    write(dir, "seed-chain-reference-thin-body", in);
  }
  {  // a surface: the curve lifted from z = 0 onto a bump
    fuzz::ServerInput in;
    set_mesh(grid(8, 1.0), in.mutable_create()->mutable_mesh());
    add_circle(step(in, 0)->mutable_curves(), 0.5, 0.5, 0.2, 8);
    write(dir, "seed-surface-circle", in);
  }
  {  // implicit coupling: two iterations of one window, then a lower window
    fuzz::ServerInput in;
    set_mesh(grid(6), in.mutable_create()->mutable_mesh());
    add_circle(step(in, 3)->mutable_curves(), 0.5, 0.5, 0.2, 8);
    v1::AlignRequest* again = step(in, 3);
    again->set_iteration(1);
    add_circle(again->mutable_curves(), 0.5, 0.48, 0.2, 8);
    add_circle(step(in, 2)->mutable_curves(), 0.5, 0.5, 0.2, 8);
    write(dir, "seed-iterations", in);
  }
  {  // a Gmsh 2.2 file
    fuzz::ServerInput in;
    v1::MeshFile* f = in.mutable_create()->mutable_file();
    f->set_format("msh");
    f->set_content(
        "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n5\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n"
        "5 0.5 0.5 0\n$EndNodes\n$Elements\n4\n1 2 0 1 2 5\n2 2 0 2 3 5\n3 2 0 3 4 5\n"
        "4 2 0 4 1 5\n$EndElements\n");
    v1::AlignRequest* r = step(in, 0);
    v1::Curve* c = r->mutable_curves()->add_curves();
    c->set_id("line");
    for (double x : {0.1, 0.2, 0.9, 0.8}) c->add_xy(x);
    write(dir, "seed-msh22-line", in);
  }
  return 0;
}
