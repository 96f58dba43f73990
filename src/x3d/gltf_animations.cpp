#include "x3d/gltf_animations.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "x3d/gltf_accessors.h"

namespace x3d::detail::gltf {
namespace {

using syntax::Element;

// X_ITE resamples CUBICSPLINE channels at 30 samples a second, which X3D's linear
// interpolators then join; vkx3d samples as densely, so the two agree between keyframes too.
constexpr double kCubicSamplesPerSecond = 30.0;
// A channel's keys, at most: its key and keyValue text is made here, so a sampler of a few
// bytes that claims a long time range must not become gigabytes of text.
constexpr size_t kMaxKeys = size_t(1) << 22;

struct Channel {
  std::vector<float> times;   // seconds
  std::vector<float> values;  // `components` per key
};

// glTF 3.11.2: value and tangents of a CUBICSPLINE key k are at 3k+1 (value), 3k (in), 3k+2 (out).
Channel resampleCubic(const std::vector<float>& times, const std::vector<float>& output, int components) {
  Channel out;
  const double first = times.front(), last = times.back();
  const size_t samples = std::max<size_t>(2, size_t(std::ceil((last - first) * kCubicSamplesPerSecond)) + 1);
  const size_t n = size_t(components);
  size_t k = 0;
  for (size_t i = 0; i < samples; ++i) {
    const double t = i + 1 == samples ? last : first + (last - first) * double(i) / double(samples - 1);
    while (k + 2 < times.size() && times[k + 1] <= t) ++k;
    out.times.push_back(float(t));
    if (times.size() == 1) {
      out.values.insert(out.values.end(), output.begin() + long(n), output.begin() + long(2 * n));
      continue;
    }
    const double td = double(times[k + 1]) - times[k];
    const double s = td > 0.0 ? std::clamp((t - times[k]) / td, 0.0, 1.0) : 0.0;
    const double s2 = s * s, s3 = s2 * s;
    for (size_t c = 0; c < n; ++c) {
      const double v0 = output[(3 * k + 1) * n + c], b0 = output[(3 * k + 2) * n + c];
      const double v1 = output[(3 * k + 4) * n + c], a1 = output[(3 * k + 3) * n + c];
      out.values.push_back(float((2 * s3 - 3 * s2 + 1) * v0 + td * (s3 - 2 * s2 + s) * b0 +
                                 (-2 * s3 + 3 * s2) * v1 + td * (s3 - s2) * a1));
    }
  }
  return out;
}

// STEP as X_ITE writes it for linear interpolators: each key after the first twice, so that
// the value jumps there and holds in between.
Channel stepped(const std::vector<float>& times, const std::vector<float>& values, int components) {
  Channel out;
  const size_t n = size_t(components);
  for (size_t k = 0; k < times.size(); ++k) {
    if (k > 0) {
      out.times.push_back(times[k]);
      out.values.insert(out.values.end(), values.begin() + long((k - 1) * n), values.begin() + long(k * n));
    }
    out.times.push_back(times[k]);
    out.values.insert(out.values.end(), values.begin() + long(k * n), values.begin() + long((k + 1) * n));
  }
  return out;
}

// glTF's quaternions (x y z w) as X3D's axis-angle rotations.
std::vector<float> axisAngles(const std::vector<float>& quaternions) {
  std::vector<float> out;
  out.reserve(quaternions.size());
  for (size_t i = 0; i + 3 < quaternions.size(); i += 4) {
    double x = quaternions[i], y = quaternions[i + 1], z = quaternions[i + 2], w = quaternions[i + 3];
    const double length = std::sqrt(x * x + y * y + z * z + w * w);
    if (length > 0.0) x /= length, y /= length, z /= length, w /= length;
    const double sinHalf = std::sqrt(std::max(0.0, 1.0 - w * w));
    if (sinHalf < 1e-9) {
      out.insert(out.end(), {0.0f, 0.0f, 1.0f, 0.0f});
      continue;
    }
    out.insert(out.end(), {float(x / sinHalf), float(y / sinHalf), float(z / sinHalf),
                           float(2.0 * std::acos(std::clamp(w, -1.0, 1.0)))});
  }
  return out;
}

}  // namespace

std::vector<float> morphed(const std::vector<float>& base, const std::vector<std::vector<float>>& deltas,
                           const float* weights, size_t weightCount) {
  std::vector<float> out = base;
  for (size_t t = 0; t < deltas.size() && t < weightCount; ++t) {
    if (deltas[t].size() != out.size() || weights[t] == 0.0f) continue;
    for (size_t i = 0; i < out.size(); ++i) out[i] += weights[t] * deltas[t][i];
  }
  return out;
}

std::set<int> meshesWithAnimatedWeights(const tinygltf::Model& model) {
  std::set<int> meshes;
  for (const tinygltf::Animation& a : model.animations)
    for (const tinygltf::AnimationChannel& c : a.channels)
      if (c.target_path == "weights" && c.target_node >= 0 && size_t(c.target_node) < model.nodes.size() &&
          model.nodes[size_t(c.target_node)].mesh >= 0)
        meshes.insert(model.nodes[size_t(c.target_node)].mesh);
  return meshes;
}

std::set<int> animatedNodes(const tinygltf::Model& model) {
  std::set<int> nodes;
  for (const tinygltf::Animation& a : model.animations)
    for (const tinygltf::AnimationChannel& c : a.channels)
      if (c.target_node >= 0) nodes.insert(c.target_node);
  return nodes;
}

void addAnimations(const tinygltf::Model& model, TreeWriter& tree, const std::map<int, std::string>& nodeDefs,
                   const MeshMorphs& morphs, Element& scene) {
  std::vector<Element> routesAndExports;
  for (size_t a = 0; a < model.animations.size(); ++a) {
    const tinygltf::Animation& animation = model.animations[a];
    const std::string path = "animations[" + std::to_string(a) + "]";
    struct Interpolator {
      Element element;
      std::string def, targetField;
      const std::string* target;
      std::vector<float> times;  // the keys, in seconds until the cycle is known
    };
    // A weights channel: per primitive of the mesh, its coordinates (and normals) at every key.
    auto addMorphs = [&](const std::vector<Morph>& primitives, const Channel& keyed, size_t targets,
                         const std::string& where, std::vector<Interpolator>& out) {
      const size_t keys = keyed.times.size();
      for (const Morph& m : primitives) {
        if (double(keys) * double(m.positions.size() + m.normals.size()) > double(kMaxKeys) * 16) {
          tree.warn(where, "animates " + std::to_string(m.positions.size() / 3) + " vertices over " +
                               std::to_string(keys) + " keys, more than vkx3d keeps; ignored");
          continue;
        }
        auto interpolate = [&](const char* type, const char* fallback, const std::vector<float>& base,
                               const std::vector<std::vector<float>>& deltas, const std::string& target,
                               const char* field) {
          std::vector<float> values;
          values.reserve(keys * base.size());
          for (size_t k = 0; k < keys; ++k) {
            std::vector<float> at = morphed(base, deltas, keyed.values.data() + k * targets, targets);
            values.insert(values.end(), at.begin(), at.end());
          }
          Interpolator i{tree.element(type), tree.defNameOr("", fallback), field, &target, keyed.times};
          tree.set(i.element, "DEF", i.def);
          tree.setFloats(i.element, "keyValue", std::move(values));
          out.push_back(std::move(i));
        };
        interpolate("CoordinateInterpolator", "MorphCoordinateInterpolator", m.positions, m.positionDeltas,
                    m.coordinate, "set_point");
        if (!m.normal.empty())
          interpolate("NormalInterpolator", "MorphNormalInterpolator", m.normals, m.normalDeltas, m.normal,
                      "set_vector");
      }
    };
    std::vector<Interpolator> interpolators;
    double cycle = 0.0;
    for (size_t c = 0; c < animation.channels.size(); ++c) {
      const tinygltf::AnimationChannel& channel = animation.channels[c];
      const std::string where = path + ".channels[" + std::to_string(c) + "]";
      auto def = nodeDefs.find(channel.target_node);
      if (def == nodeDefs.end()) {
        if (channel.target_node >= 0) tree.warn(where, "targets node " + std::to_string(channel.target_node) + ", which is not drawn; ignored");
        continue;
      }
      const std::string& field = channel.target_path;
      const tinygltf::Node& node = model.nodes[size_t(channel.target_node)];
      auto morph = field == "weights" ? morphs.find(node.mesh) : morphs.end();
      if (field == "weights" && morph == morphs.end()) {
        tree.warn(where, "animates the weights of a mesh without morph targets vkx3d read; ignored");
        continue;
      }
      if (field != "translation" && field != "rotation" && field != "scale" && field != "weights") {
        tree.warn(where, "target path '" + field + "' is not one of glTF's; ignored");
        continue;
      }
      if (channel.sampler < 0 || size_t(channel.sampler) >= animation.samplers.size()) {
        tree.warn(where, "names sampler " + std::to_string(channel.sampler) + ", which does not exist; ignored");
        continue;
      }
      const tinygltf::AnimationSampler& sampler = animation.samplers[size_t(channel.sampler)];
      // weights: one number per morph target a key (its accessor is SCALAR, targets x keys).
      const size_t targets = morph != morphs.end() && !morph->second.empty()
                                 ? std::max(morph->second.front().positionDeltas.size(), size_t(1))
                                 : 1;
      const int components = field == "rotation" ? 4 : field == "weights" ? int(targets) : 3;
      std::string why;
      std::optional<std::vector<float>> times = readFloats(model, sampler.input, 1, &why);
      std::optional<std::vector<float>> values =
          times ? readFloats(model, sampler.output, field == "weights" ? 1 : components, &why) : std::nullopt;
      if (!values) {
        tree.warn(where, "its sampler cannot be read (" + why + "); ignored");
        continue;
      }
      const bool cubic = sampler.interpolation == "CUBICSPLINE";
      const size_t keys = times->size();
      if (keys == 0 || values->size() != keys * size_t(components) * (cubic ? 3 : 1)) {
        tree.warn(where, "its sampler has " + std::to_string(keys) + " times and " +
                             std::to_string(values->size() / size_t(components)) + " values, which do not match; ignored");
        continue;
      }
      if (!std::is_sorted(times->begin(), times->end()) || times->front() < 0.0f || !std::isfinite(times->back())) {
        tree.warn(where, "its sampler's times are not increasing from 0 or more; ignored");
        continue;
      }
      if (cubic && (double(times->back()) - times->front()) * kCubicSamplesPerSecond > double(kMaxKeys)) {
        tree.warn(where, "its CUBICSPLINE sampler spans more time than vkx3d resamples; ignored");
        continue;
      }
      Channel keyed = cubic                                 ? resampleCubic(*times, *values, components)
                      : sampler.interpolation == "STEP"     ? stepped(*times, *values, components)
                                                            : Channel{std::move(*times), std::move(*values)};
      if (sampler.interpolation != "LINEAR" && sampler.interpolation != "STEP" && !cubic)
        tree.warn(where, "interpolation '" + sampler.interpolation + "' is not one of glTF's; drawn as LINEAR");
      cycle = std::max(cycle, double(keyed.times.back()));
      if (field == "weights") {
        addMorphs(morph->second, keyed, targets, where, interpolators);
        continue;
      }
      if (field == "rotation") keyed.values = axisAngles(keyed.values);
      Interpolator i{tree.element(field == "rotation" ? "OrientationInterpolator" : "PositionInterpolator"),
                     tree.defNameOr("", field == "translation" ? "TranslationInterpolator"
                                        : field == "rotation"  ? "RotationInterpolator"
                                                               : "ScaleInterpolator"),
                     "set_" + field, &def->second, std::move(keyed.times)};
      tree.set(i.element, "DEF", i.def);
      tree.set(i.element, "keyValue", numbers(keyed.values));
      interpolators.push_back(std::move(i));
    }
    if (interpolators.empty()) continue;
    if (!(cycle > 0.0)) {
      tree.warn(path, "lasts no time (every keyframe is at 0); not made into a TimeSensor");
      continue;
    }
    Element group = tree.element("Group");
    tree.set(group, "DEF", tree.defNameOr(animation.name, "Animation" + std::to_string(a + 1)));
    Element timer = tree.element("TimeSensor");
    const std::string timerDef = tree.defNameOr("", "Timer" + std::to_string(a + 1));
    tree.set(timer, "DEF", timerDef);
    tree.set(timer, "description", animation.name.empty() ? "Animation " + std::to_string(a + 1) : animation.name);
    tree.set(timer, "cycleInterval", numbers({cycle}));
    // A browser's clock reads seconds since 1970, so X_ITE's startTime 0 lies long past and
    // the timer waits to be started. vkx3d's clock starts at 0 when the scene loads: a cycle
    // that ended just before then waits the same way, and once loop is set TRUE it runs in
    // step with X_ITE's (fraction = fract(now / cycleInterval) in both). stopTime goes back
    // with it: one after startTime (the default 0) would stop the timer at load (8.4.1).
    tree.set(timer, "startTime", numbers({-cycle}));
    tree.set(timer, "stopTime", numbers({-cycle}));
    group.children.push_back(std::move(timer));
    for (Interpolator& interpolator : interpolators) {
      // glTF keys are seconds; X3D's are fractions of the TimeSensor's cycle.
      std::vector<double> fractions(interpolator.times.begin(), interpolator.times.end());
      for (double& f : fractions) f /= cycle;
      tree.set(interpolator.element, "key", numbers(fractions));
      auto route = [&](const std::string& from, const char* fromField, const std::string& to, const std::string& toField) {
        Element r = tree.element("ROUTE");
        tree.set(r, "fromNode", from);
        tree.set(r, "fromField", fromField);
        tree.set(r, "toNode", to);
        tree.set(r, "toField", toField);
        routesAndExports.push_back(std::move(r));
      };
      route(timerDef, "fraction_changed", interpolator.def, "set_fraction");
      route(interpolator.def, "value_changed", *interpolator.target, interpolator.targetField);
      group.children.push_back(std::move(interpolator.element));
    }
    scene.children.push_back(std::move(group));
    Element exported = tree.element("EXPORT");
    tree.set(exported, "localDEF", timerDef);
    tree.set(exported, "AS", "Timer" + std::to_string(a + 1));
    routesAndExports.push_back(std::move(exported));
  }
  for (Element& e : routesAndExports) scene.children.push_back(std::move(e));
}

}  // namespace x3d::detail::gltf
