#include "scene/raycast.h"

#include <algorithm>
#include <cmath>

#include "scene/camera.h"
#include "scene/clip_planes.h"
#include "scene/layers.h"

namespace scene {

Bounds transformed(const Bounds& box, const glm::mat4& m) {
  Bounds out;
  for (int corner = 0; corner < 8; ++corner)
    out.add(glm::vec3(m * glm::vec4((corner & 1) ? box.max.x : box.min.x,
                                    (corner & 2) ? box.max.y : box.min.y,
                                    (corner & 4) ? box.max.z : box.min.z, 1.0f)));
  return out;
}

// Slabs: whether the ray (t >= 0) meets the box, a little widened for rounding. Skips the
// triangles of most draws (the probe casts rays per pixel, per light and per filter tap).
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

std::optional<Hit> castRay(const DrawList& list, uint32_t width, uint32_t height, uint32_t x,
                           uint32_t y) {
  return castRay(list, list.camera, width, height, x, y);
}

Ray pixelRay(const Camera& camera, uint32_t width, uint32_t height, float x, float y) {
  glm::mat4 worldFromClip = glm::inverse(clipFromView(camera, width, height) * glm::inverse(camera.worldFromView));
  glm::vec2 ndc((x + 0.5f) / width * 2 - 1, (y + 0.5f) / height * 2 - 1);
  auto unproject = [&](float depth) {
    glm::vec4 p = worldFromClip * glm::vec4(ndc, depth, 1.0f);
    return glm::vec3(p) / p.w;
  };
  // An orthographic camera's rays are parallel: each starts on the near plane (depth 1, the
  // depth is reversed), not at the eye.
  glm::vec3 origin = camera.orthographic ? unproject(1.0f) : camera.position();
  return {origin, glm::normalize(unproject(0.5f) - origin)};
}

namespace {

// The nearest hit among the draws of one layer (every draw when `layer` is none).
std::optional<Hit> castRayInLayer(const DrawList& list, const Camera& camera, uint32_t width, uint32_t height,
                                  uint32_t x, uint32_t y, std::optional<uint32_t> layer) {
  const auto [origin, dir] = pixelRay(camera, width, height, float(x), float(y));

  std::optional<Hit> best;
  float bestT = INFINITY;
  std::optional<Hit::Clipped> clipped;  // the nearest surface cut away so far
  float clippedT = INFINITY;
  for (size_t d = 0; d < list.draws.size(); ++d) {
    const Draw& draw = list.draws[d];
    const Mesh& mesh = list.meshes[draw.mesh];
    if (mesh.topology != Topology::Triangles || (layer && draw.layer != *layer)) continue;
    // A mesh made by hand (in tests) may have no bounds: then every triangle is tried.
    if (!mesh.bounds.empty() && !rayMeetsBox(transformed(mesh.bounds, draw.worldFromLocal), origin, dir))
      continue;
    glm::mat3 normalFromLocal = glm::transpose(glm::inverse(glm::mat3(draw.worldFromLocal)));
    for (size_t i = 0; i < mesh.primitiveCount(); ++i) {
      auto worldCorner = [&](uint32_t k) {
        return glm::vec3(draw.worldFromLocal * glm::vec4(mesh.vertices[mesh.cornerIndex(i, k)].position, 1));
      };
      glm::vec3 a = worldCorner(0), b = worldCorner(1), c = worldCorner(2);
      // Moller-Trumbore
      glm::vec3 e1 = b - a, e2 = c - a, p = glm::cross(dir, e2);
      float det = glm::dot(e1, p);
      if (std::abs(det) < 1e-12f) continue;
      bool front = det > 0.0f;  // counter-clockwise seen from the ray origin
      if (draw.solid && !front) continue;
      if (draw.backFacesOnly && front) continue;
      glm::vec3 s = origin - a;
      float u = glm::dot(s, p) / det;
      glm::vec3 q = glm::cross(s, e1);
      float w = glm::dot(dir, q) / det;
      float t = glm::dot(e2, q) / det;
      if (u < 0 || w < 0 || u + w > 1 || t <= 0 || t >= bestT) continue;
      if (!draw.clipPlanes.empty())
        if (std::optional<uint32_t> plane = clippingPlane(list, draw, origin + t * dir)) {
          if (t < clippedT) clippedT = t, clipped = Hit::Clipped{d, *plane};
          continue;
        }
      bestT = t;
      glm::vec3 bary(1 - u - w, u, w);
      const std::array<Vertex, 3> v{mesh.corner(i, 0), mesh.corner(i, 1), mesh.corner(i, 2)};
      glm::vec3 n = bary.x * v[0].normal + bary.y * v[1].normal + bary.z * v[2].normal;
      best = Hit{.draw = d,
                 .primitive = i,
                 .position = origin + t * dir,
                 .normal = glm::normalize(normalFromLocal * n),
                 .faceNormal = glm::normalize(normalFromLocal * v[0].faceNormal),
                 .barycentric = bary,
                 .triangle = v,
                 .backFace = !front};
    }
  }
  if (best && clipped && clippedT < bestT) best->clippedNearer = clipped;
  return best;
}

}  // namespace

Ray layerRay(const DrawList& list, const Camera& camera, uint32_t width, uint32_t height, uint32_t x,
             uint32_t y, uint32_t layer) {
  if (list.layers.empty() || layer >= list.layers.size()) return pixelRay(camera, width, height, float(x), float(y));
  const Layer& seen = list.layers[layer];
  const PixelRect rect = layerPixels(seen.viewport, width, height);
  return pixelRay(layer == list.activeLayer ? camera : seen.camera, std::max(rect.width, 1u),
                  std::max(rect.height, 1u), float(x) - float(rect.x), float(y) - float(rect.yDown));
}

namespace {

// The topmost layer drawn at the pixel that has a surface there; a layer with a Background
// hides the ones below it even where it has none. Unpickable layers are passed through.
std::optional<Hit> castRayThroughLayers(const DrawList& list, const Camera& camera, uint32_t width,
                                        uint32_t height, uint32_t x, uint32_t y, bool pickableOnly) {
  if (list.layers.empty()) return castRayInLayer(list, camera, width, height, x, y, std::nullopt);
  for (auto it = list.layerOrder.rbegin(); it != list.layerOrder.rend(); ++it) {
    const Layer& layer = list.layers[*it];
    if (pickableOnly && !layer.pickable) continue;
    const PixelRect rect = layerPixels(layer.viewport, width, height);
    if (x < rect.x || x >= rect.x + rect.width || y < rect.yDown || y >= rect.yDown + rect.height) continue;
    const Camera& seen = *it == list.activeLayer ? camera : layer.camera;
    if (auto hit = castRayInLayer(list, seen, rect.width, rect.height, x - rect.x, y - rect.yDown, *it)) return hit;
    if (layer.background) return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

std::optional<Hit> castRay(const DrawList& list, const Camera& camera, uint32_t width, uint32_t height,
                           uint32_t x, uint32_t y) {
  return castRayThroughLayers(list, camera, width, height, x, y, false);
}

std::optional<Hit> castPickRay(const DrawList& list, const Camera& camera, uint32_t width, uint32_t height,
                               uint32_t x, uint32_t y) {
  return castRayThroughLayers(list, camera, width, height, x, y, true);
}

}  // namespace scene
