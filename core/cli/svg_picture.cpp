#include "svg_picture.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "ralign/quality.hpp"

namespace ralign::cli {
namespace {

constexpr double kMaxPanelWidth = 1000, kMaxPanelHeight = 600, kMargin = 10, kTitle = 22;

const char* const kCurveColours[] = {"#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd",
                                     "#17becf", "#8c564b", "#e377c2", "#bcbd22"};

// World box -> pixel rectangle at (left, top), y pointing down.
struct Panel {
  Box2 world;
  double scale = 1, left = 0, top = 0, width = 0, height = 0;

  Vec2 px(const Vec2& p) const {
    return {left + (p.x() - world.lo.x()) * scale, top + (world.hi.y() - p.y()) * scale};
  }
};

Panel make_panel(const Box2& world, double top) {
  Panel p;
  p.world = world;
  const Vec2 size = world.hi - world.lo;
  p.scale = std::min(kMaxPanelWidth / std::max(size.x(), 1e-300),
                     kMaxPanelHeight / std::max(size.y(), 1e-300));
  p.left = kMargin;
  p.top = top;
  p.width = size.x() * p.scale;
  p.height = size.y() * p.scale;
  return p;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string xy(const Vec2& p) { return fmt(p.x()) + "," + fmt(p.y()); }

// Red (q < 0.3) to white (q >= 0.85, so the 0.866 of a right-triangle grid is white); inverted dark
// purple.
std::string quality_colour(double q) {
  if (q <= 0) return "#400040";
  const double t = std::clamp((q - 0.3) / 0.55, 0.0, 1.0);
  const int gb = static_cast<int>(std::lround(255 * t));
  char buf[8];
  std::snprintf(buf, sizeof buf, "#ff%02x%02x", gb, gb);
  return buf;
}

std::vector<std::pair<int, int>> unique_edges(const Mesh& mesh) {
  std::vector<std::pair<int, int>> e;
  e.reserve(mesh.triangles.size() * 3);
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) e.emplace_back(std::minmax(t[k], t[(k + 1) % 3]));
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  return e;
}

Box2 mesh_box(const Mesh& mesh) {
  Box2 b;
  for (int v = 0; v < mesh.num_nodes(); ++v) b.extend(mesh.xy(v));
  const Vec2 pad = Vec2::Constant(0.02 * (b.hi - b.lo).maxCoeff());
  b.lo -= pad;
  b.hi += pad;
  return b;
}

Box2 triangle_box(const Mesh& mesh, const Triangle& t) {
  Box2 b;
  for (int k = 0; k < 3; ++k) b.extend(mesh.xy(t[k]));
  return b;
}

// A surface is seen from above (+z): faces turned away are not drawn.
std::vector<char> hidden_faces(const Mesh& mesh) {
  std::vector<char> hidden(mesh.triangles.size(), 0);
  if (is_planar(mesh)) return hidden;  // inverted plane triangles are shown, in purple
  for (int f = 0; f < mesh.num_triangles(); ++f) hidden[f] = signed_area(mesh, f) <= 0;
  return hidden;
}

// Mean ratio per triangle, in 3-D for a surface.
std::vector<double> picture_qualities(const Mesh& mesh) {
  if (is_planar(mesh)) return triangle_qualities(mesh);
  std::vector<double> q;
  for (const Triangle& t : mesh.triangles)
    q.push_back(mean_ratio(mesh.nodes[t[0]], mesh.nodes[t[1]], mesh.nodes[t[2]]));
  return q;
}

// An edge is drawn when both its nodes belong to a drawn face.
std::vector<char> shown_nodes(const Mesh& mesh, const std::vector<char>& hidden) {
  std::vector<char> shown(mesh.nodes.size(), 0);
  for (int f = 0; f < mesh.num_triangles(); ++f)
    if (!hidden[f])
      for (int v : mesh.triangles[f]) shown[v] = 1;
  return shown;
}

void draw_panel(std::ostream& out, const SvgScene& s, const Panel& p, int id,
                const std::vector<double>& quality, const std::vector<std::pair<int, int>>& edges,
                const std::vector<char>& hidden, const std::optional<Box2>& outline) {
  const std::vector<char> shown = shown_nodes(s.mesh, hidden);
  const bool zoomed = id > 0;
  out << "<clipPath id=\"panel" << id << "\"><rect x=\"" << fmt(p.left) << "\" y=\"" << fmt(p.top)
      << "\" width=\"" << fmt(p.width) << "\" height=\"" << fmt(p.height)
      << "\"/></clipPath>\n<g clip-path=\"url(#panel" << id << ")\">\n";
  out << "<rect x=\"" << fmt(p.left) << "\" y=\"" << fmt(p.top) << "\" width=\"" << fmt(p.width)
      << "\" height=\"" << fmt(p.height) << "\" fill=\"#f4f4f4\"/>\n";
  for (size_t f = 0; f < s.mesh.triangles.size(); ++f) {
    const Triangle& t = s.mesh.triangles[f];
    if (hidden[f] || !triangle_box(s.mesh, t).intersects(p.world)) continue;
    out << "<polygon points=\"" << xy(p.px(s.mesh.xy(t[0]))) << ' ' << xy(p.px(s.mesh.xy(t[1])))
        << ' ' << xy(p.px(s.mesh.xy(t[2]))) << "\" fill=\"" << quality_colour(quality[f])
        << "\"/>\n";
  }
  out << "<path fill=\"none\" stroke=\"#808080\" stroke-width=\"" << (zoomed ? "0.7" : "0.4")
      << "\" d=\"";
  for (const auto& [a, b] : edges) {
    if (!shown[a] || !shown[b]) continue;
    Box2 eb;
    eb.extend(s.mesh.xy(a));
    eb.extend(s.mesh.xy(b));
    if (!eb.intersects(p.world)) continue;
    out << 'M' << xy(p.px(s.mesh.xy(a))) << 'L' << xy(p.px(s.mesh.xy(b)));
  }
  out << "\"/>\n";
  for (size_t c = 0; c < s.curves.size(); ++c) {
    const Curve& curve = s.curves[c];
    out << "<path fill=\"none\" stroke=\"" << kCurveColours[c % std::size(kCurveColours)]
        << "\" stroke-width=\"" << (zoomed ? "2.5" : "1.5") << "\" d=\"";
    constexpr int kSamples = 24;
    for (int i = 0; i < curve.num_segments(); ++i)
      for (int k = 0; k <= kSamples; ++k)
        out << (i == 0 && k == 0 ? 'M' : 'L')
            << xy(p.px(curve.segments[i].eval(double(k) / kSamples)));
    out << "\"/>\n";
  }
  const char* r = zoomed ? "3.2" : "1.8";
  for (int v = 0; v < s.mesh.num_nodes(); ++v) {
    if (s.on_curve[v] < 0 || !p.world.contains(s.mesh.xy(v))) continue;
    out << "<circle cx=\"" << fmt(p.px(s.mesh.xy(v)).x()) << "\" cy=\""
        << fmt(p.px(s.mesh.xy(v)).y()) << "\" r=\"" << r << "\" fill=\"#000000\"/>\n";
  }
  if (outline) {
    const Vec2 a = p.px({outline->lo.x(), outline->hi.y()}),
               b = p.px({outline->hi.x(), outline->lo.y()});
    out << "<rect x=\"" << fmt(a.x()) << "\" y=\"" << fmt(a.y()) << "\" width=\""
        << fmt(b.x() - a.x()) << "\" height=\"" << fmt(b.y() - a.y())
        << "\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1\" stroke-dasharray=\"6,3\"/>\n";
  }
  out << "</g>\n<rect x=\"" << fmt(p.left) << "\" y=\"" << fmt(p.top) << "\" width=\""
      << fmt(p.width) << "\" height=\"" << fmt(p.height)
      << "\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1\"/>\n";
}

void draw_caption(std::ostream& out, double left, double baseline, const std::string& text) {
  std::string esc;
  for (char ch : text) {
    if (ch == '&')
      esc += "&amp;";
    else if (ch == '<')
      esc += "&lt;";
    else if (ch == '>')
      esc += "&gt;";
    else
      esc += ch;
  }
  out << "<text x=\"" << fmt(left) << "\" y=\"" << fmt(baseline)
      << "\" font-family=\"sans-serif\" font-size=\"14\">" << esc << "</text>\n";
}

}  // namespace

Box2 curves_box(const std::vector<Curve>& curves, double pad) {
  Box2 b;
  for (const Curve& c : curves)
    for (const CubicSegment& s : c.segments)
      for (int k = 0; k <= 16; ++k) b.extend(s.eval(k / 16.0));
  if (b.empty()) return b;
  const Vec2 d = Vec2::Constant(pad * (b.hi - b.lo).maxCoeff());
  b.lo -= d;
  b.hi += d;
  return b;
}

void write_svg(std::ostream& out, const SvgScene& s, const std::optional<Box2>& zoom) {
  const std::vector<double> quality = picture_qualities(s.mesh);
  const std::vector<char> hidden = hidden_faces(s.mesh);
  const auto edges = unique_edges(s.mesh);
  const Panel whole = make_panel(mesh_box(s.mesh), kMargin + kTitle);
  std::optional<Panel> zoomed;
  if (zoom && !zoom->empty())
    zoomed = make_panel(*zoom, whole.top + whole.height + kMargin + kTitle);
  const double width = 2 * kMargin + std::max(whole.width, zoomed ? zoomed->width : 0.0);
  const double height =
      (zoomed ? zoomed->top + zoomed->height : whole.top + whole.height) + kMargin;

  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fmt(width) << "\" height=\""
      << fmt(height) << "\" viewBox=\"0 0 " << fmt(width) << ' ' << fmt(height) << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  draw_caption(
      out, kMargin, whole.top - 6,
      s.title + "  (shading: quality, red < 0.3 to white >= 0.85; dots: nodes on a curve)");
  draw_panel(out, s, whole, 0, quality, edges, hidden, zoomed ? zoom : std::nullopt);
  if (zoomed) {
    draw_caption(out, kMargin, zoomed->top - 6,
                 "zoom [" + fmt(zoom->lo.x()) + ", " + fmt(zoom->hi.x()) + "] x [" +
                     fmt(zoom->lo.y()) + ", " + fmt(zoom->hi.y()) + "]");
    draw_panel(out, s, *zoomed, 1, quality, edges, hidden, std::nullopt);
  }
  out << "</svg>\n";
}

void write_svg_file(const std::string& path, const SvgScene& scene,
                    const std::optional<Box2>& zoom) {
  std::ofstream out(path);
  if (!out)
    throw std::runtime_error("cannot open " + path + " for writing: " + std::strerror(errno));
  write_svg(out, scene, zoom);
  if (!out) throw std::runtime_error("error writing " + path);
}

}  // namespace ralign::cli
