// A line per solve for a fixed set of cases: status, sweeps, nodes moved,
// forced projections, quality, nodes on each curve, and a hash of every
// position's bits. A change that must not alter results (a restructuring)
// is checked by diffing this program's output before and after it; one
// that should alter them shows where and by how much.
//
// Usage: ralign_case_digest [SHARED_DIR]   (default: ../shared; the cases
// on its files are left out when it is missing)
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/io/curve_json.hpp"
#include "ralign/io/mesh_io.hpp"

namespace {

using namespace ralign;

std::uint64_t hash_positions(const std::vector<Vec3>& p) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the bytes
  for (const Vec3& x : p)
    for (int k = 0; k < 3; ++k) {
      std::uint64_t bits;
      const double v = x[k];
      std::memcpy(&bits, &v, sizeof bits);
      for (int b = 0; b < 8; ++b) {
        h ^= (bits >> (8 * b)) & 0xff;
        h *= 1099511628211ull;
      }
    }
  return h;
}

void print(const std::string& name, const Alignment& a) {
  const AlignReport& r = a.report;
  std::printf("%-34s %-10s it %2d/%2d moved %5d forced %d cold %d q %.9f %.9f nodes", name.c_str(),
              to_string(r.status), r.iterations, r.iterations_to_cover, r.nodes_moved,
              r.forced_projections, r.fell_back_to_cold ? 1 : 0, r.quality_after.min,
              r.quality_after.mean);
  for (const CurveReport& c : r.curves) std::printf(" %d", c.nodes_on_curve);
  std::printf(" pos %016llx\n", static_cast<unsigned long long>(hash_positions(a.state.positions)));
}

void cold(const std::string& name, const Mesh& mesh, const std::vector<CurveSpec>& curves,
          AlignOptions o = {}) {
  Aligner al(mesh, o);
  print(name, al.solve(curves, Start::Cold));
}

// Aligns frame 0 cold, then every later frame warm (committing aligned steps).
void stream(const std::string& name, const Mesh& mesh,
            const std::vector<std::vector<CurveSpec>>& frames) {
  Aligner al(mesh);
  for (size_t k = 0; k < frames.size(); ++k) {
    Alignment a = al.solve(frames[k], k == 0 ? Start::Cold : Start::Warm);
    print(name + " " + std::to_string(k), a);
    if (a.report.status == AlignStatus::Aligned) al.commit(std::move(a.state));
  }
}

CurveSpec circle(const std::string& id, Vec2 centre, double r, int n, double phase = 0) {
  CurveSpec c;
  c.id = id;
  c.closed = true;
  for (int k = 0; k < n; ++k) {
    const double a = phase + 2 * M_PI * k / n;
    c.points.push_back(centre + r * Vec2(std::cos(a), std::sin(a)));
  }
  return c;
}

CurveSpec star(Vec2 centre, double outer, double inner, int tips) {
  CurveSpec c;
  c.id = "star";
  c.closed = true;
  for (int i = 0; i < 2 * tips; ++i) {
    const double a = M_PI / 2 + M_PI * i / tips;
    c.points.push_back(centre + (i % 2 == 0 ? outer : inner) * Vec2(std::cos(a), std::sin(a)));
    c.corners.push_back(i);
  }
  return c;
}

Mesh jittered(int n, double fraction, unsigned seed) {
  Mesh m = triangulated_grid(n, n, 0, 1, 0, 1);
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int j = 1; j < n; ++j)
    for (int i = 1; i < n; ++i) {
      Vec3& p = m.nodes[j * (n + 1) + i];
      p.x() += fraction * u(gen) / n;
      p.y() += fraction * u(gen) / n;
    }
  return m;
}

void naca_cases() {
  for (bool sharp : {false, true})
    for (double aoa : {0.0, 30.0})
      cold(std::string("naca ") + (sharp ? "sharp " : "smooth ") + std::to_string(int(aoa)),
           naca0012_grid(), {naca0012_curve(aoa, sharp)});
  AlignOptions slide;
  slide.slide_boundary = true;
  cold("naca smooth 0 slide", naca0012_grid(), {naca0012_curve(0, false)}, slide);
  std::vector<std::vector<CurveSpec>> pitching;
  for (int s = 0; s <= 60; ++s) pitching.push_back({naca0012_curve(s <= 30 ? s : 60 - s, true)});
  stream("pitching", naca0012_grid(), pitching);
}

void made_up_cases() {
  cold("circle 30", triangulated_grid(30, 30, 0, 1, 0, 1), {circle("c", {0.5, 0.5}, 0.27, 24)});
  cold("jittered circle", jittered(40, 0.3, 20240601u), {circle("c", {0.5, 0.5}, 0.27, 24)});
  cold("star", triangulated_grid(50, 50, 0, 1, 0, 1), {star({0.5, 0.5}, 0.38, 0.17, 5)});
  CurveSpec wave;
  wave.id = "wave";
  for (int i = 0; i <= 12; ++i)
    wave.points.emplace_back(0.15 + 1.2 * i / 12.0, 0.2 + 0.05 * std::sin(2 * M_PI * i / 6.0));
  cold("two circles + wave", triangulated_grid(60, 40, 0, 1.5, 0, 1),
       {circle("l", {0.4, 0.55}, 0.2, 16), circle("r", {1.1, 0.6}, 0.18, 14, 1.0), wave});
  CurveSpec a, b;
  a.id = "rising";
  a.points = {{0.1, 0.15}, {0.3, 0.33}, {0.52, 0.49}, {0.7, 0.7}, {0.9, 0.82}};
  a.prescribed = {2};
  b.id = "falling";
  b.points = {{0.12, 0.85}, {0.33, 0.7}, {0.52, 0.49}, {0.68, 0.3}, {0.88, 0.12}};
  b.prescribed = {2};
  cold("crossing at a shared point", jittered(40, 0.3, 5u), {a, b});
  std::vector<std::vector<CurveSpec>> moving;
  for (int s = 0; s <= 20; ++s) moving.push_back({circle("c", {0.3 + 0.02 * s, 0.5}, 0.2, 24)});
  stream("moving circle", triangulated_grid(40, 40, 0, 1, 0, 1), moving);
  std::vector<std::vector<CurveSpec>> small;
  for (int s = 0; s <= 10; ++s) small.push_back({circle("c", {0.4 + 0.002 * s, 0.5}, 0.05, 24)});
  stream("small circle 200", triangulated_grid(200, 200, 0, 1, 0, 1), small);
}

void surface_cases() {
  cold("terrain contour", terrain_mesh(), {terrain_curves()[0]});
  cold("terrain all", terrain_mesh(), terrain_curves());
  cold("sphere cap", sphere_mesh(), {sphere_cap_curve()});
  std::vector<std::vector<CurveSpec>> moving;
  for (int s = 0; s <= 6; ++s) {
    CurveSpec c = terrain_curves()[0];
    for (Vec2& p : c.points) p.x() += 0.01 * s;
    moving.push_back({c});
  }
  stream("terrain moving", terrain_mesh(40), moving);
}

void shared_cases(const std::filesystem::path& dir) {
  const auto naca = dir / "bench" / "naca0012";
  if (!std::filesystem::exists(naca / "grid.msh")) {
    std::printf("# no shared data in %s\n", dir.c_str());
    return;
  }
  const Mesh grid = io::read_mesh((naca / "grid.msh").string()).mesh;
  for (const char* f :
       {"naca0012_aoa0", "naca0012_aoa30", "naca0012_smooth_aoa0", "naca0012_smooth_aoa30"})
    cold(std::string("grid.msh ") + f, grid,
         io::read_curve_document((naca / (std::string(f) + ".json")).string()).curves);
  std::vector<std::vector<CurveSpec>> frames;
  for (const CurveDocument& d : io::read_curve_stream((naca / "pitching.jsonl").string()))
    frames.push_back(d.curves);
  stream("pitching.jsonl", grid, frames);
}

}  // namespace

int main(int argc, char** argv) {
  naca_cases();
  made_up_cases();
  surface_cases();
  shared_cases(argc > 1 ? argv[1] : "../shared");
  return 0;
}
