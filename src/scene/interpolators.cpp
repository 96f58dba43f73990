#include "scene/interpolators.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/gtc/quaternion.hpp>
#include <string_view>
#include <unordered_map>

namespace scene {
namespace {

template <class T>
T lerp(const T& a, const T& b, float t) {
  return a + (b - a) * t;
}

float magnitude(float v) { return std::abs(v); }
template <int N>
float magnitude(const glm::vec<N, float>& v) {
  return glm::length(v);
}


// Hermite tangents of 19.2.4, scaled for non-uniform keys: T0[i] leaves key i, T1[i] arrives
// at it. This is the spec's form, as X_ITE and X3DOM implement it: T0 takes the factor F+ of
// the interval before the key and T1 the F- of the interval after it.
template <class T>
struct Tangents {
  std::vector<T> t0, t1;
};

template <class T>
Tangents<T> splineTangents(const x3d::SplineInterpolator<T>& node, size_t n) {
  const std::vector<float>& key = node.key;
  const std::vector<T>& v = node.keyValue;
  // X3D: closed is ignored unless the curve really closes.
  const bool closed = node.closed && n > 2 && v[0] == v[n - 1];
  std::vector<T> tangent(n, T{});
  const bool allVelocities = node.keyVelocity.size() >= n;
  const bool endVelocities = !allVelocities && node.keyVelocity.size() == 2;
  for (size_t i = 1; i + 1 < n; ++i) tangent[i] = (v[i + 1] - v[i - 1]) * 0.5f;
  if (closed) tangent[0] = tangent[n - 1] = (v[1] - v[n - 2]) * 0.5f;
  if (allVelocities) {
    for (size_t i = 0; i < n; ++i) tangent[i] = node.keyVelocity[i];
  } else if (endVelocities) {
    tangent[0] = node.keyVelocity[0];
    tangent[n - 1] = node.keyVelocity[1];
  }
  if (node.normalizeVelocity && (allVelocities || endVelocities)) {
    // Every given velocity gets the length of the whole polyline (Dtot).
    float total = 0.0f;
    for (size_t i = 0; i + 1 < n; ++i) total += magnitude(v[i] - v[i + 1]);
    for (size_t i = 0; i < n; ++i) {
      bool given = allVelocities || i == 0 || i == n - 1;
      if (float m = magnitude(tangent[i]); given && m > 0.0f) tangent[i] = tangent[i] * (total / m);
    }
  }
  std::vector<float> fPlus(n, 1.0f), fMinus(n, 1.0f);
  for (size_t i = 1; i + 1 < n; ++i) {
    float d = key[i + 1] - key[i - 1];
    if (d <= 0.0f) continue;
    fMinus[i] = 2.0f * (key[i + 1] - key[i]) / d;
    fPlus[i] = 2.0f * (key[i] - key[i - 1]) / d;
  }
  if (closed) {
    float d = key[1] - key[0] + key[n - 1] - key[n - 2];
    if (d > 0.0f) {
      fMinus[0] = fMinus[n - 1] = 2.0f * (key[1] - key[0]) / d;
      fPlus[0] = fPlus[n - 1] = 2.0f * (key[n - 1] - key[n - 2]) / d;
    }
  }
  Tangents<T> out;
  for (size_t i = 0; i < n; ++i) {
    out.t0.push_back(tangent[i] * fPlus[i]);
    out.t1.push_back(tangent[i] * fMinus[i]);
  }
  return out;
}

template <class T>
T spline(const x3d::SplineInterpolator<T>& node, float f) {
  const size_t n = std::min(node.key.size(), node.keyValue.size());
  if (n == 0) return T{};
  KeySpan span = findSpan(node.key, n, f);
  if (span.i0 == span.i1) return node.keyValue[span.i0];
  Tangents<T> tangents = splineTangents(node, n);
  const float s = span.w, s2 = s * s, s3 = s2 * s;
  return node.keyValue[span.i0] * (2 * s3 - 3 * s2 + 1) + node.keyValue[span.i1] * (-2 * s3 + 3 * s2) +
         tangents.t0[span.i0] * (s3 - 2 * s2 + s) + tangents.t1[span.i1] * (s3 - s2);
}

template <class I, class F>
void keyed(x3d::Node& node, F mix) {
  auto& n = static_cast<I&>(node);
  const size_t count = std::min(n.key.size(), n.keyValue.size());
  if (count == 0) return;
  KeySpan span = findSpan(n.key, count, n.set_fraction);
  n.value_changed = span.i0 == span.i1 ? n.keyValue[span.i0]
                                       : mix(n.keyValue[span.i0], n.keyValue[span.i1], span.w);
}

// keyValue holds one array per key; value_changed is one array, mixed element by element.
template <class I, class F>
void arrays(x3d::Node& node, F mix) {
  auto& n = static_cast<I&>(node);
  if (n.key.empty() || n.keyValue.size() < n.key.size()) return;
  const size_t stride = n.keyValue.size() / n.key.size();
  KeySpan span = findSpan(n.key, n.key.size(), n.set_fraction);
  n.value_changed.resize(stride);
  for (size_t j = 0; j < stride; ++j) {
    const auto& a = n.keyValue[span.i0 * stride + j];
    const auto& b = n.keyValue[span.i1 * stride + j];
    n.value_changed[j] = span.i0 == span.i1 ? a : mix(a, b, span.w);
  }
}

template <class I>
void splined(x3d::Node& node) {
  auto& n = static_cast<I&>(node);
  if (!n.key.empty() && !n.keyValue.empty()) n.value_changed = spline(n, n.set_fraction);
}

using Evaluate = std::function<void(x3d::Node&)>;

const std::unordered_map<std::string_view, Evaluate>& evaluators() {
  static const std::unordered_map<std::string_view, Evaluate> table = {
      {"ScalarInterpolator", [](x3d::Node& n) { keyed<x3d::ScalarInterpolator>(n, lerp<float>); }},
      {"PositionInterpolator",
       [](x3d::Node& n) { keyed<x3d::PositionInterpolator>(n, lerp<glm::vec3>); }},
      {"PositionInterpolator2D",
       [](x3d::Node& n) { keyed<x3d::PositionInterpolator2D>(n, lerp<glm::vec2>); }},
      {"ColorInterpolator", [](x3d::Node& n) { keyed<x3d::ColorInterpolator>(n, lerpColorHsv); }},
      {"OrientationInterpolator",
       [](x3d::Node& n) { keyed<x3d::OrientationInterpolator>(n, slerpRotation); }},
      {"CoordinateInterpolator",
       [](x3d::Node& n) { arrays<x3d::CoordinateInterpolator>(n, lerp<glm::vec3>); }},
      {"CoordinateInterpolator2D",
       [](x3d::Node& n) { arrays<x3d::CoordinateInterpolator2D>(n, lerp<glm::vec2>); }},
      {"NormalInterpolator", [](x3d::Node& n) { arrays<x3d::NormalInterpolator>(n, slerpNormal); }},
      {"SplinePositionInterpolator", splined<x3d::SplinePositionInterpolator>},
      {"SplinePositionInterpolator2D", splined<x3d::SplinePositionInterpolator2D>},
      {"SplineScalarInterpolator", splined<x3d::SplineScalarInterpolator>},
  };
  return table;
}

}  // namespace

KeySpan findSpan(const std::vector<float>& key, size_t count, float f) {
  if (f <= key[0]) return {0, 0, 0.0f};
  if (f >= key[count - 1]) return {count - 1, count - 1, 0.0f};
  // The last key <= f: with repeated keys (a jump) the later value holds from that key on.
  size_t i = std::upper_bound(key.begin(), key.begin() + count, f) - key.begin() - 1;
  float width = key[i + 1] - key[i];
  return {i, i + 1, width > 0.0f ? (f - key[i]) / width : 0.0f};
}

glm::quat quatOf(const glm::vec4& r) {
  glm::vec3 axis(r);
  float length = glm::length(axis);
  if (length == 0.0f) return glm::quat(1, 0, 0, 0);
  return glm::angleAxis(r.w, axis / length);
}

glm::vec4 slerpRotation(const glm::vec4& a, const glm::vec4& b, float t) {
  glm::quat qa = quatOf(a), qb = quatOf(b);
  float cosine = glm::dot(qa, qb);
  if (cosine < 0.0f) qb = -qb, cosine = -cosine;  // the shorter way round
  glm::quat q;
  if (cosine > 0.9995f) {
    q = glm::normalize(glm::quat(lerp(qa.w, qb.w, t), lerp(qa.x, qb.x, t), lerp(qa.y, qb.y, t),
                                 lerp(qa.z, qb.z, t)));
  } else {
    float theta = std::acos(cosine);
    float s = std::sin(theta);
    q = qa * (std::sin((1 - t) * theta) / s) + qb * (std::sin(t * theta) / s);
  }
  // No rotation: any axis will do; a's keeps the output steady.
  return axisAngleOf(q, glm::vec3(a));
}

glm::vec4 axisAngleOf(const glm::quat& q, const glm::vec3& restingAxis) {
  float angle = 2.0f * std::acos(std::clamp(q.w, -1.0f, 1.0f));
  float sinHalf = std::sqrt(std::max(0.0f, 1.0f - q.w * q.w));
  if (sinHalf < 1e-6f) return {glm::length(restingAxis) > 0.0f ? restingAxis : glm::vec3(0, 0, 1), 0.0f};
  return {glm::vec3(q.x, q.y, q.z) / sinHalf, angle};
}

glm::vec3 slerpNormal(const glm::vec3& a, const glm::vec3& b, float t) {
  glm::vec3 na = glm::length(a) > 0 ? glm::normalize(a) : a;
  glm::vec3 nb = glm::length(b) > 0 ? glm::normalize(b) : b;
  float cosine = std::clamp(glm::dot(na, nb), -1.0f, 1.0f);
  if (cosine > 0.9995f || cosine < -0.9995f) {
    glm::vec3 v = lerp(na, nb, t);
    return glm::length(v) > 0 ? glm::normalize(v) : na;
  }
  float theta = std::acos(cosine);
  return (na * std::sin((1 - t) * theta) + nb * std::sin(t * theta)) / std::sin(theta);
}

glm::vec3 hsvFromRgb(const glm::vec3& c) {
  float max = std::max({c.r, c.g, c.b}), min = std::min({c.r, c.g, c.b});
  float delta = max - min;
  float h = 0.0f;
  if (delta > 0.0f) {
    if (max == c.r) h = (c.g - c.b) / delta;
    else if (max == c.g) h = 2.0f + (c.b - c.r) / delta;
    else h = 4.0f + (c.r - c.g) / delta;
    h /= 6.0f;
    if (h < 0.0f) h += 1.0f;
  }
  return {h, max > 0.0f ? delta / max : 0.0f, max};
}

glm::vec3 rgbFromHsv(const glm::vec3& hsv) {
  float h = (hsv.x - std::floor(hsv.x)) * 6.0f, s = hsv.y, v = hsv.z;
  int sector = std::min(static_cast<int>(h), 5);
  float f = h - sector;
  float p = v * (1 - s), q = v * (1 - s * f), u = v * (1 - s * (1 - f));
  switch (sector) {
    case 0: return {v, u, p};
    case 1: return {q, v, p};
    case 2: return {p, v, u};
    case 3: return {p, q, v};
    case 4: return {u, p, v};
    default: return {v, p, q};
  }
}

glm::vec3 lerpColorHsv(const glm::vec3& a, const glm::vec3& b, float t) {
  glm::vec3 ha = hsvFromRgb(a), hb = hsvFromRgb(b);
  if (ha.y == 0.0f) ha.x = hb.x;
  if (hb.y == 0.0f) hb.x = ha.x;
  return rgbFromHsv(lerpHsv(ha, hb, t));
}

glm::vec3 lerpHsv(const glm::vec3& a, const glm::vec3& b, float t) {
  float dh = b.x - a.x;
  if (dh > 0.5f) dh -= 1.0f;
  else if (dh < -0.5f) dh += 1.0f;
  float h = a.x + dh * t;
  return {h - std::floor(h), lerp(a.y, b.y, t), lerp(a.z, b.z, t)};
}

float splineValue(const x3d::SplineInterpolator<float>& node, float f) { return spline(node, f); }
glm::vec2 splineValue(const x3d::SplineInterpolator<glm::vec2>& node, float f) {
  return spline(node, f);
}
glm::vec3 splineValue(const x3d::SplineInterpolator<glm::vec3>& node, float f) {
  return spline(node, f);
}

bool interpolate(x3d::Node& node) {
  auto it = evaluators().find(node.typeName);
  if (it == evaluators().end()) return false;
  it->second(node);
  return true;
}

}  // namespace scene
