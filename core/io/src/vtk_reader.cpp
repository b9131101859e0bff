// Legacy VTK ASCII: POLYDATA (VERTICES, LINES, POLYGONS, which must be
// triangles, TRIANGLE_STRIPS) and UNSTRUCTURED_GRID (CELLS + CELL_TYPES, any
// cell types). Cell lists may be classic ("n i1 .. in" a cell) or the
// OFFSETS/CONNECTIVITY arrays of file version 5. The attribute data that
// follows (POINT_DATA, CELL_DATA) is carried: an attribute that cannot be
// read is left out with a warning, since the mesh does not depend on it.
#include <algorithm>
#include <cctype>

#include "data_arrays.hpp"
#include "element_types.hpp"
#include "formats.hpp"
#include "ralign/errors.hpp"
#include "text_scanner.hpp"

namespace ralign::io::detail {

namespace {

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
  std::vector<Vec3> nodes;
  bool has_points = false;
  CellList cells;  // CELLS, or POLYDATA's POLYGONS
  bool has_cells = false;
  CellList vertices, lines, strips;  // POLYDATA's other cells
  std::vector<int> types;            // CELL_TYPES
  bool has_types = false;
  int types_line = 0;
};

std::string upper(std::string_view s) {
  std::string u(s);
  std::transform(u.begin(), u.end(), u.begin(), [](unsigned char c) { return std::toupper(c); });
  return u;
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
  f.nodes.reserve(n);
  for (long long i = 0; i < n; ++i) {
    double x = in.finite("x coordinate");
    double y = in.finite("y coordinate");
    double z = in.finite("z coordinate");
    f.nodes.emplace_back(x, y, z);
  }
  f.has_points = true;
}

int read_point_index(TextScanner& in, std::size_t points, const std::string& cell) {
  long long i = in.integer("point index");
  if (i < 0 || i >= static_cast<long long>(points)) {
    in.fail(cell + " refers to point " + std::to_string(i) + "; the file has " +
            std::to_string(points) + " points");
  }
  return static_cast<int>(i);
}

// Classic layout: n cells, each "k i1 .. ik"; size counts every number.
CellList read_classic_cells(TextScanner& in, long long n, long long size, std::size_t points,
                            const char* what) {
  CellList cells;
  for (long long c = 0; c < n; ++c) {
    long long k = in.count("number of cell points");
    cells.line.push_back(in.line());
    const std::string name = std::string(what) + " " + std::to_string(c);
    for (long long j = 0; j < k; ++j)
      cells.connectivity.push_back(read_point_index(in, points, name));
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
CellList read_offset_cells(TextScanner& in, long long n, long long size, std::size_t points,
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
        read_point_index(in, points, std::string(what) + " " + std::to_string(c)));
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
  if (upper(in.peek()) == "OFFSETS") return read_offset_cells(in, n, size, f.nodes.size(), what);
  return read_classic_cells(in, n, size, f.nodes.size(), what);
}

void read_cell_types(TextScanner& in, VtkFile& f) {
  long long n = in.count("number of cell types");
  f.types_line = in.line();
  f.types.reserve(n);
  for (long long i = 0; i < n; ++i) f.types.push_back(in.index("cell type"));
  f.has_types = true;
}

// FIELD name n, then n arrays "name components tuples type" and their
// values; `out` (when given) receives the arrays of `tuples` tuples.
void read_field(TextScanner& in, long long tuples, std::vector<DataArray>* out) {
  in.token("field name");
  long long arrays = in.count("number of arrays");
  for (long long a = 0; a < arrays; ++a) {
    if (upper(in.peek()) == "METADATA") {  // version 5 writes it after an array
      in.token("METADATA");
      in.rest_of_line();
      while (!in.eof() && !split_tokens(in.rest_of_line()).empty()) {
      }
    }
    DataArray d;
    d.name = std::string(in.token("array name"));
    d.components = static_cast<int>(in.count("number of components"));
    if (d.components < 1) in.fail("field array " + d.name + " has no components");
    long long n = in.count("number of tuples");
    std::string_view type = in.token("data type");
    d.type = vtu_type_of_legacy(type);
    if (d.type.empty()) in.fail("unknown data type '" + std::string(type) + "'");
    for (long long v = 0; v < d.components * n; ++v) d.values.push_back(in.real("field value"));
    if (out && n == tuples) out->push_back(std::move(d));
  }
}

// METADATA runs to the next blank line.
void skip_metadata(TextScanner& in) {
  in.rest_of_line();
  while (!in.eof() && !split_tokens(in.rest_of_line()).empty()) {
  }
}

void read_section(TextScanner& in, const std::string& key, VtkFile& f) {
  const bool poly = f.dataset == "POLYDATA";
  if (key == "POINTS") {
    read_points(in, f);
  } else if ((poly && key == "POLYGONS") || (!poly && key == "CELLS")) {
    if (f.has_cells) in.fail("a second " + key + " section");
    f.cells = read_cells(in, f, poly ? "polygon" : "cell");
    f.has_cells = true;
  } else if (poly && (key == "VERTICES" || key == "LINES" || key == "TRIANGLE_STRIPS")) {
    CellList& list = key == "VERTICES" ? f.vertices : key == "LINES" ? f.lines : f.strips;
    if (list.size() > 0) in.fail("a second " + key + " section");
    list = read_cells(in, f, "cell");
  } else if (!poly && key == "CELL_TYPES") {
    read_cell_types(in, f);
  } else if (key == "FIELD") {
    read_field(in, 0, nullptr);  // the dataset's field data: not per point or cell
  } else if (key == "METADATA") {
    skip_metadata(in);
  } else {
    in.fail("unexpected keyword '" + key + "' in a " + f.dataset + " dataset");
  }
}

void add_cells(RawMesh& raw, const CellList& cells, int c, int type) {
  raw.connectivity.insert(raw.connectivity.end(), cells.connectivity.begin() + cells.offsets[c],
                          cells.connectivity.begin() + cells.offsets[c + 1]);
  raw.close_element(vtk_kind(type), type, cells.line[c]);
}

// VTK's order of POLYDATA's cells (their cell data follows it): vertices,
// lines, polygons, strips.
void resolve_polydata(const TextScanner& in, const VtkFile& f, RawMesh& raw) {
  for (int c = 0; c < f.vertices.size(); ++c)
    add_cells(raw, f.vertices, c, f.vertices.points(c) == 1 ? 1 : 2);
  for (int c = 0; c < f.lines.size(); ++c)
    add_cells(raw, f.lines, c, f.lines.points(c) == 2 ? 3 : 4);
  for (int c = 0; c < f.cells.size(); ++c) {
    if (f.cells.points(c) != 3) {
      in.fail_at(f.cells.line[c], "polygon " + std::to_string(c) + " has " +
                                      std::to_string(f.cells.points(c)) +
                                      " vertices; only triangles are supported");
    }
    add_cells(raw, f.cells, c, kVtkTriangle);
  }
  for (int c = 0; c < f.strips.size(); ++c) add_cells(raw, f.strips, c, 6);
}

void resolve_grid(const TextScanner& in, const VtkFile& f, RawMesh& raw) {
  if (f.has_cells != f.has_types)
    throw MeshError(in.source() + ": CELLS and CELL_TYPES must come together");
  if (f.cells.size() != static_cast<int>(f.types.size())) {
    in.fail_at(f.types_line, std::to_string(f.types.size()) + " cell types for " +
                                 std::to_string(f.cells.size()) + " cells");
  }
  for (int c = 0; c < f.cells.size(); ++c) {
    const int type = f.types[c];
    const long long want = type == kVtkTriangle ? 3 : type == kVtkTetrahedron ? 4 : 0;
    if (want != 0 && f.cells.points(c) != want) {
      in.fail_at(f.cells.line[c], "cell " + std::to_string(c) + " is a " + vtk_type(type)->name +
                                      " (type " + std::to_string(type) + ") with " +
                                      std::to_string(f.cells.points(c)) + " points");
    }
    add_cells(raw, f.cells, c, type);
  }
}

// --- attribute data ---

// SCALARS, VECTORS, NORMALS, TENSORS, ... of `tuples` points or cells.
DataArray read_attribute(TextScanner& in, const std::string& key, long long tuples) {
  DataArray d;
  d.name = std::string(in.token("attribute name"));
  long long components = 1;
  if (key == "COLOR_SCALARS") {
    components = in.count("number of colour values");
    d.type = "Float32";
  } else {
    if (key == "TEXTURE_COORDINATES") components = in.count("texture dimension");
    std::string_view type = in.token("data type");
    d.type = vtu_type_of_legacy(type);
    if (d.type.empty()) in.fail("unknown data type '" + std::string(type) + "'");
    if (key == "VECTORS" || key == "NORMALS") components = 3;
    if (key == "TENSORS") components = 9;
    if (key == "TENSORS6") components = 6;
    if (key == "SCALARS") {
      long long given = 0;
      if (parse_integer(in.peek(), given)) components = in.count("number of components");
      if (components < 1) in.fail(key + " " + d.name + " has no components");
      if (upper(in.peek()) == "LOOKUP_TABLE") {
        in.token("LOOKUP_TABLE");
        in.token("lookup table name");
      }
    }
  }
  // Found by fuzzing: "SCALARS name float 0" gave an array of no
  // components, which no writer can write.
  if (components < 1) in.fail(key + " " + d.name + " has no components");
  d.components = static_cast<int>(components);
  for (long long v = 0; v < tuples * components; ++v) d.values.push_back(in.real("data value"));
  return d;
}

bool is_attribute(const std::string& key) {
  for (const char* k : {"SCALARS", "COLOR_SCALARS", "VECTORS", "NORMALS", "TENSORS", "TENSORS6",
                        "TEXTURE_COORDINATES", "GLOBAL_IDS", "PEDIGREE_IDS"}) {
    if (key == k) return true;
  }
  return false;
}

// POINT_DATA n / CELL_DATA n, each followed by its attributes, to the end.
void read_attributes(TextScanner& in, std::string key, std::size_t points, std::size_t cells,
                     MeshExtras& extras) {
  std::vector<DataArray>* out = nullptr;
  long long tuples = 0;
  while (true) {
    if (key == "POINT_DATA" || key == "CELL_DATA") {
      const bool point = key == "POINT_DATA";
      tuples = in.count("number of tuples");
      const std::size_t expected = point ? points : cells;
      if (static_cast<std::size_t>(tuples) != expected)
        in.fail(key + " " + std::to_string(tuples) + " for " + std::to_string(expected) +
                (point ? " points" : " cells"));
      out = point ? &extras.point_data : &extras.cell_data;
    } else if (!out) {
      in.fail("unexpected keyword '" + key + "'");
    } else if (is_attribute(key)) {
      out->push_back(read_attribute(in, key, tuples));
    } else if (key == "FIELD") {
      read_field(in, tuples, out);
    } else if (key == "LOOKUP_TABLE") {  // a colour table of SCALARS: not data
      in.token("lookup table name");
      long long size = in.count("lookup table size");
      for (long long v = 0; v < 4 * size; ++v) in.real("lookup table value");
    } else if (key == "METADATA") {
      skip_metadata(in);
    } else {
      in.fail("unexpected keyword '" + key + "' in the attribute data");
    }
    if (in.at_end()) return;
    key = upper(in.token("keyword"));
  }
}

}  // namespace

RawMesh read_vtk(std::string_view text, const std::string& source, Warnings& warnings) {
  TextScanner in(text, source);
  VtkFile f;
  f.dataset = read_header(in);
  std::string key;
  while (!in.at_end()) {
    key = upper(in.token("keyword"));
    if (key == "POINT_DATA" || key == "CELL_DATA") break;
    read_section(in, key, f);
    key.clear();
  }
  if (!f.has_points) throw MeshError(source + ": no POINTS section");
  RawMesh raw;
  raw.extras.element_types = ElementTypes::Vtk;
  if (f.dataset == "POLYDATA") {
    resolve_polydata(in, f, raw);
  } else {
    resolve_grid(in, f, raw);
  }
  raw.nodes = std::move(f.nodes);
  if (!key.empty()) {
    try {
      read_attributes(in, key, raw.nodes.size(), raw.size(), raw.extras);
    } catch (const MeshError& e) {
      warnings.push_back(std::string(e.what()) +
                         "; the point and cell data from there on are not carried");
    }
  }
  return raw;
}

}  // namespace ralign::io::detail
