// Legacy VTK ASCII: POLYDATA (POLYGONS, which must be triangles) and
// UNSTRUCTURED_GRID (CELLS + CELL_TYPES, type 5 triangles; other cell types
// skipped with a warning). Cell lists may be classic ("n i1 .. in" a cell)
// or the OFFSETS/CONNECTIVITY arrays of file version 5. Attribute data
// (POINT_DATA, CELL_DATA) ends the part that is read.
#include <algorithm>
#include <cctype>
#include <map>

#include "formats.hpp"
#include "ralign/errors.hpp"
#include "text_scanner.hpp"

namespace ralign::io::detail {

namespace {

constexpr int kVtkTriangle = 5;

// Cell c has points connectivity[offsets[c] .. offsets[c + 1]) and starts on line[c].
struct CellList {
  std::vector<long long> offsets{0};
  std::vector<int> connectivity;
  std::vector<int> line;

  int size() const { return static_cast<int>(line.size()); }
  long long points(int c) const { return offsets[c + 1] - offsets[c]; }
};

struct VtkFile {
  std::string dataset;  // POLYDATA or UNSTRUCTURED_GRID
  Mesh mesh;            // points only, until the cells are resolved
  bool has_points = false;
  CellList cells;  // CELLS or POLYGONS
  bool has_cells = false;
  std::vector<int> types;  // CELL_TYPES
  bool has_types = false;
  int types_line = 0;
};

std::string upper(std::string_view s) {
  std::string u(s);
  std::transform(u.begin(), u.end(), u.begin(), [](unsigned char c) { return std::toupper(c); });
  return u;
}

const char* cell_name(int type) {
  static const std::map<int, const char*> kNames = {
      {1, "vertex"},
      {2, "poly-vertex"},
      {3, "line"},
      {4, "poly-line"},
      {6, "triangle strip"},
      {7, "polygon"},
      {8, "pixel"},
      {9, "quad"},
      {10, "tetra"},
      {12, "hexahedron"},
      {13, "wedge"},
      {14, "pyramid"},
      {21, "quadratic edge"},
      {22, "quadratic triangle"},
      {23, "quadratic quad"},
  };
  auto it = kNames.find(type);
  return it == kNames.end() ? "cell" : it->second;
}

std::string read_header(TextScanner& in) {
  if (in.rest_of_line().rfind("# vtk DataFile Version", 0) != 0) {
    in.fail("not a legacy VTK file: the first line must be '# vtk DataFile Version x.y'");
  }
  in.rest_of_line();  // title
  std::string format = upper(in.token("ASCII"));
  if (format == "BINARY") in.fail("binary VTK is not supported; save the mesh as ASCII");
  if (format != "ASCII") in.fail("expected ASCII, got '" + format + "'");
  if (upper(in.token("DATASET")) != "DATASET") in.fail("expected DATASET");
  std::string dataset = upper(in.token("dataset type"));
  if (dataset != "POLYDATA" && dataset != "UNSTRUCTURED_GRID") {
    in.fail("dataset " + dataset + " is not supported (only POLYDATA and UNSTRUCTURED_GRID)");
  }
  return dataset;
}

void read_points(TextScanner& in, VtkFile& f) {
  if (f.has_points) in.fail("a second POINTS section");
  long long n = in.count("number of points");
  in.token("point data type");  // float, double, ...: all read as double
  f.mesh.nodes.reserve(n);
  for (long long i = 0; i < n; ++i) {
    double x = in.finite("x coordinate");
    double y = in.finite("y coordinate");
    double z = in.finite("z coordinate");
    f.mesh.nodes.emplace_back(x, y, z);
  }
  f.has_points = true;
}

int read_point_index(TextScanner& in, const Mesh& mesh, const std::string& cell) {
  long long i = in.integer("point index");
  if (i < 0 || i >= mesh.num_nodes()) {
    in.fail(cell + " refers to point " + std::to_string(i) + "; the file has " +
            std::to_string(mesh.num_nodes()) + " points");
  }
  return static_cast<int>(i);
}

// Classic layout: n cells, each "k i1 .. ik"; size counts every number.
CellList read_classic_cells(TextScanner& in, long long n, long long size, const Mesh& mesh,
                            const char* what) {
  CellList cells;
  for (long long c = 0; c < n; ++c) {
    long long k = in.count("number of cell points");
    cells.line.push_back(in.line());
    const std::string name = std::string(what) + " " + std::to_string(c);
    for (long long j = 0; j < k; ++j)
      cells.connectivity.push_back(read_point_index(in, mesh, name));
    cells.offsets.push_back(static_cast<long long>(cells.connectivity.size()));
  }
  long long total = n + static_cast<long long>(cells.connectivity.size());
  if (total != size) {
    in.fail("the cell list has " + std::to_string(total) + " numbers, its header says " +
            std::to_string(size));
  }
  return cells;
}

std::vector<long long> read_offsets(TextScanner& in, long long n, long long size) {
  std::vector<long long> offsets;
  for (long long i = 0; i < n; ++i) {
    long long o = in.integer("offset");
    long long previous = offsets.empty() ? 0 : offsets.back();
    if (o < previous || o > size || (i == 0 && o != 0))
      in.fail("offset " + std::to_string(o) + " is out of order");
    offsets.push_back(o);
  }
  if (!offsets.empty() && offsets.back() != size) {
    in.fail("the last offset is " + std::to_string(offsets.back()) + ", the connectivity has " +
            std::to_string(size) + " entries");
  }
  if (offsets.empty()) offsets.push_back(0);
  return offsets;
}

// Version 5 layout: "OFFSETS type" with n offsets, "CONNECTIVITY type" with size indices.
CellList read_offset_cells(TextScanner& in, long long n, long long size, const Mesh& mesh,
                           const char* what) {
  CellList cells;
  in.token("OFFSETS");
  in.token("offset type");
  cells.offsets = read_offsets(in, n, size);
  if (upper(in.token("CONNECTIVITY")) != "CONNECTIVITY") in.fail("expected CONNECTIVITY");
  in.token("connectivity type");
  const int count = static_cast<int>(cells.offsets.size()) - 1;
  for (long long j = 0; j < size; ++j) {
    // Cell names in errors need the cell being read; lines are known once a token is read.
    int c = static_cast<int>(std::upper_bound(cells.offsets.begin(), cells.offsets.end(), j) -
                             cells.offsets.begin()) -
            1;
    cells.connectivity.push_back(
        read_point_index(in, mesh, std::string(what) + " " + std::to_string(c)));
    while (cells.size() < count && cells.offsets[cells.size()] <= j)
      cells.line.push_back(in.line());
  }
  while (cells.size() < count) cells.line.push_back(in.line());  // empty cells at the end
  return cells;
}

CellList read_cells(TextScanner& in, const VtkFile& f, const char* what) {
  if (!f.has_points) in.fail(std::string(what) + "s come before POINTS");
  long long n = in.count("number of cells");
  long long size = in.count("cell list size");
  if (upper(in.peek()) == "OFFSETS") return read_offset_cells(in, n, size, f.mesh, what);
  return read_classic_cells(in, n, size, f.mesh, what);
}

void read_cell_types(TextScanner& in, VtkFile& f) {
  long long n = in.count("number of cell types");
  f.types_line = in.line();
  f.types.reserve(n);
  for (long long i = 0; i < n; ++i) f.types.push_back(in.index("cell type"));
  f.has_types = true;
}

// FIELD name n, then n arrays "name components tuples type" and their values.
void skip_field(TextScanner& in) {
  in.token("field name");
  long long arrays = in.count("number of arrays");
  for (long long a = 0; a < arrays; ++a) {
    in.token("array name");
    long long components = in.count("number of components");
    long long tuples = in.count("number of tuples");
    in.token("data type");
    for (long long v = 0; v < components * tuples; ++v) in.token("field value");
  }
}

// METADATA runs to the next blank line.
void skip_metadata(TextScanner& in) {
  in.rest_of_line();
  while (!in.eof() && !split_tokens(in.rest_of_line()).empty()) {
  }
}

void read_section(TextScanner& in, const std::string& key, VtkFile& f, Warnings& warnings) {
  const bool poly = f.dataset == "POLYDATA";
  if (key == "POINTS") {
    read_points(in, f);
  } else if ((poly && key == "POLYGONS") || (!poly && key == "CELLS")) {
    if (f.has_cells) in.fail("a second " + key + " section");
    f.cells = read_cells(in, f, poly ? "polygon" : "cell");
    f.has_cells = true;
  } else if (poly && (key == "VERTICES" || key == "LINES" || key == "TRIANGLE_STRIPS")) {
    CellList skipped = read_cells(in, f, "cell");
    warnings.push_back(in.source() + ": skipped " + count_of(skipped.size(), "cell") + " of " +
                       key + "; only POLYGONS (triangles) are read");
  } else if (!poly && key == "CELL_TYPES") {
    read_cell_types(in, f);
  } else if (key == "FIELD") {
    skip_field(in);
  } else if (key == "METADATA") {
    skip_metadata(in);
  } else {
    in.fail("unexpected keyword '" + key + "' in a " + f.dataset + " dataset");
  }
}

Triangle triangle_of(const CellList& cells, int c) {
  const int* p = cells.connectivity.data() + cells.offsets[c];
  return {p[0], p[1], p[2]};
}

void resolve_polygons(const TextScanner& in, VtkFile& f) {
  for (int c = 0; c < f.cells.size(); ++c) {
    if (f.cells.points(c) != 3) {
      in.fail_at(f.cells.line[c], "polygon " + std::to_string(c) + " has " +
                                      std::to_string(f.cells.points(c)) +
                                      " vertices; only triangles are supported");
    }
    f.mesh.triangles.push_back(triangle_of(f.cells, c));
  }
}

void resolve_cells(const TextScanner& in, VtkFile& f, Warnings& warnings) {
  if (f.has_cells != f.has_types)
    throw MeshError(in.source() + ": CELLS and CELL_TYPES must come together");
  if (f.cells.size() != static_cast<int>(f.types.size())) {
    in.fail_at(f.types_line, std::to_string(f.types.size()) + " cell types for " +
                                 std::to_string(f.cells.size()) + " cells");
  }
  std::map<int, long long> skipped;
  for (int c = 0; c < f.cells.size(); ++c) {
    if (f.types[c] != kVtkTriangle) {
      ++skipped[f.types[c]];
    } else if (f.cells.points(c) != 3) {
      in.fail_at(f.cells.line[c], "cell " + std::to_string(c) + " is a triangle (type 5) with " +
                                      std::to_string(f.cells.points(c)) + " points");
    } else {
      f.mesh.triangles.push_back(triangle_of(f.cells, c));
    }
  }
  for (const auto& [type, count] : skipped) {
    warnings.push_back(in.source() + ": skipped " + count_of(count, "cell") + " of VTK type " +
                       std::to_string(type) + " (" + cell_name(type) +
                       "); only triangles (type 5) are read");
  }
}

}  // namespace

Mesh read_vtk(std::string_view text, const std::string& source, Warnings& warnings) {
  TextScanner in(text, source);
  VtkFile f;
  f.dataset = read_header(in);
  while (!in.at_end()) {
    std::string key = upper(in.token("keyword"));
    if (key == "POINT_DATA" || key == "CELL_DATA") break;  // attributes: not part of the mesh
    read_section(in, key, f, warnings);
  }
  if (!f.has_points) throw MeshError(source + ": no POINTS section");
  if (f.dataset == "POLYDATA") {
    resolve_polygons(in, f);
  } else {
    resolve_cells(in, f, warnings);
  }
  return std::move(f.mesh);
}

}  // namespace ralign::io::detail
