// VTK XML UnstructuredGrid (.vtu) with ASCII DataArrays: the Points array,
// the connectivity/offsets/types arrays of Cells (every cell type), and the
// arrays of PointData and CellData, carried for the writer. Binary and
// appended points or cells are refused; a data array that cannot be carried
// (binary, a string, the wrong size) is left out with a warning.
//
// This is not a general XML parser: it finds the few elements it needs by
// name, which suffices for what VTK, ParaView, meshio and vtu_writer.cpp write.
#include <algorithm>
#include <cstring>
#include <map>
#include <optional>

#include "data_arrays.hpp"
#include "element_types.hpp"
#include "formats.hpp"
#include "ralign/errors.hpp"
#include "text_scanner.hpp"

namespace ralign::io::detail {

namespace {

struct XmlElement {
  std::map<std::string, std::string, std::less<>> attributes;
  std::string_view body;  // text between the start and the end tag
  std::size_t end = 0;    // one past the end tag
  int line = 0;           // line of the start tag
};

int line_at(std::string_view text, std::size_t pos) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
}

// XML's five entities in an attribute value (a DataArray's Name may hold
// them: vtu_writer.cpp escapes what it writes).
std::string xml_unescape(std::string_view s) {
  static const std::pair<const char*, char> kEntities[] = {
      {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    bool replaced = false;
    for (const auto& [entity, c] : kEntities) {
      if (s.substr(i, std::strlen(entity)) == entity) {
        out += c;
        i += std::strlen(entity) - 1;
        replaced = true;
        break;
      }
    }
    if (!replaced) out += s[i];
  }
  return out;
}

std::size_t parse_attributes(std::string_view text, std::size_t pos, XmlElement& e) {
  while (pos < text.size() && text[pos] != '>') {
    std::size_t eq = text.find('=', pos);
    std::size_t close = text.find('>', pos);
    if (eq == std::string_view::npos || eq > close) return close;
    std::size_t q1 = text.find_first_of("\"'", eq);
    std::size_t q2 = q1 == std::string_view::npos ? q1 : text.find(text[q1], q1 + 1);
    if (q2 == std::string_view::npos) return std::string_view::npos;
    std::string_view key = text.substr(pos, eq - pos);
    key.remove_prefix(std::min(key.find_first_not_of(" \t\r\n/"), key.size()));
    key = key.substr(0, key.find_last_not_of(" \t\r\n") + 1);
    e.attributes.emplace(std::string(key), xml_unescape(text.substr(q1 + 1, q2 - q1 - 1)));
    pos = q2 + 1;
  }
  return pos;
}

// The first element <name ...>...</name> (or <name .../>) in text[from, to).
std::optional<XmlElement> find_element(std::string_view text, std::string_view name,
                                       std::size_t from, std::size_t to,
                                       const std::string& source) {
  const std::string open = "<" + std::string(name);
  for (std::size_t pos = text.find(open, from); pos < to; pos = text.find(open, pos + 1)) {
    char next = pos + open.size() < text.size() ? text[pos + open.size()] : '\0';
    if (next != '>' && next != '/' && next != ' ' && next != '\t' && next != '\r' && next != '\n')
      continue;
    XmlElement e;
    e.line = line_at(text, pos);
    std::size_t gt = parse_attributes(text, pos + open.size(), e);
    if (gt == std::string_view::npos || gt >= text.size()) {
      throw MeshError(source + ":" + std::to_string(e.line) + ": unterminated <" +
                      std::string(name) + "> tag");
    }
    if (text[gt - 1] == '/') {
      e.body = text.substr(gt + 1, 0);  // empty, but placed, so offsets into text stay valid
      e.end = gt + 1;
      return e;
    }
    const std::string close = "</" + std::string(name) + ">";
    std::size_t stop = text.find(close, gt + 1);
    if (stop == std::string_view::npos) {
      throw MeshError(source + ":" + std::to_string(e.line) + ": no " + close +
                      " for this element");
    }
    e.body = text.substr(gt + 1, stop - gt - 1);
    e.end = stop + close.size();
    return e;
  }
  return std::nullopt;
}

XmlElement require_element(std::string_view text, std::string_view name, std::size_t from,
                           std::size_t to, const std::string& source) {
  auto e = find_element(text, name, from, to, source);
  if (!e) throw MeshError(source + ": no <" + std::string(name) + "> element");
  return *e;
}

std::string attribute(const XmlElement& e, std::string_view key) {
  auto it = e.attributes.find(key);
  return it == e.attributes.end() ? std::string() : it->second;
}

[[noreturn]] void fail(const std::string& source, int line, const std::string& what) {
  throw MeshError(source + ":" + std::to_string(line) + ": " + what);
}

long long count_attribute(const XmlElement& e, std::string_view key, const std::string& source) {
  long long n = 0;
  if (!parse_integer(attribute(e, key), n) || n < 0) {
    fail(source, e.line, std::string(key) + " is missing or not a count");
  }
  return n;
}

// The DataArray elements inside `parent`.
std::vector<XmlElement> data_arrays(std::string_view text, const XmlElement& parent,
                                    const std::string& source) {
  std::vector<XmlElement> arrays;
  std::size_t from = parent.body.data() - text.data();
  std::size_t to = from + parent.body.size();
  while (auto a = find_element(text, "DataArray", from, to, source)) {
    std::string format = attribute(*a, "format");
    if (format != "ascii") {
      std::string name = attribute(*a, "Name");
      fail(source, a->line,
           (name.empty() ? "DataArray" : "DataArray '" + name + "'") + " has format=\"" + format +
               "\"; only ASCII VTU is supported");
    }
    from = a->end;
    arrays.push_back(std::move(*a));
  }
  return arrays;
}

const XmlElement& named_array(const std::vector<XmlElement>& arrays, const XmlElement& cells,
                              std::string_view name, const std::string& source) {
  for (const auto& a : arrays) {
    if (attribute(a, "Name") == name) return a;
  }
  fail(source, cells.line, "<Cells> has no DataArray named '" + std::string(name) + "'");
}

std::vector<Vec3> read_points(std::string_view text, const XmlElement& piece, long long n,
                              const std::string& source) {
  std::size_t from = piece.body.data() - text.data();
  XmlElement points = require_element(text, "Points", from, from + piece.body.size(), source);
  std::vector<XmlElement> arrays = data_arrays(text, points, source);
  if (arrays.empty()) fail(source, points.line, "<Points> has no DataArray");
  const XmlElement& a = arrays.front();
  if (attribute(a, "NumberOfComponents") != "3")
    fail(source, a.line, "Points must have NumberOfComponents=\"3\"");
  TextScanner in(a.body, source, a.line);
  std::vector<Vec3> nodes;
  for (long long i = 0; i < n; ++i) {
    double x = in.finite("x coordinate");
    double y = in.finite("y coordinate");
    double z = in.finite("z coordinate");
    nodes.emplace_back(x, y, z);
  }
  if (!in.at_end()) in.fail("more point coordinates than NumberOfPoints=" + std::to_string(n));
  return nodes;
}

// Reads exactly n integers of a DataArray, with the line of each.
std::vector<long long> read_integers(const XmlElement& a, long long n, const std::string& source,
                                     std::vector<int>* lines = nullptr) {
  TextScanner in(a.body, source, a.line);
  std::vector<long long> values;
  const std::string what = attribute(a, "Name") + " value";
  for (long long i = 0; i < n; ++i) {
    values.push_back(in.integer(what.c_str()));
    if (lines) lines->push_back(in.line());
  }
  if (!in.at_end())
    in.fail("more " + attribute(a, "Name") + " values than expected (" + std::to_string(n) + ")");
  return values;
}

struct VtuCells {
  std::vector<long long> offsets;  // end of each cell in connectivity (VTU convention)
  std::vector<long long> connectivity;
  std::vector<int> connectivity_line;
  std::vector<long long> types;
  std::vector<int> type_line;
};

VtuCells read_cells(std::string_view text, const XmlElement& piece, long long n,
                    const std::string& source) {
  std::size_t from = piece.body.data() - text.data();
  XmlElement cells = require_element(text, "Cells", from, from + piece.body.size(), source);
  std::vector<XmlElement> arrays = data_arrays(text, cells, source);
  VtuCells c;
  const XmlElement& offsets = named_array(arrays, cells, "offsets", source);
  c.offsets = read_integers(offsets, n, source);
  for (std::size_t i = 0; i < c.offsets.size(); ++i) {
    if (c.offsets[i] < (i ? c.offsets[i - 1] : 0))
      fail(source, offsets.line, "offsets are not ascending");
  }
  long long size = c.offsets.empty() ? 0 : c.offsets.back();
  c.connectivity = read_integers(named_array(arrays, cells, "connectivity", source), size, source,
                                 &c.connectivity_line);
  c.types = read_integers(named_array(arrays, cells, "types", source), n, source, &c.type_line);
  return c;
}

void check_indices(const VtuCells& c, long long points, const std::string& source) {
  for (std::size_t j = 0; j < c.connectivity.size(); ++j) {
    if (c.connectivity[j] < 0 || c.connectivity[j] >= points) {
      auto cell = std::upper_bound(c.offsets.begin(), c.offsets.end(), static_cast<long long>(j)) -
                  c.offsets.begin();
      fail(source, c.connectivity_line[j],
           "cell " + std::to_string(cell) + " refers to point " +
               std::to_string(c.connectivity[j]) + "; the file has " + std::to_string(points) +
               " points");
    }
  }
}

void add_cells(const VtuCells& c, const std::string& source, RawMesh& raw) {
  for (std::size_t i = 0; i < c.types.size(); ++i) {
    const long long begin = i ? c.offsets[i - 1] : 0;
    const long long size = c.offsets[i] - begin;
    const int type = static_cast<int>(c.types[i]);
    const long long want = type == kVtkTriangle ? 3 : type == kVtkTetrahedron ? 4 : 0;
    if (want != 0 && size != want) {
      fail(source, c.type_line[i],
           "cell " + std::to_string(i) + " is a " + vtk_type(type)->name + " (type " +
               std::to_string(type) + ") with " + std::to_string(size) + " points");
    }
    for (long long j = begin; j < c.offsets[i]; ++j)
      raw.connectivity.push_back(static_cast<int>(c.connectivity[j]));
    raw.close_element(vtk_kind(type), type, c.type_line[i]);
  }
}

// The arrays of <PointData> or <CellData>, each of `tuples` tuples; one that
// cannot be carried is left out with a warning.
void read_data(std::string_view text, const XmlElement& piece, std::string_view element,
               std::size_t tuples, const std::string& source, std::vector<DataArray>& out,
               Warnings& warnings) {
  std::size_t from = piece.body.data() - text.data();
  auto parent = find_element(text, element, from, from + piece.body.size(), source);
  if (!parent) return;
  from = parent->body.data() - text.data();
  const std::size_t to = from + parent->body.size();
  while (auto a = find_element(text, "DataArray", from, to, source)) {
    from = a->end;
    const std::string name = attribute(*a, "Name");
    const std::string where = source + ":" + std::to_string(a->line) + ": " + std::string(element) +
                              " array '" + name + "'";
    // Found by fuzzing: an array without a name cannot be written back.
    if (name.empty()) {
      warnings.push_back(source + ":" + std::to_string(a->line) + ": " + std::string(element) +
                         " array without a Name; not carried");
      continue;
    }
    DataArray d;
    d.name = name;
    d.type = attribute(*a, "type");
    long long components = 1;
    if (!attribute(*a, "NumberOfComponents").empty() &&
        (!parse_integer(attribute(*a, "NumberOfComponents"), components) || components < 1)) {
      warnings.push_back(where + " has no valid NumberOfComponents; not carried");
      continue;
    }
    d.components = static_cast<int>(components);
    if (attribute(*a, "format") != "ascii" || !is_known_vtu_type(d.type)) {
      warnings.push_back(where + " (format=\"" + attribute(*a, "format") + "\", type=\"" + d.type +
                         "\") is not ASCII numbers; not carried");
      continue;
    }
    TextScanner in(a->body, source, a->line);
    try {
      while (!in.at_end()) d.values.push_back(in.real("data value"));
    } catch (const MeshError& e) {
      warnings.push_back(std::string(e.what()) + "; " + std::string(element) + " array '" + name +
                         "' not carried");
      continue;
    }
    if (d.values.size() != tuples * d.components) {
      warnings.push_back(where + " has " + std::to_string(d.values.size()) + " values, not " +
                         std::to_string(tuples) + " x " + std::to_string(d.components) +
                         "; not carried");
      continue;
    }
    out.push_back(std::move(d));
  }
}

}  // namespace

RawMesh read_vtu(std::string_view text, const std::string& source, Warnings& warnings) {
  XmlElement file = require_element(text, "VTKFile", 0, text.size(), source);
  if (attribute(file, "type") != "UnstructuredGrid") {
    fail(source, file.line,
         "VTKFile type is '" + attribute(file, "type") + "', expected UnstructuredGrid");
  }
  std::size_t from = file.body.data() - text.data();
  XmlElement piece = require_element(text, "Piece", from, from + file.body.size(), source);
  if (find_element(text, "Piece", piece.end, text.size(), source)) {
    fail(source, piece.line, "more than one <Piece> is not supported");
  }
  long long points = count_attribute(piece, "NumberOfPoints", source);
  long long cells = count_attribute(piece, "NumberOfCells", source);
  // Each point and cell takes at least a character: larger counts are corrupt, not big.
  if (static_cast<std::size_t>(points) > text.size() ||
      static_cast<std::size_t>(cells) > text.size()) {
    fail(source, piece.line, "NumberOfPoints or NumberOfCells is too large for the file");
  }
  RawMesh raw;
  raw.extras.element_types = ElementTypes::Vtk;
  raw.nodes = read_points(text, piece, points, source);
  VtuCells c = read_cells(text, piece, cells, source);
  check_indices(c, points, source);
  add_cells(c, source, raw);
  read_data(text, piece, "PointData", points, source, raw.extras.point_data, warnings);
  read_data(text, piece, "CellData", cells, source, raw.extras.cell_data, warnings);
  return raw;
}

}  // namespace ralign::io::detail
