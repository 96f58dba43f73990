#include "scene/shadows.h"

#include "scene/raycast.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace scene {
namespace {

constexpr float kPi = 3.14159265358979f;

// The smallest rotation from `from` to `to` (Coin's, as X_ITE's Rotation4 makes it).
glm::mat3 rotationBetween(glm::vec3 from, glm::vec3 to) {
  from = glm::normalize(from), to = glm::normalize(to);
  const float c = std::clamp(glm::dot(from, to), -1.0f, 1.0f);
  glm::vec3 axis = glm::cross(from, to);
  if (glm::length(axis) == 0.0f) {
    if (c > 0.0f) return glm::mat3(1.0f);
    axis = glm::cross(from, glm::vec3(1, 0, 0));  // X_ITE: crossed with X, else with Y
    if (glm::length(axis) == 0.0f) axis = glm::cross(from, glm::vec3(0, 1, 0));
  }
  axis = glm::normalize(axis);
  const float angle = std::acos(c), sn = std::sin(angle), k = 1.0f - std::cos(angle), cs = std::cos(angle);
  const glm::vec3 a = axis;
  return glm::mat3(glm::vec3(cs + a.x * a.x * k, a.y * a.x * k + a.z * sn, a.z * a.x * k - a.y * sn),
                   glm::vec3(a.x * a.y * k - a.z * sn, cs + a.y * a.y * k, a.z * a.y * k + a.x * sn),
                   glm::vec3(a.x * a.z * k + a.y * sn, a.y * a.z * k - a.x * sn, cs + a.z * a.z * k));
}


// The light's own view: world -> a space with the light at the origin (SpotLight) looking down
// -Z along its direction.
glm::mat4 lightFromWorld(const LightInstance& light) {
  glm::mat4 worldFromLight(rotationBetween({0, 0, 1}, -light.direction));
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

bool castsShadows(const LightInstance& light) { return light.shadowIntensity > 0.0f; }

std::optional<glm::mat4> shadowClipFromWorld(const DrawList& list, uint32_t index) {
  const LightInstance& light = list.lights[index];
  if (!castsShadows(light) || light.type == LightType::Point) return std::nullopt;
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

constexpr float kPointNear = 0.125f, kPointFar = 10000.0f;

// X_ITE's six PointLight views: the rotation that turns each face's direction to -Z (its
// Rotation4(axis, Z) on the view), and the face's place in the map.
struct PointFace {
  glm::vec3 axis;  // turned onto +Z: the face looks along -axis
  glm::vec4 viewport;
};
constexpr std::array<PointFace, 6> kPointFaces{{
    {{1, 0, 0}, {0.0f, 0.5f, 0.25f, 0.5f}},    // sees -X
    {{-1, 0, 0}, {0.5f, 0.5f, 0.25f, 0.5f}},   // sees +X
    {{0, 0, -1}, {0.75f, 0.5f, 0.25f, 0.5f}},  // sees +Z
    {{0, 0, 1}, {0.25f, 0.5f, 0.25f, 0.5f}},   // sees -Z
    {{0, 1, 0}, {0.0f, 0.0f, 0.5f, 0.5f}},     // sees -Y
    {{0, -1, 0}, {0.5f, 0.0f, 0.5f, 0.5f}},    // sees +Y
}};

}  // namespace

std::optional<ShadowMapPlan> planShadowMap(const DrawList& list, uint32_t index) {
  const LightInstance& light = list.lights[index];
  if (!castsShadows(light)) return std::nullopt;
  if (light.type != LightType::Point) {
    std::optional<glm::mat4> clip = shadowClipFromWorld(list, index);
    if (!clip) return std::nullopt;
    return ShadowMapPlan{.views = {{*clip}}, .lookupFromWorld = shadowMapFromClip() * *clip};
  }
  if (casterBounds(list, index).empty()) return std::nullopt;
  // Axes as the world's (X_ITE's follow the light's own transform: the same shadows, the
  // faces' seams turned with it).
  ShadowMapPlan plan{.lookupFromWorld = glm::translate(glm::mat4(1.0f), -light.location)};
  const float n = kPointNear;
  for (const PointFace& face : kPointFaces)
    plan.views.push_back({glFrustum(-n, n, -n, n, n, kPointFar) *
                              glm::mat4(rotationBetween(face.axis, {0, 0, 1})) * plan.lookupFromWorld,
                          face.viewport});
  return plan;
}

glm::vec2 pointShadowTexCoord(glm::vec3 v, float texel) {
  glm::vec3 a = glm::abs(v);
  const float toCube = 1.0f / std::max({a.x, a.y, a.z});
  a *= toCube;
  v *= toCube * (1.0f - 2.0f * texel);
  glm::vec2 planar(v.x, v.y);
  const float almostOne = 1.0f - 1.5f * texel;
  if (a.z >= almostOne) {
    if (v.z > 0.0f) planar.x = 4.0f - v.x;
  } else if (a.x >= almostOne) {
    const float sx = v.x > 0.0f ? 1.0f : v.x < 0.0f ? -1.0f : 0.0f;
    planar.x = v.z * sx + 2.0f * sx;
  } else if (a.y >= almostOne) {
    const float sy = v.y > 0.0f ? 1.0f : v.y < 0.0f ? -1.0f : 0.0f;
    planar.x = (v.x + 0.5f + sy) * 2.0f;
    planar.y = v.z * sy - 2.0f;
  }
  return glm::vec2(0.125f, 0.25f) * planar + glm::vec2(0.375f, 0.75f);
}

float pointShadowDepth(glm::vec3 v) {
  const float d = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  const float n = kPointNear, f = kPointFar;
  const float zClip = (f + n) / (f - n) * d - 2 * f * n / (f - n);  // -(f+n)/(f-n) * -d + ...
  return 0.5f * zClip / d + 0.5f;
}

namespace {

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

// The map depth of a world point in a view: OpenGL's window depth, 0 near to 1 far.
float viewDepth(const ShadowView& view, glm::vec3 p) {
  glm::vec4 c = view.clipFromWorld * glm::vec4(p, 1.0f);
  return 0.5f * c.z / c.w + 0.5f;
}

// What the map holds at the centre of the texel at st: the depth of the caster nearest the
// light along the ray its view drew the texel along, or 1 (cleared).
float heldAt(const DrawList& list, uint32_t light, const ShadowMapPlan& plan, glm::vec2 st) {
  for (const ShadowView& view : plan.views) {
    const glm::vec4 vp = view.viewport;
    if (st.x < vp.x || st.x >= vp.x + vp.z || st.y < vp.y || st.y >= vp.y + vp.w) continue;
    const glm::vec2 ndc = (st - glm::vec2(vp)) / glm::vec2(vp.z, vp.w) * 2.0f - 1.0f;
    const glm::mat4 worldFromClip = glm::inverse(view.clipFromWorld);
    auto at = [&](float z) {
      glm::vec4 p = worldFromClip * glm::vec4(ndc, z, 1.0f);
      return glm::vec3(p) / p.w;
    };
    const glm::vec3 origin = at(-1.0f), dir = glm::normalize(at(1.0f) - origin);
    auto hit = firstCasterHit(list, light, origin, dir);
    return hit ? viewDepth(view, origin + hit->second * dir) : 1.0f;
  }
  return 1.0f;
}

// The texel centre a filter tap at st reads (nearest, clamped to the map).
glm::vec2 texelCentre(glm::vec2 st) {
  const float texel = 1.0f / kShadowMapSize;
  return (glm::floor(glm::clamp(st, 0.0f, 1.0f - 1e-7f) * float(kShadowMapSize)) + 0.5f) * texel;
}

}  // namespace

std::optional<ShadowAtPoint> shadowAt(const DrawList& list, uint32_t index, const glm::vec3& point) {
  const LightInstance& light = list.lights[index];
  const std::optional<ShadowMapPlan> plan = planShadowMap(list, index);
  if (!plan) return std::nullopt;
  ShadowAtPoint out;
  const bool pointLight = light.type == LightType::Point;
  // Where the point reads the map, and its depth less the bias (which X_ITE subtracts before
  // the divide by w), as lighting.glsl shadowAmount() has them; then the 9 taps.
  std::array<glm::vec2, 9> taps;
  float depth;
  if (pointLight) {
    const glm::vec3 v = glm::vec3(plan->lookupFromWorld * glm::vec4(point, 1.0f));
    const float d = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    depth = pointShadowDepth(v) - light.shadowBias / d;
    const float texel = 1.0f / (2.0f * kShadowMapSize), o = 42.0f * texel;  // X_ITE's offsets
    const std::array<glm::vec3, 9> offsets{{{-o, o, o}, {o, o, o}, {-o, o, -o}, {o, o, -o}, {0, 0, 0},
                                            {-o, -o, o}, {o, -o, o}, {-o, -o, -o}, {o, -o, -o}}};
    for (size_t k = 0; k < taps.size(); ++k) taps[k] = pointShadowTexCoord(v + offsets[k], texel);
  } else {
    const glm::vec4 c = plan->lookupFromWorld * glm::vec4(point, 1.0f);
    const glm::vec2 st = glm::vec2(c) / c.w;
    depth = (c.z - light.shadowBias) / c.w;
    if (std::abs(st.x - 0.5f) > 0.5f || std::abs(st.y - 0.5f) > 0.5f) return out;  // off the map
    const float texel = 1.0f / kShadowMapSize;
    size_t k = 0;
    for (int y = -1; y <= 1; ++y)
      for (int x = -1; x <= 1; ++x) taps[k++] = st + glm::vec2(x, y) * texel;
  }
  int blocked = 0;
  for (size_t k = 0; k < taps.size(); ++k) {
    const float held = heldAt(list, index, *plan, texelCentre(taps[k]));
    blocked += held < 1.0f && held <= depth;
  }
  out.coverage = blocked / 9.0f;
  // The caster on the exact line from the light to the point, nearest the light (what the map
  // holds there), unless that is the point's own surface.
  glm::vec3 origin = light.location;
  if (light.type == LightType::Directional) {
    const Bounds casters = casterBounds(list, index);
    const float reach = glm::length(casters.max - casters.min) + glm::length(point - casters.center()) + 1.0f;
    origin = point - reach * light.direction;
  }
  const float toPoint = glm::length(point - origin);
  if (toPoint > 0.0f) {
    const glm::vec3 dir = (point - origin) / toPoint;
    auto hit = firstCasterHit(list, index, origin, dir);
    if (hit && hit->second < toPoint - 2e-5f * std::max(1.0f, toPoint)) {
      const glm::vec3 at = origin + hit->second * dir;
      float held;
      if (pointLight) {
        held = pointShadowDepth(glm::vec3(plan->lookupFromWorld * glm::vec4(at, 1.0f)));
      } else {
        const glm::vec4 c = plan->lookupFromWorld * glm::vec4(at, 1.0f);
        held = c.z / c.w;
      }
      out.blocker = ShadowBlocker{hit->first, toPoint - hit->second, held <= depth};
    }
  }
  return out;
}

}  // namespace scene
