// Outlines with holes -> one simple polygon per outer contour -> ear clipping.
//
// A hole is joined to its outer contour by a bridge, two coincident edges from the hole's
// rightmost vertex M to a vertex V of the outer polygon that M can see (D. Eberly,
// "Triangulation by Ear Clipping", 2002): cast a ray from M towards +x, take the nearest edge
// it hits; V is that edge's right end unless other vertices lie in the triangle between M, the
// hit point and that end, in which case the one at the smallest angle to the ray is seen.
// Holes are bridged right to left, so each later bridge sees the polygon with the earlier holes
// already part of it. The ear clipper accepts the duplicated bridge vertices (touching corners).
#include "scene/outline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

#include "scene/geometry.h"

namespace scene {

double signedArea2(const Contour& c) {
  double sum = 0.0;
  for (size_t i = 0, n = c.size(); i < n; ++i) {
    const glm::dvec2 a(c[i]), b(c[(i + 1) % n]);
    sum += a.x * b.y - a.y * b.x;
  }
  return sum;
}

namespace {

double cross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Even-odd crossing test of p against contour c.
bool inside(const Contour& c, glm::vec2 p) {
  bool in = false;
  for (size_t i = 0, j = c.size() - 1; i < c.size(); j = i++) {
    const glm::vec2 a = c[i], b = c[j];
    if ((a.y > p.y) != (b.y > p.y) &&
        p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
      in = !in;
  }
  return in;
}

// Whether `inner` lies inside `outer`: most of its vertices (up to five, spread along it) are.
// One vertex alone can sit on the other contour's edge where glyph contours touch.
bool contains(const Contour& outer, const Contour& inner) {
  const size_t samples = std::min<size_t>(5, inner.size());
  size_t votes = 0;
  for (size_t k = 0; k < samples; ++k)
    votes += inside(outer, inner[k * inner.size() / samples]);
  return 2 * votes > samples;
}

// A vertex of the polygon being built, with the index of the point it copies.
struct PolyVertex {
  glm::vec2 p;
  uint32_t point;
};

// Whether m lies in the interior wedge at corner i of the counter-clockwise polygon.
bool inWedge(const std::vector<PolyVertex>& poly, size_t i, glm::vec2 m) {
  const size_t n = poly.size();
  const glm::dvec2 a(poly[(i + n - 1) % n].p), v(poly[i].p), c(poly[(i + 1) % n].p), q(m);
  const bool leftOfIn = cross(a, v, q) > 0, leftOfOut = cross(v, c, q) > 0;
  return cross(a, v, c) >= 0 ? leftOfIn && leftOfOut : leftOfIn || leftOfOut;
}

// The index in poly of the vertex the hole's vertex m is bridged to; npos if the ray finds no
// edge (the hole is not inside after all).
size_t bridgeTarget(const std::vector<PolyVertex>& poly, glm::vec2 m) {
  constexpr size_t npos = std::numeric_limits<size_t>::max();
  const size_t n = poly.size();
  double bestX = std::numeric_limits<double>::max();
  size_t edge = npos;
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec2 a(poly[i].p), b(poly[(i + 1) % n].p);
    if ((a.y > m.y) == (b.y > m.y)) continue;
    const double x = a.x + (m.y - a.y) * (b.x - a.x) / (b.y - a.y);
    if (x >= m.x && x < bestX) bestX = x, edge = i;
  }
  if (edge == npos) return npos;
  size_t target = poly[edge].p.x > poly[(edge + 1) % n].p.x ? edge : (edge + 1) % n;
  const glm::dvec2 M(m), I(bestX, m.y), P(poly[target].p);
  if (P != I) {
    // Vertices inside the triangle M, I, P could hide P; the one at the smallest angle to the
    // ray (then the nearest) is visible.
    const double orientation = cross(M, I, P);
    double bestAngle = std::atan2(std::abs(P.y - M.y), P.x - M.x), bestDistance = glm::distance(M, P);
    for (size_t i = 0; i < n; ++i) {
      const glm::dvec2 r(poly[i].p);
      if (r == P) continue;
      const double s1 = cross(M, I, r), s2 = cross(I, P, r), s3 = cross(P, M, r);
      const bool in = orientation > 0 ? s1 >= 0 && s2 >= 0 && s3 >= 0
                                       : s1 <= 0 && s2 <= 0 && s3 <= 0;
      if (!in || r == M) continue;
      const double angle = std::atan2(std::abs(r.y - M.y), r.x - M.x), d = glm::distance(M, r);
      if (angle < bestAngle || (angle == bestAngle && d < bestDistance))
        bestAngle = angle, bestDistance = d, target = i;
    }
  }
  // An earlier bridge duplicated some vertices: take the copy whose corner opens towards m.
  for (size_t i = 0; i < n; ++i)
    if (poly[i].p == poly[target].p && inWedge(poly, i, m)) return i;
  return target;
}

}  // namespace

OutlineMesh triangulateOutline(const std::vector<Contour>& input, uint64_t* budget) {
  OutlineMesh out;
  // Clean contours: no repeated consecutive points, no closing copy of the first, some area.
  std::vector<Contour> contours;
  std::vector<double> area;
  for (const Contour& raw : input) {
    Contour c;
    for (const glm::vec2& p : raw)
      if (std::isfinite(p.x) && std::isfinite(p.y) && (c.empty() || c.back() != p)) c.push_back(p);
    while (c.size() > 1 && c.back() == c.front()) c.pop_back();
    if (c.size() < 3) continue;
    const double a = signedArea2(c);
    if (!(std::abs(a) > 0.0)) continue;
    contours.push_back(std::move(c));
    area.push_back(a);
  }
  const size_t n = contours.size();
  if (n == 0) return out;

  // Nesting: depth (how many contours hold this one) and parent (the smallest of them).
  std::vector<uint32_t> depth(n, 0);
  std::vector<size_t> parent(n, n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      if (i == j || std::abs(area[j]) <= std::abs(area[i]) || !contains(contours[j], contours[i]))
        continue;
      ++depth[i];
      if (parent[i] == n || std::abs(area[j]) < std::abs(area[parent[i]])) parent[i] = j;
    }
  // Fonts fill by the nonzero winding rule: the winding number just inside a contour is its
  // parent's plus its own direction. A contour with filled inside and empty outside bounds an
  // outer region, the reverse a hole (of the nearest outer around it); one with the same
  // fill on both sides (drawn twice over, say) changes nothing and is skipped.
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t(0));
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return depth[a] < depth[b]; });
  enum class Role { Skip, Outer, Hole };
  std::vector<int> winding(n, 0);
  std::vector<Role> role(n, Role::Skip);
  std::vector<size_t> owner(n, n);  // the outer contour a hole is cut from
  for (size_t i : order) {
    const int outside = parent[i] == n ? 0 : winding[parent[i]];
    winding[i] = outside + (area[i] > 0 ? 1 : -1);
    if (winding[i] != 0 && outside == 0) role[i] = Role::Outer;
    if (winding[i] == 0 && outside != 0) {
      size_t o = parent[i];
      while (o != n && role[o] != Role::Outer) o = parent[o];
      if (o != n) role[i] = Role::Hole, owner[i] = o;
    }
  }

  // Points: every contour's, in order; outer contours counter-clockwise, holes clockwise.
  std::vector<uint32_t> first(n);
  for (size_t i = 0; i < n; ++i) {
    if ((area[i] > 0) == (role[i] == Role::Hole)) std::reverse(contours[i].begin(), contours[i].end());
    first[i] = uint32_t(out.points.size());
    out.points.insert(out.points.end(), contours[i].begin(), contours[i].end());
  }
  out.min = out.max = out.points.front();
  for (const glm::vec2& p : out.points) out.min = glm::min(out.min, p), out.max = glm::max(out.max, p);

  for (size_t o = 0; o < n; ++o) {
    if (role[o] != Role::Outer) continue;
    std::vector<PolyVertex> poly;
    for (uint32_t k = 0; k < contours[o].size(); ++k) poly.push_back({contours[o][k], first[o] + k});
    // Its holes, rightmost first: (max x, contour, index of that vertex).
    std::vector<std::tuple<float, size_t, size_t>> holes;
    for (size_t h = 0; h < n; ++h) {
      if (role[h] != Role::Hole || owner[h] != o) continue;
      size_t right = 0;
      for (size_t k = 1; k < contours[h].size(); ++k)
        if (contours[h][k].x > contours[h][right].x) right = k;
      holes.emplace_back(contours[h][right].x, h, right);
    }
    std::sort(holes.begin(), holes.end(), [](const auto& a, const auto& b) { return std::get<0>(a) > std::get<0>(b); });
    for (const auto& [x, h, right] : holes) {
      const Contour& hole = contours[h];
      const size_t target = bridgeTarget(poly, hole[right]);
      if (target == std::numeric_limits<size_t>::max()) continue;
      std::vector<PolyVertex> merged(poly.begin(), poly.begin() + target + 1);
      for (size_t k = 0; k <= hole.size(); ++k) {
        const size_t at = (right + k) % hole.size();
        merged.push_back({hole[at], first[h] + uint32_t(at)});
      }
      merged.insert(merged.end(), poly.begin() + target, poly.end());
      poly = std::move(merged);
    }
    std::vector<glm::vec3> points;
    for (const PolyVertex& c : poly) points.emplace_back(c.p, 0.0f);
    for (uint32_t k : triangulatePolygon(points, budget)) out.indices.push_back(poly[k].point);
  }
  return out;
}

}  // namespace scene
