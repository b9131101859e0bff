#include "chains/reference_chain.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_map>

#include "sweep/prescribed_points.hpp"

namespace ralign {

CurvePlace point_place(const Curve& curve, int c, int p) {
  // The pinned points are the first pins, in curve.pinned's order.
  const auto at = std::find(curve.pinned.begin(), curve.pinned.end(), p);
  if (at != curve.pinned.end())
    return pin_place(curve, c, static_cast<int>(at - curve.pinned.begin()));
  const int S = curve.num_segments();
  if (!curve.closed && p == S) return {c, S - 1, 1.0, -1};
  return {c, p, 0.0, -1};
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The nodes near one curve, in local numbering.
struct Corridor {
  std::vector<int> node;
  std::vector<double> dist, key, cost;
  std::unordered_map<int, int> local;
  int size() const { return static_cast<int>(node.size()); }
  int find(int v) const {
    const auto it = local.find(v);
    return it == local.end() ? -1 : it->second;
  }
};

// The segments whose boxes meet the box of half-width r around x.
void query_around(const SegmentIndex& index, const Vec2& x, double r,
                  std::vector<SegmentRef>& out) {
  Box2 box;
  box.extend(x - Vec2(r, r));
  box.extend(x + Vec2(r, r));
  index.query(box, out);
}

// The closest point to x of each of curve c's segments among `segments`
// (in their order): the point, its distance and its curve key.
struct SegmentPoint {
  Vec2 y;
  double d, key;
};

void segment_points(const std::vector<Curve>& curves, int c, const Vec2& x,
                    const std::vector<SegmentRef>& segments, std::vector<SegmentPoint>& out) {
  out.clear();
  for (const SegmentRef& s : segments) {
    if (s.curve != c) continue;
    const CubicSegment& seg = curves[c].segments[s.segment];
    const double t = seg.closest_t(x);
    const Vec2 y = seg.eval(t);
    out.push_back(
        {y, (y - x).norm(), s.segment + std::min(t, curves[c].closed ? 1.0 - 1e-12 : 1.0)});
  }
}

// The closest of them (the first of equals); nullptr when there is none.
const SegmentPoint* closest(const std::vector<SegmentPoint>& points) {
  const SegmentPoint* best = nullptr;
  for (const SegmentPoint& q : points)
    if (!best || q.d < best->d) best = &q;
  return best;
}

// The distance from x to the nearest of them on the far side of x from
// `near` (its closest point): the other side of the body x lies in.
double far_side_distance(const std::vector<SegmentPoint>& points, const Vec2& x, const Vec2& near) {
  double dist = kInf;
  for (const SegmentPoint& q : points)
    if ((q.y - x).dot(near - x) < 0) dist = std::min(dist, q.d);
  return dist;
}

// What a node at x, d from its closest curve point `near`, costs more for
// lying near the middle of a body (Tuning::Chains::medial_cost): where its
// distances to the two sides tie, its closest point jumps from one side to
// the other, and so would the node. `points`: the segments' closest points
// within (corridor + medial_width) h of x.
double medial_price(const std::vector<SegmentPoint>& points, const Vec2& x, const Vec2& near,
                    double d, double h, const Tuning::Chains& t) {
  if (!(t.medial_cost > 0) || !(d > 1e-9 * h)) return 0;  // on the curve: no side to leave
  const double far = far_side_distance(points, x, near);
  if (!std::isfinite(far) || !(d + far > t.medial_thickness * h)) return 0;
  const double tie = std::max(0.0, 1.0 - (far - d) / (t.medial_width * h));
  return t.medial_cost * tie * tie;
}

Corridor corridor_of(const ReferenceMesh& ref, const std::vector<Curve>& curves,
                     const SegmentIndex& index, int c, const std::vector<char>& usable,
                     const Tuning::Chains& t) {
  const Curve& curve = curves[c];
  // Seeds: the vertices of the triangles the curve passes through, sampled
  // every half element.
  std::vector<int> frontier;
  std::unordered_map<int, int> ring;
  auto seed = [&](int v) {
    if (ring.emplace(v, 0).second) frontier.push_back(v);
  };
  for (const CubicSegment& seg : curve.segments) {
    double s = 0;
    while (true) {
      const Vec2 x = seg.eval(std::min(s, 1.0));
      const int f = ref.locator.locate(ref.mesh, x);
      double h = kInf;
      if (f >= 0)
        for (int v : ref.mesh.triangles[f]) {
          seed(v);
          h = std::min(h, ref.node_size[v]);
        }
      if (s >= 1.0) break;
      const double speed = std::max(seg.d1(std::min(s, 1.0)).norm(), 1e-300);
      s += std::isfinite(h) ? std::max(0.5 * h / speed, 1e-4) : 0.05;
    }
  }
  std::vector<int> all = frontier;
  for (int r = 1; r <= t.rings; ++r) {
    std::vector<int> next;
    for (int v : frontier)
      for (const int* w = ref.topo.neighbours_begin(v); w != ref.topo.neighbours_end(v); ++w)
        if (ring.emplace(*w, r).second) {
          next.push_back(*w);
          all.push_back(*w);
        }
    frontier = std::move(next);
  }
  std::sort(all.begin(), all.end());  // node order: the result does not depend on the walk
  Corridor k;
  std::vector<SegmentRef> scratch;
  std::vector<SegmentPoint> points;
  for (int v : all) {
    if (!usable[v]) continue;
    const double h = ref.node_size[v];
    const Vec2 x = ref.mesh.xy(v);
    // One query for both: the closest point within the corridor (a segment
    // outside its box is farther than the corridor) and, for the medial
    // price, the far side within medial_width more.
    const double reach = (t.corridor + (t.medial_cost > 0 ? t.medial_width : 0.0)) * h;
    query_around(index, x, reach, scratch);
    segment_points(curves, c, x, scratch, points);
    const SegmentPoint* near = closest(points);
    if (!near || near->d > t.corridor * h) continue;
    const double d = near->d;
    const double cost = (d / h) * (d / h) + t.node_cost + medial_price(points, x, near->y, d, h, t);
    k.local[v] = k.size();
    k.node.push_back(v);
    k.dist.push_back(d);
    k.key.push_back(near->key);
    k.cost.push_back(cost);
  }
  return k;
}

// A cut of the curve: a pinned point, or a virtual cut of a closed curve
// without any; the nodes that may take it and what each costs there.
struct Cut {
  double key;
  int point;                    // -1 for a virtual cut
  std::vector<int> candidates;  // corridor-local
  std::vector<double> cost;
};

std::vector<Cut> cuts_of(const ReferenceMesh& ref, const Curve& curve, int c, const Corridor& k,
                         const Tuning& tuning) {
  std::vector<Cut> cuts;
  std::vector<int> points = curve.pinned;
  const bool virtual_cuts = points.empty();
  if (virtual_cuts) points = {0, static_cast<int>(curve.points.size()) / 2};
  for (int q : points) {
    const CurvePlace pl = point_place(curve, c, q);
    Cut cut{curve_key(pl), virtual_cuts ? -1 : q, {}, {}};
    const Vec2 X = curve.points[q];
    const double radius = virtual_cuts ? tuning.chains.corridor + 0.5 : tuning.chains.pin_radius;
    for (int i = 0; i < k.size(); ++i) {
      const double h = ref.node_size[k.node[i]];
      const double d = (ref.mesh.xy(k.node[i]) - X).norm();
      if (d > radius * h) continue;
      cut.candidates.push_back(i);
      cut.cost.push_back(virtual_cuts ? k.cost[i]
                                      : tuning.chains.pin_cost * (d / h) * (d / h) +
                                            tuning.chains.node_cost);
    }
    cuts.push_back(std::move(cut));
  }
  std::sort(cuts.begin(), cuts.end(), [](const Cut& a, const Cut& b) { return a.key < b.key; });
  return cuts;
}

// A section (k0, k1) of the curve: the corridor nodes whose key lies in it
// (keys unwrapped by S on a closed curve's last section), and each node's
// key in it, which a path only ever increases (it follows the curve): the
// nodes that take the section's cuts count as at k0 (from) and k1 (to).
struct Section {
  double k0, k1;
  std::vector<char> member;
  std::vector<double> key;
};

Section section_of(const Corridor& k, double k0, double k1, double S) {
  Section sec{k0, k1, std::vector<char>(k.size(), 0), std::vector<double>(k.size(), k1)};
  for (int i = 0; i < k.size(); ++i) {
    double key = k.key[i];
    if (key <= k0) key += S;
    sec.member[i] = key > k0 && key < k1;
    if (sec.member[i]) sec.key[i] = key;
  }
  return sec;
}

// Multi-source Dijkstra over the corridor graph: from the sources with
// their starting costs, through members, to every node reachable; a node
// that is not a member is reached but not passed through.
void cheapest_paths(const ReferenceMesh& ref, const Corridor& k,
                    const std::vector<std::pair<int, double>>& sources, const Section& sec,
                    bool forward, std::vector<double>& dist, std::vector<int>& pred) {
  const std::vector<char>& member = sec.member;
  dist.assign(k.size(), kInf);
  pred.assign(k.size(), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  std::vector<char> source(k.size(), 0);
  for (const auto& [i, d] : sources)
    if (d < dist[i]) {
      dist[i] = d;
      source[i] = 1;
      queue.push({d, i});
    }
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > dist[i]) continue;
    if (!member[i] && !source[i]) continue;  // reached, not passed through
    const int v = k.node[i];
    const bool from_source = source[i] && pred[i] < 0;
    // Keys along the path go up (forward) or down (backward).
    const double key_i = from_source ? (forward ? sec.k0 : sec.k1) : sec.key[i];
    for (const int* w = ref.topo.neighbours_begin(v); w != ref.topo.neighbours_end(v); ++w) {
      const int j = k.find(*w);
      if (j < 0) continue;
      const double key_j = member[j] ? sec.key[j] : (forward ? sec.k1 : sec.k0);
      if (forward ? !(key_j > key_i) : !(key_j < key_i)) continue;
      const double dj = d + k.cost[j];
      if (dj < dist[j]) {
        dist[j] = dj;
        pred[j] = i;
        queue.push({dj, j});
      }
    }
  }
}

}  // namespace

ReferenceChains reference_chains(const ReferenceMesh& ref, const std::vector<Curve>& curves,
                                 const SegmentIndex& index, const std::vector<char>& movable,
                                 const Tuning& tuning) {
  const Tuning::Chains& t = tuning.chains;
  ReferenceChains out;
  std::vector<char> usable = movable;  // a node is on one curve only
  for (int c = 0; c < static_cast<int>(curves.size()); ++c) {
    const Curve& curve = curves[c];
    const double S = curve.num_segments();
    const Corridor k = corridor_of(ref, curves, index, c, usable, t);
    const std::vector<Cut> cuts = cuts_of(ref, curve, c, k, tuning);
    const int m = static_cast<int>(cuts.size());
    const int sections = curve.closed ? m : m - 1;
    for (const Cut& cut : cuts)
      if (cut.candidates.empty()) {
        out.failure = "curve '" + curve.id + "': no free node near its point at key " +
                      std::to_string(cut.key);
        return out;
      }
    std::vector<Section> members;
    for (int i = 0; i < sections; ++i) {
      const double k0 = cuts[i].key, k1 = i + 1 < m ? cuts[i + 1].key : cuts[0].key + S;
      members.push_back(section_of(k, k0, k1, S));
    }
    // Forward dynamic programming over the cuts, from each first-cut node
    // on a closed curve (its cycle must come back to it).
    std::vector<std::pair<int, double>> starts;  // (node, its cost at the first cut)
    for (size_t a = 0; a < cuts[0].candidates.size(); ++a)
      starts.push_back({cuts[0].candidates[a], cuts[0].cost[a]});
    if (!curve.closed) starts = {{-1, 0.0}};
    double best_total = kInf;
    std::vector<std::vector<int>> best_pred;
    std::vector<std::vector<double>> best_dist;
    std::vector<std::vector<std::pair<int, double>>> best_cuts;  // forward values at each cut
    std::vector<std::pair<int, double>> totals;                  // closed: per first-cut node
    int best_end = -1;
    for (const auto& [start, start_cost] : starts) {
      std::vector<std::pair<int, double>> sources;
      if (start < 0) {
        for (size_t a = 0; a < cuts[0].candidates.size(); ++a)
          sources.push_back({cuts[0].candidates[a], cuts[0].cost[a]});
      } else {
        sources.push_back({start, start_cost});
      }
      std::vector<std::vector<int>> preds(sections);
      std::vector<std::vector<double>> dists(sections);
      std::vector<std::vector<std::pair<int, double>>> at_cuts(m);
      for (int i = 0; i < sections; ++i) {
        at_cuts[i] = sources;
        cheapest_paths(ref, k, sources, members[i], true, dists[i], preds[i]);
        const Cut& next = cuts[(i + 1) % m];
        sources.clear();
        for (size_t b = 0; b < next.candidates.size(); ++b) {
          const int j = next.candidates[b];
          // The cut's own cost instead of the node cost the path counted.
          if (std::isfinite(dists[i][j]))
            sources.push_back({j, dists[i][j] - k.cost[j] + next.cost[b]});
        }
      }
      if (!curve.closed) at_cuts[m - 1] = sources;
      for (const auto& [j, d] : sources) {
        if (curve.closed && j != start) continue;
        const double total = curve.closed ? d - start_cost : d;
        if (curve.closed) totals.push_back({j, total});
        if (total < best_total) {
          best_total = total;
          best_pred = preds;
          best_dist = dists;
          best_cuts = at_cuts;
          best_end = j;
        }
      }
    }
    if (!std::isfinite(best_total)) {
      out.failure = "curve '" + curve.id + "': no chain of free nodes along it";
      return out;
    }
    // Back along the sections from the last cut's node: each section's path
    // from the node at its first cut to the node at its last.
    std::vector<std::vector<int>> paths(sections);
    int j = best_end;
    for (int i = sections - 1; i >= 0; --i) {
      std::vector<int>& path = paths[i];
      path.push_back(j);
      for (int q = best_pred[i][j]; q >= 0; q = best_pred[i][q]) {
        path.push_back(q);
        j = q;
      }
      std::reverse(path.begin(), path.end());
    }
    CurveChain chain;
    chain.curve = c;
    for (int i = 0; i < sections; ++i) {
      const std::vector<int>& path = paths[i];
      const bool last = !curve.closed && i == sections - 1;
      for (size_t q = 0; q + (last ? 0 : 1) < path.size(); ++q) {
        ChainLink link{k.node[path[q]], k.key[path[q]], -1};
        const Cut* cut = q == 0 ? &cuts[i] : (q + 1 == path.size() ? &cuts[i + 1] : nullptr);
        if (cut && cut->point >= 0) {
          link.point = cut->point;
          link.key = cut->key;
        }
        chain.links.push_back(link);
      }
    }
    order_keys(chain.links, curve.closed, S);
    for (const ChainLink& l : chain.links) usable[l.node] = 0;
    // Margins: backward over the sections, from the last cut (a closed
    // curve: from its first cut's node, counted once), the cheapest rest of
    // a chain from each node; through a node = forward + backward - its cost.
    std::vector<std::pair<int, double>> sources;
    if (curve.closed) {
      sources.push_back({best_end, 0.0});
    } else {
      const Cut& last = cuts[m - 1];
      for (size_t b = 0; b < last.candidates.size(); ++b)
        sources.push_back({last.candidates[b], last.cost[b]});
    }
    // A node that may take a pinned point but does not: near when a chain
    // through it there costs little more (it is drawn to the point).
    const std::vector<int> chosen = [&] {
      std::vector<int> at(m, -1);
      for (const ChainLink& l : chain.links)
        for (int i = 0; i < m; ++i)
          if (cuts[i].point >= 0 && l.point == cuts[i].point) at[i] = l.node;
      return at;
    }();
    auto near_pin = [&](int i, int q, double margin) {
      if (cuts[i].point < 0 || k.node[q] == chosen[i] || !(margin < t.watch)) return;
      out.near.push_back({k.node[q], c, cuts[i].key, std::max(margin, 0.0), cuts[i].point});
    };
    // Backward values at cut i (with the cut's cost): forward + backward -
    // the cut's cost is a whole chain's.
    auto watch_cut = [&](int i, const std::vector<std::pair<int, double>>& backward) {
      const bool whole = !curve.closed && i == m - 1;
      for (const auto& [q, b] : backward) {
        double f = whole ? 0.0 : kInf;
        if (!whole)
          for (const auto& [qf, fv] : best_cuts[i])
            if (qf == q) f = fv;
        const size_t a = std::find(cuts[i].candidates.begin(), cuts[i].candidates.end(), q) -
                         cuts[i].candidates.begin();
        const double own = whole ? 0.0 : cuts[i].cost[a];
        if (std::isfinite(f)) near_pin(i, q, f + b - own - best_total);
      }
    };
    std::vector<double> back;
    std::vector<int> unused;
    for (int i = sections - 1; i >= 0; --i) {
      // Dijkstra adds the node reached's cost: a source's own is already in.
      cheapest_paths(ref, k, sources, members[i], false, back, unused);
      for (int q = 0; q < k.size(); ++q) {
        if (!members[i].member[q] || !usable[k.node[q]]) continue;
        if (!std::isfinite(back[q]) || !std::isfinite(best_dist[i][q])) continue;
        const double margin = best_dist[i][q] + back[q] - k.cost[q] - best_total;
        if (margin < t.watch)
          out.near.push_back({k.node[q], c, k.key[q], std::max(margin, 0.0), -1});
      }
      const Cut& cut = cuts[i];
      sources.clear();
      for (size_t a = 0; a < cut.candidates.size(); ++a) {
        const int q = cut.candidates[a];
        if (std::isfinite(back[q])) sources.push_back({q, back[q] - k.cost[q] + cut.cost[a]});
      }
      if (i > 0 || !curve.closed) watch_cut(i, sources);
    }
    if (curve.closed)
      for (const auto& [q, total] : totals) near_pin(0, q, total - best_total);
    else
      watch_cut(m - 1, best_cuts[m - 1]);  // the last cut's forward values are whole chains
    out.chains.push_back(std::move(chain));
  }
  return out;
}

void order_keys(std::vector<ChainLink>& links, bool closed, double S) {
  const int m = static_cast<int>(links.size());
  if (m < 2) return;
  std::vector<double> k(m);  // unwrapped along the chain
  double shift = 0;
  k[0] = links[0].key;
  for (int i = 1; i < m; ++i) {
    double key = links[i].key + shift;
    if (closed && key < k[i - 1] - 0.5 * S) {  // wrapped past the end
      shift += S;
      key += S;
    }
    k[i] = key;
  }
  std::vector<int> anchors;  // pinned links keep their keys
  for (int i = 0; i < m; ++i)
    if (links[i].point >= 0) anchors.push_back(i);
  if (anchors.empty()) anchors.push_back(0);
  // Between two anchors the links' keys go up by at least a quarter of
  // their mean spacing, as near their own as that allows.
  const int runs = closed ? static_cast<int>(anchors.size()) : static_cast<int>(anchors.size()) - 1;
  for (int r = 0; r < runs; ++r) {
    const int from = anchors[r];
    const bool wraps = r + 1 == static_cast<int>(anchors.size());
    const int to = wraps ? anchors[0] + m : anchors[r + 1];
    const double a = k[from], b = wraps ? k[anchors[0]] + S : k[to];
    const int n = to - from - 1;
    if (n <= 0 || !(b > a)) continue;
    const double gap = 0.25 * (b - a) / (n + 1);
    auto key_at = [&](int j) -> double& { return k[j % m]; };
    // On the closing run of a closed curve, links past the end are one lap on.
    std::vector<double> run(n);
    for (int j = 0; j < n; ++j) {
      double key = key_at(from + 1 + j);
      while (closed && key < a - 0.5 * S) key += S;
      run[j] = key;
    }
    double prev = a;
    for (double& x : run) prev = x = std::max(x, prev + gap);
    double next = b;
    for (int j = n - 1; j >= 0; --j) next = run[j] = std::min(run[j], next - gap);
    for (int j = 0; j < n; ++j) key_at(from + 1 + j) = run[j];
  }
  for (int i = 0; i < m; ++i) {
    double key = k[i];
    if (closed) key = std::fmod(std::fmod(key, S) + S, S);
    links[i].key = key;
  }
}

}  // namespace ralign
