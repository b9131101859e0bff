#include "svg_cut_picture.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace ralign::cli {
namespace {

constexpr double kPanel = 760, kMargin = 12, kLine = 18, kLegend = 64;
// A section or segment smaller than this times its element's longest edge squared is a touch
// at a corner or an edge, not a cut.
constexpr double kTouching = 1e-20;

const char* const kSurfaceColours[] = {"#1f4fd8", "#0a8f3c", "#7b2cbf", "#00838f",
                                       "#1a1a1a", "#8c564b", "#d81b60", "#5c6b00"};

// The colour bar: quality -> colour, linear between stops (YlOrRd, dark at 0).
struct Stop {
  double q;
  int r, g, b;
};
constexpr Stop kStops[] = {
    {0.0, 0x80, 0x00, 0x26}, {0.2, 0xbd, 0x00, 0x26}, {0.35, 0xe3, 0x1a, 0x1c},
    {0.5, 0xfc, 0x4e, 0x2a}, {0.6, 0xfd, 0x8d, 0x3c}, {0.7, 0xfe, 0xb2, 0x4c},
    {0.8, 0xfe, 0xd9, 0x76}, {0.9, 0xff, 0xed, 0xa0}, {1.0, 0xff, 0xff, 0xcc}};
constexpr const char* kInverted = "#400040";

std::string hex(int r, int g, int b) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", r, g, b);
  return buf;
}

std::string fmt(double v, const char* format = "%.2f") {
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);  // no -0.00
  return s;
}

std::string escape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '&')
      out += "&amp;";
    else if (ch == '<')
      out += "&lt;";
    else if (ch == '>')
      out += "&gt;";
    else
      out += ch;
  }
  return out;
}

// Signed distances (times |normal|) of points to the plane: >= 0 is above.
double side(const Vec3& x, const CutPlane& plane) { return (x - plane.origin).dot(plane.normal); }

// Where the edge (a, b) of a crossing pair meets the plane, from its lower index.
Vec3 edge_point(const std::vector<Vec3>& x, int a, int b, double sa, double sb) {
  if (a > b) {
    std::swap(a, b);
    std::swap(sa, sb);
  }
  return x[a] + (sa / (sa - sb)) * (x[b] - x[a]);
}

std::vector<std::array<Vec3, 2>> trace_faces(const std::vector<Vec3>& x,
                                             const std::vector<Triangle>& faces,
                                             const CutPlane& plane) {
  std::vector<std::array<Vec3, 2>> out;
  for (const Triangle& f : faces) {
    const double s[3] = {side(x[f[0]], plane), side(x[f[1]], plane), side(x[f[2]], plane)};
    const int above = (s[0] >= 0) + (s[1] >= 0) + (s[2] >= 0);
    if (above == 0 || above == 3) continue;
    // The corner alone on its side, and the other two.
    const bool lone_above = above == 1;
    int k = 0;
    while ((s[k] >= 0) != lone_above) ++k;
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    std::array<Vec3, 2> segment = {edge_point(x, f[k], f[i], s[k], s[i]),
                                   edge_point(x, f[k], f[j], s[k], s[j])};
    // A triangle touching the plane at a corner only has no segment there.
    const double longest =
        std::max({(x[f[0]] - x[f[1]]).squaredNorm(), (x[f[1]] - x[f[2]]).squaredNorm(),
                  (x[f[2]] - x[f[0]]).squaredNorm()});
    if ((segment[1] - segment[0]).squaredNorm() > kTouching * longest) out.push_back(segment);
  }
  return out;
}

// Plane coordinates (u to the right, v up, seen from the normal's side) and pixels.
struct View {
  Vec3 origin, u, v;
  Box2 world;
  double scale = 1, left = 0, top = 0, width = 0, height = 0;

  Vec2 plane(const Vec3& x) const { return {(x - origin).dot(u), (x - origin).dot(v)}; }
  Vec2 px(const Vec3& x) const {
    const Vec2 p = plane(x);
    return {left + (p.x() - world.lo.x()) * scale, top + (world.hi.y() - p.y()) * scale};
  }
};

View make_view(const CutPlane& plane) {
  View view;
  const Vec3 n = plane.normal.normalized();
  const Vec3 up = std::abs(n.z()) > 0.9 ? Vec3::UnitY() : Vec3::UnitZ();
  view.origin = plane.origin;
  view.v = (up - up.dot(n) * n).normalized();
  view.u = view.v.cross(n);  // u x v = n: the viewer is on the normal's side
  return view;
}

void fit(View& view, const Box2& box, double top) {
  view.world = box;
  const Vec2 size = box.hi - box.lo;
  view.scale = kPanel / std::max({size.x(), size.y(), 1e-300});
  view.left = kMargin;
  view.top = top;
  view.width = size.x() * view.scale;
  view.height = size.y() * view.scale;
}

std::string xy(const Vec2& p) { return fmt(p.x()) + "," + fmt(p.y()); }

// "x", "-z", or the components when the direction is oblique.
std::string direction_name(const Vec3& d) {
  const char* names[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    if (std::abs(std::abs(d[k]) - 1) < 1e-9) return std::string(d[k] < 0 ? "-" : "") + names[k];
  return "(" + fmt(d.x()) + ", " + fmt(d.y()) + ", " + fmt(d.z()) + ")";
}

void text(std::ostream& out, double x, double y, const std::string& s, int size = 13,
          const char* anchor = "start") {
  out << "<text x=\"" << fmt(x) << "\" y=\"" << fmt(y)
      << "\" font-family=\"sans-serif\" font-size=\"" << size << "\" text-anchor=\"" << anchor
      << "\">" << escape(s) << "</text>\n";
}

void segments_path(std::ostream& out, const View& view, const std::vector<std::array<Vec3, 2>>& s,
                   const char* cls, const std::string& colour, double width) {
  if (s.empty()) return;
  out << "<path class=\"" << cls << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\""
      << fmt(width, "%.1f") << "\" stroke-linecap=\"round\" d=\"";
  for (const auto& [a, b] : s) out << 'M' << xy(view.px(a)) << 'L' << xy(view.px(b));
  out << "\"/>\n";
}

// The colour bar with its ticks, the inverted swatch, the lines' keys and the axes.
void draw_legend(std::ostream& out, const CutPicture& p, const View& view, double top) {
  constexpr double bar = 300, left = kMargin + 52;
  text(out, kMargin, top + 11, "quality");  // of the tetrahedron, whatever its section's shape
  out << "<linearGradient id=\"quality\" x1=\"0\" x2=\"1\" y1=\"0\" y2=\"0\">";
  for (const Stop& s : kStops)
    out << "<stop offset=\"" << fmt(s.q) << "\" stop-color=\"" << hex(s.r, s.g, s.b) << "\"/>";
  out << "</linearGradient>\n<rect x=\"" << fmt(left) << "\" y=\"" << fmt(top) << "\" width=\""
      << fmt(bar)
      << "\" height=\"14\" fill=\"url(#quality)\" stroke=\"#000000\" stroke-width=\"0.5\"/>\n";
  for (int k = 0; k <= 5; ++k) {
    const double x = left + bar * k / 5.0;
    out << "<path stroke=\"#000000\" stroke-width=\"0.7\" d=\"M" << fmt(x) << ',' << fmt(top + 14)
        << 'L' << fmt(x) << ',' << fmt(top + 18) << "\"/>\n";
    text(out, x, top + 30, fmt(k / 5.0, "%.1f"), 11, "middle");
  }
  double x = left + bar + 16;
  out << "<rect x=\"" << fmt(x) << "\" y=\"" << fmt(top) << "\" width=\"14\" height=\"14\" fill=\""
      << kInverted << "\"/>\n";
  text(out, x + 18, top + 11, "inverted");
  // The lines: each surface's trace and the outline, on a second row.
  x = kMargin;
  const double row = top + 50;
  auto key = [&](const std::string& colour, double width, const std::string& label) {
    out << "<path fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << fmt(width, "%.1f")
        << "\" d=\"M" << fmt(x) << ',' << fmt(row - 4) << "l24,0\"/>\n";
    text(out, x + 30, row, label);
    x += 40 + 7.5 * label.size();
  };
  for (size_t s = 0; s < p.surfaces.size(); ++s)
    key(kSurfaceColours[s % std::size(kSurfaceColours)], 3, "surface " + p.surfaces[s].id);
  key("#000000", 1.5, "domain boundary");
  // Which way the world runs on the picture.
  const double ax = kMargin + std::max(view.width, kPanel) - 150, ay = top + 34;
  out << "<path fill=\"none\" stroke=\"#000000\" stroke-width=\"1.2\" d=\"M" << fmt(ax) << ','
      << fmt(ay) << "l28,0m-6,-4l6,4l-6,4M" << fmt(ax) << ',' << fmt(ay)
      << "l0,-28m-4,6l4,-6l4,6\"/>\n";
  text(out, ax + 34, ay + 4, direction_name(view.u), 12);
  text(out, ax + 6, ay - 30, direction_name(view.v), 12);
}

}  // namespace

std::vector<Vec3> tet_section(const TetMesh& mesh, int t, const CutPlane& plane) {
  const Tet& tet = mesh.tets[t];
  double s[4];
  int above[4], below[4], na = 0, nb = 0;
  for (int k = 0; k < 4; ++k) {
    s[k] = side(mesh.nodes[tet[k]], plane);
    (s[k] >= 0 ? above[na++] : below[nb++]) = k;
  }
  auto cut = [&](int i, int j) { return edge_point(mesh.nodes, tet[i], tet[j], s[i], s[j]); };
  if (na == 0 || nb == 0) return {};
  std::vector<Vec3> corners;
  if (na == 1 || nb == 1) {
    const int lone = na == 1 ? above[0] : below[0];
    const int* others = na == 1 ? below : above;
    corners = {cut(lone, others[0]), cut(lone, others[1]), cut(lone, others[2])};
  } else {  // two and two: round the four crossing edges, each next one sharing a corner
    corners = {cut(above[0], below[0]), cut(above[0], below[1]), cut(above[1], below[1]),
               cut(above[1], below[0])};
  }
  // A tetrahedron touching the plane at a corner or along an edge has no section there.
  Vec3 twice_area = Vec3::Zero();
  for (size_t k = 1; k + 1 < corners.size(); ++k)
    twice_area += (corners[k] - corners[0]).cross(corners[k + 1] - corners[0]);
  double longest = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      longest = std::max(longest, (mesh.nodes[tet[i]] - mesh.nodes[tet[j]]).squaredNorm());
  if (twice_area.norm() <= 2 * kTouching * longest) return {};
  return corners;
}

std::vector<std::array<Vec3, 2>> plane_trace(const Mesh& triangulation, const CutPlane& plane) {
  return trace_faces(triangulation.nodes, triangulation.triangles, plane);
}

std::vector<std::array<Vec3, 2>> boundary_trace(const TetMesh& mesh, const CutPlane& plane) {
  std::vector<Triangle> faces;
  faces.reserve(4 * mesh.tets.size());
  for (const Tet& t : mesh.tets)
    for (int k = 0; k < 4; ++k) {
      Triangle f = {t[(k + 1) % 4], t[(k + 2) % 4], t[(k + 3) % 4]};
      std::sort(f.begin(), f.end());
      faces.push_back(f);
    }
  std::sort(faces.begin(), faces.end());
  std::vector<Triangle> boundary;
  for (size_t i = 0; i < faces.size();) {
    size_t j = i;
    while (j < faces.size() && faces[j] == faces[i]) ++j;
    if (j - i == 1) boundary.push_back(faces[i]);
    i = j;
  }
  return trace_faces(mesh.nodes, boundary, plane);
}

std::string tet_quality_colour(double q) {
  if (!(q > 0)) return kInverted;
  q = std::min(q, 1.0);
  size_t k = 1;
  while (k + 1 < std::size(kStops) && kStops[k].q < q) ++k;
  const Stop &a = kStops[k - 1], &b = kStops[k];
  const double t = std::clamp((q - a.q) / (b.q - a.q), 0.0, 1.0);
  auto mix = [t](int x, int y) { return static_cast<int>(std::lround(x + t * (y - x))); };
  return hex(mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b));
}

std::string cut_picture_svg(const CutPicture& p) {
  if (p.quality.size() != p.mesh.tets.size())
    throw std::invalid_argument("cut picture: " + std::to_string(p.quality.size()) +
                                " qualities for " + std::to_string(p.mesh.tets.size()) +
                                " tetrahedra");
  View view = make_view(p.plane);
  std::vector<std::pair<int, std::vector<Vec3>>> sections;
  Box2 box;
  double qmin = std::numeric_limits<double>::infinity(), qsum = 0;
  for (int t = 0; t < p.mesh.num_tets(); ++t) {
    std::vector<Vec3> corners = tet_section(p.mesh, t, p.plane);
    if (corners.empty()) continue;
    for (const Vec3& c : corners) box.extend(view.plane(c));
    qmin = std::min(qmin, p.quality[t]);
    qsum += p.quality[t];
    sections.emplace_back(t, std::move(corners));
  }
  const auto outline = boundary_trace(p.mesh, p.plane);
  std::vector<std::vector<std::array<Vec3, 2>>> traces;
  for (const CutSurface& s : p.surfaces) traces.push_back(plane_trace(s.triangulation, p.plane));
  for (const auto& trace : traces)
    for (const auto& [a, b] : trace) {
      box.extend(view.plane(a));
      box.extend(view.plane(b));
    }
  if (box.empty()) box.extend(Vec2::Zero());  // the plane misses everything
  const Vec2 pad = Vec2::Constant(0.03 * std::max((box.hi - box.lo).maxCoeff(), 1e-3));
  box.lo -= pad;
  box.hi += pad;
  fit(view, box, kMargin + 2 * kLine + 4);
  const double width = 2 * kMargin + std::max(view.width, kPanel);
  const double height = view.top + view.height + kLegend + 2 * kMargin;

  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fmt(width) << "\" height=\""
      << fmt(height) << "\" viewBox=\"0 0 " << fmt(width) << ' ' << fmt(height) << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  text(out, kMargin, kMargin + 12, p.title, 15);
  const Vec3 n = p.plane.normal.normalized();
  auto point = [](const Vec3& x) {
    return "(" + fmt(x.x(), "%.3g") + ", " + fmt(x.y(), "%.3g") + ", " + fmt(x.z(), "%.3g") + ")";
  };
  std::string figures = "cut through " + point(p.plane.origin) + ", normal " + point(n) + ": " +
                        std::to_string(sections.size()) + " tetrahedra";
  if (!sections.empty())
    figures +=
        ", quality min " + fmt(qmin, "%.3f") + " mean " + fmt(qsum / sections.size(), "%.3f");
  text(out, kMargin, kMargin + 12 + kLine, figures, 12);

  out << "<rect x=\"" << fmt(view.left) << "\" y=\"" << fmt(view.top) << "\" width=\""
      << fmt(view.width) << "\" height=\"" << fmt(view.height) << "\" fill=\"#f4f4f4\"/>\n";
  out << "<g stroke=\"#7a7a7a\" stroke-width=\"0.35\" stroke-linejoin=\"round\">\n";
  for (const auto& [t, corners] : sections) {
    out << "<polygon class=\"section\" points=\"";
    for (size_t k = 0; k < corners.size(); ++k) out << (k ? " " : "") << xy(view.px(corners[k]));
    out << "\" fill=\"" << tet_quality_colour(p.quality[t]) << "\"/>\n";
  }
  out << "</g>\n";
  // Inverted tetrahedra outlined too, since their sections are often slivers.
  for (const auto& [t, corners] : sections) {
    if (p.quality[t] > 0) continue;
    out << "<polygon class=\"inverted\" fill=\"none\" stroke=\"" << kInverted
        << "\" stroke-width=\"2\" stroke-linejoin=\"round\" points=\"";
    for (size_t k = 0; k < corners.size(); ++k) out << (k ? " " : "") << xy(view.px(corners[k]));
    out << "\"/>\n";
  }
  segments_path(out, view, outline, "outline", "#000000", 1.5);
  for (size_t s = 0; s < traces.size(); ++s)
    segments_path(out, view, traces[s], "trace", kSurfaceColours[s % std::size(kSurfaceColours)],
                  3.0);
  draw_legend(out, p, view, view.top + view.height + kMargin);
  out << "</svg>\n";
  return out.str();
}

void write_cut_svg_file(const std::string& path, const CutPicture& picture) {
  std::ofstream out(path);
  if (!out)
    throw std::runtime_error("cannot open " + path + " for writing: " + std::strerror(errno));
  out << cut_picture_svg(picture);
  if (!out) throw std::runtime_error("error writing " + path);
}

}  // namespace ralign::cli
