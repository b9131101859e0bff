#include "state_codec.hpp"

#include <cstdint>
#include <cstring>
#include <type_traits>

namespace ralign::server {

namespace {

// Version of the formats below; a record of another version is refused.
// 2: curve pins and wall runs, min_quality; 3: smoothing, target, chain
// (only the options differ: version 2 records are read, their options
// with the default smoothing, target and chain); 4: relax_reference (version
// 3 options read without it, false).
constexpr std::uint32_t kFormatVersion = 4;
constexpr std::uint32_t kOldestReadable = 2;

// Types stored as their bytes in one block: numbers, and fixed arrays of
// numbers without padding.
template <class T>
constexpr bool kBlock = std::is_arithmetic_v<T> || std::is_same_v<T, Vec2> ||
                        std::is_same_v<T, Vec3> || std::is_same_v<T, Triangle>;
static_assert(sizeof(Vec2) == 2 * sizeof(double) && sizeof(Vec3) == 3 * sizeof(double) &&
                  sizeof(Triangle) == 3 * sizeof(int),
              "Vec2, Vec3 and Triangle must be plain arrays of numbers");

class Writer {
 public:
  explicit Writer(std::string_view tag) {
    put(std::string(tag));
    put(kFormatVersion);
  }
  std::string take() { return std::move(out_); }

  template <class T>
  std::enable_if_t<kBlock<T>> put(const T& v) {
    bytes(&v, sizeof v);
  }
  void put(bool v) { put(static_cast<std::uint8_t>(v)); }
  void put(NodeRole r) { put(static_cast<std::uint8_t>(r)); }
  void put(Smoothing v) { put(static_cast<std::uint8_t>(v)); }
  void put(Target v) { put(static_cast<std::uint8_t>(v)); }
  void put(Chain v) { put(static_cast<std::uint8_t>(v)); }
  void put(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    bytes(s.data(), s.size());
  }
  template <class T, std::size_t N>
  std::enable_if_t<!kBlock<std::array<T, N>>> put(const std::array<T, N>& a) {
    for (const T& v : a) put(v);
  }
  template <class T>
  void put(const std::vector<T>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    if constexpr (kBlock<T>) {
      bytes(v.data(), v.size() * sizeof(T));
    } else {
      for (const T& e : v) put(e);
    }
  }
  template <class A, class B>
  void put(const std::pair<A, B>& p) {
    put(p.first);
    put(p.second);
  }
  void put(const CurvePlace& p) {
    const auto& [curve, segment, t, pin] = p;
    put(curve), put(segment), put(t), put(pin);
  }
  void put(const CurvePin& p) {
    const auto& [point, segment, t, x, boundary_loop, boundary_s] = p;
    put(point), put(segment), put(t), put(x), put(boundary_loop), put(boundary_s);
  }
  void put(const CubicSegment& s) {
    const auto& [a, b, c, d] = s;
    put(a), put(b), put(c), put(d);
  }
  void put(const Curve& c) {
    const auto& [id, closed, points, segments, arc_start, corners, prescribed, pinned, pins,
                 wall_runs] = c;
    put(id), put(closed), put(points), put(segments), put(arc_start), put(corners), put(prescribed),
        put(pinned), put(pins), put(wall_runs);
  }
  void put(const QualitySummary& q) {
    const auto& [count, inverted, min, mean, max, histogram] = q;
    put(count), put(inverted), put(min), put(mean), put(max), put(histogram);
  }

 private:
  void bytes(const void* p, std::size_t n) { out_.append(static_cast<const char*>(p), n); }
  std::string out_;
};

class Reader {
 public:
  Reader(std::string_view bytes, std::string_view tag) : in_(bytes), tag_(tag) {
    std::string got;
    get(got);
    if (got != tag) fail("not a " + std::string(tag) + " record");
    get(version_);
    if (version_ < kOldestReadable || version_ > kFormatVersion) {
      fail("format version " + std::to_string(version_) + ", this server reads versions " +
           std::to_string(kOldestReadable) + " to " + std::to_string(kFormatVersion));
    }
  }
  std::uint32_t version() const { return version_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw CodecError("stored " + std::string(tag_) + ": " + what);
  }
  void done() const {
    if (at_ != in_.size()) fail(std::to_string(in_.size() - at_) + " bytes left over");
  }

  template <class T>
  std::enable_if_t<kBlock<T>> get(T& v) {
    bytes(&v, sizeof v);
  }
  void get(bool& v) {
    std::uint8_t b = 0;
    get(b);
    if (b > 1) fail("a flag is " + std::to_string(b));
    v = b;
  }
  void get(NodeRole& r) {
    std::uint8_t b = 0;
    get(b);
    if (b > static_cast<std::uint8_t>(NodeRole::OnWall)) fail("node role " + std::to_string(b));
    r = static_cast<NodeRole>(b);
  }
  void get(Smoothing& v) { v = option(Smoothing::Global, "smoothing"); }
  void get(Target& v) { v = option(Target::Reference, "target"); }
  void get(Chain& v) { v = option(Chain::Reference, "chain"); }
  void get(std::string& s) {
    s.resize(count(1));
    bytes(s.data(), s.size());
  }
  template <class T, std::size_t N>
  std::enable_if_t<!kBlock<std::array<T, N>>> get(std::array<T, N>& a) {
    for (T& v : a) get(v);
  }
  template <class T>
  void get(std::vector<T>& v) {
    v.resize(count(kBlock<T> ? sizeof(T) : 1));
    if constexpr (kBlock<T>) {
      bytes(v.data(), v.size() * sizeof(T));
    } else {
      for (T& e : v) get(e);
    }
  }
  template <class A, class B>
  void get(std::pair<A, B>& p) {
    get(p.first);
    get(p.second);
  }
  void get(CurvePlace& p) {
    auto& [curve, segment, t, pin] = p;
    get(curve), get(segment), get(t), get(pin);
  }
  void get(CurvePin& p) {
    auto& [point, segment, t, x, boundary_loop, boundary_s] = p;
    get(point), get(segment), get(t), get(x), get(boundary_loop), get(boundary_s);
  }
  void get(CubicSegment& s) {
    auto& [a, b, c, d] = s;
    get(a), get(b), get(c), get(d);
  }
  void get(Curve& c) {
    auto& [id, closed, points, segments, arc_start, corners, prescribed, pinned, pins, wall_runs] =
        c;
    get(id), get(closed), get(points), get(segments), get(arc_start), get(corners), get(prescribed),
        get(pinned), get(pins), get(wall_runs);
  }
  void get(QualitySummary& q) {
    auto& [count, inverted, min, mean, max, histogram] = q;
    get(count), get(inverted), get(min), get(mean), get(max), get(histogram);
  }

 private:
  // An element count, checked against the bytes left (each element takes
  // at least `min_size` bytes), so a damaged count cannot ask for a huge
  // allocation.
  std::size_t count(std::size_t min_size) {
    std::uint64_t n = 0;
    get(n);
    if (n > (in_.size() - at_) / min_size) {
      fail("a count of " + std::to_string(n) + " at byte " + std::to_string(at_) +
           " runs past the end");
    }
    return static_cast<std::size_t>(n);
  }
  // An option's enum, stored as a byte: refused past its last value.
  template <class E>
  E option(E last, const char* name) {
    std::uint8_t b = 0;
    get(b);
    if (b > static_cast<std::uint8_t>(last)) fail(std::string(name) + " " + std::to_string(b));
    return static_cast<E>(b);
  }
  void bytes(void* p, std::size_t n) {
    if (n > in_.size() - at_) fail("truncated at byte " + std::to_string(at_));
    if (n) std::memcpy(p, in_.data() + at_, n);
    at_ += n;
  }

  std::string_view in_;
  std::string_view tag_;
  std::size_t at_ = 0;
  std::uint32_t version_ = 0;
};

constexpr std::string_view kStateTag = "ralign.AlignmentState";
constexpr std::string_view kMeshTag = "ralign.Mesh";
constexpr std::string_view kOptionsTag = "ralign.AlignOptions";
constexpr std::string_view kChangeTag = "ralign.AlignmentStateChange";

}  // namespace

std::string encode_state(const AlignmentState& s) {
  Writer w(kStateTag);
  const auto& [positions, role, place, extra_places, curves, aligned, quality, has_quality,
               triangle_quality] = s;
  w.put(positions), w.put(role), w.put(place), w.put(extra_places), w.put(curves), w.put(aligned),
      w.put(quality), w.put(has_quality), w.put(triangle_quality);
  return w.take();
}

AlignmentState decode_state(std::string_view bytes) {
  Reader r(bytes, kStateTag);
  AlignmentState s;
  auto& [positions, role, place, extra_places, curves, aligned, quality, has_quality,
         triangle_quality] = s;
  r.get(positions), r.get(role), r.get(place), r.get(extra_places), r.get(curves), r.get(aligned),
      r.get(quality), r.get(has_quality), r.get(triangle_quality);
  r.done();
  if (role.size() != positions.size() || place.size() != positions.size()) {
    throw CodecError("stored " + std::string(kStateTag) + ": " + std::to_string(positions.size()) +
                     " positions but " + std::to_string(role.size()) + " roles and " +
                     std::to_string(place.size()) + " places");
  }
  return s;
}

bool can_encode_change(const StateChange& change, std::size_t num_nodes,
                       std::size_t num_triangles) {
  return !change.whole_quality && num_nodes <= static_cast<std::size_t>(INT32_MAX) &&
         num_triangles <= static_cast<std::size_t>(INT32_MAX);
}

std::string encode_state_change(const StateChange& c, std::size_t num_nodes,
                                std::size_t num_triangles) {
  const auto& [nodes, at, roles, places, triangles, qualities, whole_quality, extra_places, curves,
               aligned, quality, has_quality] = c;
  (void)whole_quality;  // can_encode_change: never set here
  std::vector<std::int32_t> node_ids(nodes.begin(), nodes.end()),
      triangle_ids(triangles.begin(), triangles.end());
  Writer w(kChangeTag);
  w.put(static_cast<std::uint64_t>(num_nodes));
  w.put(static_cast<std::uint64_t>(num_triangles));
  w.put(node_ids), w.put(at), w.put(roles), w.put(places), w.put(triangle_ids), w.put(qualities);
  w.put(extra_places), w.put(curves), w.put(aligned), w.put(quality), w.put(has_quality);
  return w.take();
}

void apply_state_change(AlignmentState& s, std::string_view bytes) {
  Reader r(bytes, kChangeTag);
  auto& [positions, role, place, extra_places, curves, aligned, quality, has_quality,
         triangle_quality] = s;
  std::uint64_t num_nodes = 0, num_triangles = 0;
  r.get(num_nodes), r.get(num_triangles);
  if (num_nodes != positions.size() || num_triangles != triangle_quality.size()) {
    r.fail("a change for " + std::to_string(num_nodes) + " nodes and " +
           std::to_string(num_triangles) + " triangle qualities, over a state of " +
           std::to_string(positions.size()) + " and " + std::to_string(triangle_quality.size()));
  }
  std::vector<std::int32_t> nodes, triangles;
  std::vector<Vec3> at;
  std::vector<NodeRole> roles;
  std::vector<CurvePlace> places;
  std::vector<double> qualities;
  r.get(nodes), r.get(at), r.get(roles), r.get(places), r.get(triangles), r.get(qualities);
  // Everything is read and checked before the state is touched: a damaged
  // change leaves it as it was.
  AlignmentState tail;
  r.get(tail.extra_places), r.get(tail.curves), r.get(tail.aligned), r.get(tail.quality),
      r.get(tail.has_quality);
  r.done();
  if (at.size() != nodes.size() || roles.size() != nodes.size() || places.size() != nodes.size() ||
      qualities.size() != triangles.size()) {
    r.fail("lists of " + std::to_string(nodes.size()) + " nodes, " + std::to_string(at.size()) +
           " positions, " + std::to_string(roles.size()) + " roles, " +
           std::to_string(places.size()) + " places, " + std::to_string(triangles.size()) +
           " triangles and " + std::to_string(qualities.size()) + " qualities");
  }
  for (const std::int32_t v : nodes)
    if (v < 0 || static_cast<std::uint64_t>(v) >= num_nodes) r.fail("node " + std::to_string(v));
  for (const std::int32_t t : triangles)
    if (t < 0 || static_cast<std::uint64_t>(t) >= num_triangles)
      r.fail("triangle " + std::to_string(t));
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    positions[nodes[k]] = at[k];
    role[nodes[k]] = roles[k];
    place[nodes[k]] = places[k];
  }
  for (std::size_t k = 0; k < triangles.size(); ++k) triangle_quality[triangles[k]] = qualities[k];
  extra_places = std::move(tail.extra_places);
  curves = std::move(tail.curves);
  aligned = tail.aligned;
  quality = tail.quality;
  has_quality = tail.has_quality;
}

std::string encode_mesh(const Mesh& m) {
  Writer w(kMeshTag);
  const auto& [nodes, triangles] = m;
  w.put(nodes), w.put(triangles);
  return w.take();
}

Mesh decode_mesh(std::string_view bytes) {
  Reader r(bytes, kMeshTag);
  Mesh m;
  auto& [nodes, triangles] = m;
  r.get(nodes), r.get(triangles);
  r.done();
  return m;
}

std::string encode_options(const AlignOptions& o) {
  Writer w(kOptionsTag);
  // The tuning is not set through the protocol: a session always has the defaults.
  const auto& [n, epsilon, max_iterations, slide_boundary, feature_angle, tolerance,
               surface_tolerance, smoothing, target, chain, relax_reference, min_quality, tuning] =
      o;
  (void)tuning;
  w.put(n), w.put(epsilon), w.put(max_iterations), w.put(slide_boundary), w.put(feature_angle),
      w.put(tolerance), w.put(surface_tolerance), w.put(min_quality);
  w.put(smoothing), w.put(target), w.put(chain), w.put(relax_reference);
  return w.take();
}

AlignOptions decode_options(std::string_view bytes) {
  Reader r(bytes, kOptionsTag);
  AlignOptions o;
  auto& [n, epsilon, max_iterations, slide_boundary, feature_angle, tolerance, surface_tolerance,
         smoothing, target, chain, relax_reference, min_quality, tuning] = o;
  (void)tuning;
  r.get(n), r.get(epsilon), r.get(max_iterations), r.get(slide_boundary), r.get(feature_angle),
      r.get(tolerance), r.get(surface_tolerance), r.get(min_quality);
  if (r.version() >= 3) r.get(smoothing), r.get(target), r.get(chain);
  if (r.version() >= 4) r.get(relax_reference);
  r.done();
  return o;
}

}  // namespace ralign::server
