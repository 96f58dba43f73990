#include "scene/shadows.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace scene {
namespace {

constexpr float kPi = 3.14159265358979f;

// The rotation that turns +Z into `to` by the smallest angle (X_ITE's Rotation4.setFromToVec,
// Coin's), so that the map's texel grid lies as X_ITE's does.
glm::mat3 rotationFromZ(glm::vec3 to) {
  const glm::vec3 from(0, 0, 1);
  to = glm::normalize(to);
  const float c = std::clamp(glm::dot(from, to), -1.0f, 1.0f);
  glm::vec3 axis = glm::cross(from, to);
  if (glm::length(axis) == 0.0f) {
    if (c > 0.0f) return glm::mat3(1.0f);
    axis = glm::normalize(glm::cross(from, glm::vec3(1, 0, 0)));  // X_ITE's: a half turn about Y
  } else {
    axis = glm::normalize(axis);
  }
  const float angle = std::acos(c), s = std::sin(angle), k = 1.0f - std::cos(angle);
  const glm::vec3 a = axis;
  // Rodrigues, column-major.
  return glm::mat3(glm::vec3(std::cos(angle) + a.x * a.x * k, a.y * a.x * k + a.z * s, a.z * a.x * k - a.y * s),
                   glm::vec3(a.x * a.y * k - a.z * s, std::cos(angle) + a.y * a.y * k, a.z * a.y * k + a.x * s),
                   glm::vec3(a.x * a.z * k + a.y * s, a.y * a.z * k - a.x * s, std::cos(angle) + a.z * a.z * k));
}

// The light's own view: world -> a space with the light at the origin (SpotLight) looking down
// -Z along its direction.
glm::mat4 lightFromWorld(const LightInstance& light) {
  glm::mat4 worldFromLight(rotationFromZ(-light.direction));
  if (light.type != LightType::Directional) worldFromLight[3] = glm::vec4(light.location, 1.0f);
  return glm::inverse(worldFromLight);
}

// The world box of the casters the light reaches: each Shape's local box in world space, as
// an axis-aligned box (X_ITE's group bounding box, exact where the transforms above the
// Shapes only translate and scale).
Bounds casterBounds(const DrawList& list, uint32_t light) {
  Bounds world;
  for (const Draw& d : list.draws) {
    const Mesh& mesh = list.meshes[d.mesh];
    if (!d.castShadow || mesh.topology != Topology::Triangles || mesh.bounds.empty() ||
        std::find(d.lights.begin(), d.lights.end(), light) == d.lights.end())
      continue;
    for (int corner = 0; corner < 8; ++corner) {
      glm::vec3 p((corner & 1) ? mesh.bounds.max.x : mesh.bounds.min.x,
                  (corner & 2) ? mesh.bounds.max.y : mesh.bounds.min.y,
                  (corner & 4) ? mesh.bounds.max.z : mesh.bounds.min.z);
      world.add(glm::vec3(d.worldFromLocal * glm::vec4(p, 1.0f)));
    }
  }
  return world;
}

Bounds transformed(const Bounds& box, const glm::mat4& m) {
  Bounds out;
  for (int corner = 0; corner < 8; ++corner)
    out.add(glm::vec3(m * glm::vec4((corner & 1) ? box.max.x : box.min.x,
                                    (corner & 2) ? box.max.y : box.min.y,
                                    (corner & 4) ? box.max.z : box.min.z, 1.0f)));
  return out;
}

// OpenGL's glOrtho and glFrustum (depth -1 at the near plane, 1 at the far one).
glm::mat4 glOrtho(float l, float r, float b, float t, float n, float f) {
  glm::mat4 m(1.0f);
  m[0][0] = 2 / (r - l), m[1][1] = 2 / (t - b), m[2][2] = -2 / (f - n);
  m[3] = glm::vec4(-(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n), 1.0f);
  return m;
}
glm::mat4 glFrustum(float l, float r, float b, float t, float n, float f) {
  glm::mat4 m(0.0f);
  m[0][0] = 2 * n / (r - l), m[1][1] = 2 * n / (t - b);
  m[2] = glm::vec4((r + l) / (r - l), (t + b) / (t - b), -(f + n) / (f - n), -1.0f);
  m[3][2] = -2 * n * f / (f - n);
  return m;
}

}  // namespace

bool castsShadows(const LightInstance& light) {
  return light.shadowIntensity > 0.0f && light.type != LightType::Point;
}

std::optional<glm::mat4> shadowClipFromWorld(const DrawList& list, uint32_t index) {
  const LightInstance& light = list.lights[index];
  if (!castsShadows(light)) return std::nullopt;
  const Bounds world = casterBounds(list, index);
  if (world.empty()) return std::nullopt;
  const glm::mat4 view = lightFromWorld(light);
  const Bounds box = transformed(world, view);
  if (light.type == LightType::Directional) {
    float zNear = -box.max.z, zFar = -box.min.z;
    // A flat box (casters in one plane facing the light) still needs a depth range.
    const float thin = 1e-4f * std::max(1.0f, glm::length(box.max - box.min));
    if (zFar - zNear < thin) zNear -= thin, zFar += thin;
    return glOrtho(box.min.x, box.max.x, box.min.y, box.max.y, zNear, zFar) * view;
  }
  const float radius = light.radius / light.lightFromWorldScale;  // world units
  const float farthest = std::min(radius, -box.min.z);
  if (!(farthest > 0.0f)) return std::nullopt;
  const float zNear = 0.125f, zFar = std::max(10000.0f, farthest);
  const float cutOff = std::clamp(light.cutOffAngle, 0.0f, kPi / 2);
  const float half = std::tan(cutOff) * zNear;
  return glFrustum(-half, half, -half, half, zNear, zFar) * view;
}

glm::mat4 shadowMapFromClip() {
  return glm::mat4(glm::vec4(0.5f, 0, 0, 0), glm::vec4(0, 0.5f, 0, 0), glm::vec4(0, 0, 0.5f, 0),
                   glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
}

namespace {

// Slabs: whether the ray (t >= 0) meets the box, a little widened for rounding. Skips most
// draws' triangles (the probe casts 10 rays per light and pixel).
bool rayMeetsBox(const Bounds& box, glm::vec3 origin, glm::vec3 dir) {
  const glm::vec3 pad = 1e-4f * glm::max(glm::vec3(1.0f), glm::abs(box.max - box.min));
  float near = 0.0f, far = INFINITY;
  for (int a = 0; a < 3; ++a) {
    const float lo = box.min[a] - pad[a], hi = box.max[a] + pad[a];
    if (dir[a] == 0.0f) {
      if (origin[a] < lo || origin[a] > hi) return false;
      continue;
    }
    float t0 = (lo - origin[a]) / dir[a], t1 = (hi - origin[a]) / dir[a];
    if (t0 > t1) std::swap(t0, t1);
    near = std::max(near, t0), far = std::min(far, t1);
    if (near > far) return false;
  }
  return true;
}

// The first shadow caster of the light that a ray meets, both faces (the map is drawn without
// culling): its draw and distance along the unit `dir`.
std::optional<std::pair<uint32_t, float>> firstCasterHit(const DrawList& list, uint32_t light,
                                                         glm::vec3 origin, glm::vec3 dir) {
  std::optional<std::pair<uint32_t, float>> best;
  for (uint32_t d = 0; d < list.draws.size(); ++d) {
    const Draw& draw = list.draws[d];
    const Mesh& mesh = list.meshes[draw.mesh];
    if (!draw.castShadow || draw.backFacesOnly || mesh.topology != Topology::Triangles ||
        std::find(draw.lights.begin(), draw.lights.end(), light) == draw.lights.end())
      continue;
    if (!rayMeetsBox(transformed(mesh.bounds, draw.worldFromLocal), origin, dir)) continue;
    for (size_t i = 0; i < mesh.primitiveCount(); ++i) {
      auto corner = [&](uint32_t k) {
        return glm::vec3(draw.worldFromLocal * glm::vec4(mesh.vertices[mesh.cornerIndex(i, k)].position, 1));
      };
      // Moller-Trumbore
      const glm::vec3 a = corner(0), e1 = corner(1) - a, e2 = corner(2) - a;
      const glm::vec3 p = glm::cross(dir, e2);
      const float det = glm::dot(e1, p);
      if (std::abs(det) < 1e-12f) continue;
      const glm::vec3 s = origin - a;
      const float u = glm::dot(s, p) / det;
      const glm::vec3 q = glm::cross(s, e1);
      const float w = glm::dot(dir, q) / det;
      const float t = glm::dot(e2, q) / det;
      if (u < 0 || w < 0 || u + w > 1 || t < 0) continue;
      if (!best || t < best->second) best = std::pair{d, t};
    }
  }
  return best;
}

// A point in the map's texture coordinates and depth (lighting.glsl shadowAmount's c).
glm::vec3 mapCoordinates(const glm::mat4& map, glm::vec3 p) {
  glm::vec4 c = map * glm::vec4(p, 1.0f);
  return glm::vec3(c) / c.w;
}

// The ray that the map's texel at (s, t) was drawn along, from its near plane.
struct TexelRay {
  glm::vec3 origin, direction;
};
TexelRay texelRay(const glm::mat4& worldFromMap, glm::vec2 st) {
  auto at = [&](float depth) {
    glm::vec4 p = worldFromMap * glm::vec4(st, depth, 1.0f);
    return glm::vec3(p) / p.w;
  };
  glm::vec3 origin = at(0.0f);
  return {origin, glm::normalize(at(1.0f) - origin)};
}

// What the map holds at texture coordinates st: the depth of the caster nearest the light
// there, or 1 (cleared) where there is none.
float mapDepth(const DrawList& list, uint32_t light, const glm::mat4& map, glm::vec2 st) {
  TexelRay ray = texelRay(glm::inverse(map), st);
  auto hit = firstCasterHit(list, light, ray.origin, ray.direction);
  return hit ? mapCoordinates(map, ray.origin + hit->second * ray.direction).z : 1.0f;
}

}  // namespace

std::optional<ShadowAtPoint> shadowAt(const DrawList& list, uint32_t index, const glm::vec3& point) {
  const LightInstance& light = list.lights[index];
  const std::optional<glm::mat4> clip = shadowClipFromWorld(list, index);
  if (!clip) return std::nullopt;
  const glm::mat4 map = shadowMapFromClip() * *clip;
  ShadowAtPoint out;
  // The point's depth less the bias, which X_ITE subtracts before the divide by w.
  const glm::vec4 c = map * glm::vec4(point, 1.0f);
  const glm::vec2 st = glm::vec2(c) / c.w;
  const float depth = (c.z - light.shadowBias) / c.w;
  if (std::abs(st.x - 0.5f) > 0.5f || std::abs(st.y - 0.5f) > 0.5f) return out;  // off the map
  // The caster the map holds at the point itself, unless that is the point's own surface.
  TexelRay own = texelRay(glm::inverse(map), st);
  if (auto hit = firstCasterHit(list, index, own.origin, own.direction)) {
    const glm::vec3 at = own.origin + hit->second * own.direction;
    const float distance = glm::length(at - point);
    if (distance > 1e-4f * std::max(1.0f, glm::length(point)))
      out.blocker = ShadowBlocker{hit->first, distance, mapCoordinates(map, at).z <= depth};
  }
  // X_ITE's PCF: the texels at -1, 0, 1 texel from the point, each compared at its centre.
  const float texel = 1.0f / kShadowMapSize;
  int blocked = 0;
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x) {
      glm::vec2 s = st + glm::vec2(x, y) * texel;
      s = (glm::floor(glm::clamp(s, 0.0f, 1.0f - 1e-7f) * float(kShadowMapSize)) + 0.5f) * texel;
      float held = mapDepth(list, index, map, s);
      blocked += held < 1.0f && held <= depth;
    }
  out.coverage = blocked / 9.0f;
  return out;
}

}  // namespace scene
