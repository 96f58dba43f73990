// Where nodes place things in the world: Transform matrices, Viewpoint cameras, lights, fog
// and the headlight (declared in flatten.h); whether a shape's box stays finite there
// (placement.h).
#include <algorithm>
#include <cmath>
#include <string>
#include <glm/gtc/matrix_transform.hpp>

#include "scene/flatten.h"
#include "scene/placement.h"

namespace scene {

bool finiteInWorld(const Bounds& b, const glm::mat4& worldFromLocal) {
  if (b.empty()) return true;
  for (int k = 0; k < 8; ++k) {
    glm::vec3 p((k & 1) ? b.max.x : b.min.x, (k & 2) ? b.max.y : b.min.y,
                (k & 4) ? b.max.z : b.min.z);
    glm::vec4 w = worldFromLocal * glm::vec4(p, 1.0f);
    if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z) || !std::isfinite(w.w))
      return false;
  }
  return true;
}

glm::mat4 rotationMatrix(const glm::vec4& axisAngle) {
  glm::vec3 axis(axisAngle);
  // Divided by its largest component first: the length of an axis like (1e30 0 0) overflows
  // a float, and normalize() would make it NaN.
  float largest = std::max({std::abs(axis.x), std::abs(axis.y), std::abs(axis.z)});
  if (largest == 0.0f || axisAngle.w == 0.0f) return glm::mat4(1.0f);
  return glm::rotate(glm::mat4(1.0f), axisAngle.w, glm::normalize(axis / largest));
}

namespace {

std::optional<Camera> placedCamera(const x3d::Viewpoint& v, const glm::mat4& worldFromLocal) {
  glm::mat4 worldFromView = worldFromLocal * glm::translate(glm::mat4(1.0f), v.position) * rotationMatrix(v.orientation);
  if (!isFinite(worldFromView)) return std::nullopt;
  Camera camera{.worldFromView = worldFromView, .fieldOfView = v.fieldOfView};
  if (v.kind == x3d::NodeKind::OrthoViewpoint) {
    camera.orthographic = true;
    const std::vector<float>& box = static_cast<const x3d::OrthoViewpoint&>(v).orthoFieldOfView;
    if (box.size() == 4 && box[2] > box[0] && box[3] > box[1]) camera.orthoBox = {box[0], box[1], box[2], box[3]};
  } else if (!(v.fieldOfView > 0.0f && v.fieldOfView < x3d::kPi)) {
    camera.fieldOfView = x3d::kPi / 4;
  }
  return camera;
}

}  // namespace

std::optional<Camera> viewpointCamera(const x3d::Viewpoint& v, const glm::mat4& worldFromLocal,
                                      x3d::Diagnostics* diag) {
  std::optional<Camera> camera = placedCamera(v, worldFromLocal);
  if (!diag) return camera;
  if (!camera) {
    diag->warning(v.loc, "Viewpoint position or orientation makes inf or NaN; using the "
                         "default viewpoint");
  } else if (v.kind == x3d::NodeKind::OrthoViewpoint) {
    const std::vector<float>& box = static_cast<const x3d::OrthoViewpoint&>(v).orthoFieldOfView;
    if (box.size() != 4 || camera->orthoBox != glm::vec4(box[0], box[1], box[2], box[3]))
      diag->warning(v.loc, "OrthoViewpoint fieldOfView needs minX minY maxX maxY with min < "
                           "max; using -1 -1 1 1");
  } else if (camera->fieldOfView != v.fieldOfView) {
    diag->warning(v.loc, "Viewpoint fieldOfView " + std::to_string(v.fieldOfView) +
                             " is outside (0, pi); using pi/4");
  }
  return camera;
}

Fog fogInWorld(const x3d::Fog& f, const glm::mat4& worldFromLocal, x3d::Diagnostics& diag) {
  Fog out;
  if (f.visibilityRange <= 0.0f) return out;  // X3D: 0 disables fog
  if (f.fogType == "LINEAR") out.type = FogType::Linear;
  else if (f.fogType == "EXPONENTIAL") out.type = FogType::Exponential;
  else {
    diag.warning(f.loc, "<Fog> fogType '" + f.fogType + "' is neither LINEAR nor EXPONENTIAL; using LINEAR");
    out.type = FogType::Linear;
  }
  out.color = f.color;
  // visibilityRange is in the Fog's coordinate system; distances are measured in the world.
  out.visibilityRange = f.visibilityRange / lightFromWorldScale(worldFromLocal);
  return out;
}

glm::mat4 transformMatrix(const x3d::Transform& t) {
  const glm::mat4 I(1.0f);
  glm::mat4 scaleOrientation = rotationMatrix(t.scaleOrientation);
  return glm::translate(I, t.translation) * glm::translate(I, t.center) * rotationMatrix(t.rotation) *
         scaleOrientation * glm::scale(I, t.scale) * glm::transpose(scaleOrientation) *
         glm::translate(I, -t.center);
}

LightInstance lightInstance(const x3d::LightNode& node, const glm::mat4& worldFromLocal) {
  LightInstance light{.color = node.color, .intensity = node.intensity, .ambientIntensity = node.ambientIntensity};
  if (node.kind == x3d::NodeKind::DirectionalLight) {
    light.type = LightType::Directional;
    light.direction = worldDirection(worldFromLocal, static_cast<const x3d::DirectionalLight&>(node).direction);
  } else {  // PointLight, SpotLight
    const auto& p = static_cast<const x3d::PositionalLight&>(node);
    light.type = LightType::Point;
    light.location = glm::vec3(worldFromLocal * glm::vec4(p.location, 1.0f));
    light.attenuation = p.attenuation;
    light.radius = p.radius;
    if (node.kind == x3d::NodeKind::SpotLight) {
      const auto& s = static_cast<const x3d::SpotLight&>(node);
      light.type = LightType::Spot;
      light.direction = worldDirection(worldFromLocal, s.direction);
      light.beamWidth = s.beamWidth;
      light.cutOffAngle = s.cutOffAngle;
    }
  }
  light.lightFromWorldScale = lightFromWorldScale(worldFromLocal);
  // As X_ITE clamps them; shadows FALSE is intensity 0.
  light.shadowIntensity = node.shadows ? std::clamp(node.shadowIntensity, 0.0f, 1.0f) : 0.0f;
  light.shadowBias = std::clamp(node.shadowBias, 0.0f, 1.0f);
  return light;
}

LightInstance headlightFor(const Camera& camera) {
  // X3D 23.4.4: a directional light of intensity 1 along the viewer's -Z, no ambient.
  return LightInstance{.type = LightType::Directional,
                       .direction = worldDirection(camera.worldFromView, {0, 0, -1})};
}

}  // namespace scene
