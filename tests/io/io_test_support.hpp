// Helpers shared by the ralign::io tests.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>

#include "ralign/errors.hpp"
#include "ralign/io/mesh_io.hpp"
#include "ralign/tet_mesh.hpp"

namespace ralign::io::test {

// The message of the E that f throws; a test failure (and "") when it throws nothing.
template <class E, class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception thrown";
  return "";
}

inline ::testing::AssertionResult contains(const std::string& text, const std::string& fragment) {
  if (text.find(fragment) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << fragment << "'";
}

inline std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// A consistently counter-clockwise 3 x 3 grid (9 nodes, 8 triangles) whose
// coordinates do not print short: perturbed, with z values at the edges of
// the double range (-0, subnormals, a third) to prove the
// writers round-trip every bit.
inline Mesh awkward_mesh() {
  Mesh m;
  const double z[9] = {-0.0,
                       std::numeric_limits<double>::denorm_min(),
                       1.0 / 3.0,
                       -1e-7,
                       0.0,
                       2.5e-310,
                       0.7071067811865476,
                       -M_PI,
                       0.1};
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      m.nodes.emplace_back(i * 0.37 + 0.01 * std::sin(1.0 + i + 3 * j),
                           j * 0.41 + 0.01 * std::cos(2.0 + i * j), z[3 * j + i]);
    }
  }
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      int a = 3 * j + i, b = a + 1, c = a + 3, d = c + 1;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  }
  return m;
}

inline void expect_same_bits(const Mesh& expected, const Mesh& actual) {
  ASSERT_EQ(expected.num_nodes(), actual.num_nodes());
  for (int i = 0; i < expected.num_nodes(); ++i) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(bits(expected.nodes[i][k]), bits(actual.nodes[i][k]))
          << "node " << i << " coordinate " << k << ": " << expected.nodes[i][k] << " vs "
          << actual.nodes[i][k];
    }
  }
  EXPECT_EQ(expected.triangles, actual.triangles);
}

// The unit cube's Kuhn triangulation (8 nodes, 6 tetrahedra around the
// diagonal 0-7, node i at (i & 1, i >> 1 & 1, i >> 2)), every tetrahedron
// positively oriented, with coordinates perturbed so that they do not print
// short and z values at the edges of the double range, as awkward_mesh.
inline TetMesh awkward_tet_mesh() {
  TetMesh m;
  const double z_extra[8] = {-0.0,
                             std::numeric_limits<double>::denorm_min(),
                             1.0 / 3.0 * 1e-3,
                             -1e-7,
                             2.5e-310,
                             0.0,
                             1e-3 * M_PI,
                             0.1e-2};
  for (int i = 0; i < 8; ++i) {
    m.nodes.emplace_back((i & 1) + 0.01 * std::sin(1.0 + i),
                         (i >> 1 & 1) + 0.01 * std::cos(2.0 * i), (i >> 2) + z_extra[i]);
  }
  const int axis[3] = {1, 2, 4};
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perms) {
    Tet t = {0, axis[p[0]], axis[p[0]] + axis[p[1]], 7};
    m.tets.push_back(t);
    if (signed_volume(m, m.num_tets() - 1) < 0) std::swap(m.tets.back()[2], m.tets.back()[3]);
  }
  return m;
}

inline void expect_same_bits(const TetMesh& expected, const TetMesh& actual) {
  ASSERT_EQ(expected.num_nodes(), actual.num_nodes());
  for (int i = 0; i < expected.num_nodes(); ++i) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(bits(expected.nodes[i][k]), bits(actual.nodes[i][k]))
          << "node " << i << " coordinate " << k;
    }
  }
  EXPECT_EQ(expected.tets, actual.tets);
}

inline std::filesystem::path shared_dir() { return RALIGN_SHARED_DIR; }

// A fresh directory for files a test writes.
// A fresh folder of this process's own: ctest runs tests side by side, and
// two runs of the suite may share the machine.
inline std::filesystem::path scratch_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() /
             ("ralign_io_tests_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace ralign::io::test
