#include "scene/followers.h"

#include <algorithm>
#include <cmath>

#include "scene/interpolators.h"

namespace scene {
namespace {

// How a follower's values combine: linearly, as rotations (slerp), or as HSV colours.
enum class Space { Linear, Rotation, Hsv };

Space spaceOf(x3d::NodeKind k) {
  using K = x3d::NodeKind;
  if (k == K::OrientationDamper || k == K::OrientationChaser) return Space::Rotation;
  if (k == K::ColorDamper || k == K::ColorChaser) return Space::Hsv;
  return Space::Linear;
}

glm::vec4 rotationOf(glm::quat q) {
  q = glm::normalize(q);
  if (q.w < 0.0f) q = -q;
  float sinHalf = std::sqrt(std::max(0.0f, 1.0f - q.w * q.w));
  if (sinHalf < 1e-7f) return {0, 0, 1, 0};
  return {q.x / sinHalf, q.y / sinHalf, q.z / sinHalf, 2.0f * std::acos(std::clamp(q.w, -1.0f, 1.0f))};
}

template <class T>
T lerpLinear(const T& a, const T& b, float t) {
  if constexpr (std::is_same_v<T, std::vector<glm::vec2>> || std::is_same_v<T, std::vector<glm::vec3>>) {
    T out = b;
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) out[i] = a[i] + (b[i] - a[i]) * t;
    return out;
  } else {
    return a + (b - a) * t;
  }
}

x3d::FieldValue lerp(Space space, const x3d::FieldValue& a, const x3d::FieldValue& b, float t) {
  if (space == Space::Rotation) return slerpRotation(std::get<glm::vec4>(a), std::get<glm::vec4>(b), t);
  if (space == Space::Hsv) return lerpHsv(std::get<glm::vec3>(a), std::get<glm::vec3>(b), t);
  return std::visit(
      [&](const auto& av) -> x3d::FieldValue {
        using T = std::decay_t<decltype(av)>;
        if constexpr (std::is_same_v<T, float> || std::is_same_v<T, glm::vec2> || std::is_same_v<T, glm::vec3> ||
                      std::is_same_v<T, std::vector<glm::vec2>> || std::is_same_v<T, std::vector<glm::vec3>>)
          return lerpLinear(av, std::get<T>(b), t);
        else
          return av;
      },
      a);
}

double distance(Space space, const x3d::FieldValue& a, const x3d::FieldValue& b) {
  if (space == Space::Rotation) {
    glm::quat d = glm::inverse(quatOf(std::get<glm::vec4>(a))) * quatOf(std::get<glm::vec4>(b));
    return std::abs(rotationOf(d).w);
  }
  return std::visit(
      [&](const auto& av) -> double {
        using T = std::decay_t<decltype(av)>;
        const T& bv = std::get<T>(b);
        if constexpr (std::is_same_v<T, float>) return std::abs(av - bv);
        else if constexpr (std::is_same_v<T, glm::vec2> || std::is_same_v<T, glm::vec3>) return glm::length(av - bv);
        else if constexpr (std::is_same_v<T, std::vector<glm::vec2>> || std::is_same_v<T, std::vector<glm::vec3>>) {
          double most = av.size() == bv.size() ? 0.0 : 1e30;
          for (size_t i = 0; i < std::min(av.size(), bv.size()); ++i) most = std::max(most, double(glm::length(av[i] - bv[i])));
          return most;
        } else
          return 0.0;
      },
      a);
}

// The chaser's output plus the step from b to a, eased in by t.
x3d::FieldValue addStep(Space space, const x3d::FieldValue& out, const x3d::FieldValue& a, const x3d::FieldValue& b,
                        float t) {
  if (space == Space::Rotation) {
    glm::quat o = quatOf(std::get<glm::vec4>(out));
    glm::quat delta = glm::inverse(quatOf(std::get<glm::vec4>(b))) * quatOf(std::get<glm::vec4>(a));
    return slerpRotation(std::get<glm::vec4>(out), rotationOf(o * delta), t);
  }
  if (space == Space::Hsv) {
    const glm::vec3& o = std::get<glm::vec3>(out);
    return lerpHsv(o, o + std::get<glm::vec3>(a) - std::get<glm::vec3>(b), t);
  }
  return std::visit(
      [&](const auto& ov) -> x3d::FieldValue {
        using T = std::decay_t<decltype(ov)>;
        const T& av = std::get<T>(a);
        const T& bv = std::get<T>(b);
        if constexpr (std::is_same_v<T, float> || std::is_same_v<T, glm::vec2> || std::is_same_v<T, glm::vec3>) {
          return ov + (av - bv) * t;
        } else if constexpr (std::is_same_v<T, std::vector<glm::vec2>> || std::is_same_v<T, std::vector<glm::vec3>>) {
          T r = ov;
          for (size_t i = 0; i < std::min({r.size(), av.size(), bv.size()}); ++i) r[i] += (av[i] - bv[i]) * t;
          return r;
        } else {
          return ov;
        }
      },
      out);
}

// The node's fields by name (all followers have the same ones; their types differ).
struct Fields {
  x3d::Node& node;
  const x3d::FieldBinding* find(std::string_view name) const { return x3d::findField(*node.type, name); }
  x3d::FieldValue get(std::string_view name) const { return find(name)->get(node); }
  void set(std::string_view name, const x3d::FieldValue& v) const { find(name)->set(node, v); }
};

// Field values in and out of the follower's space (a colour's HSV).
x3d::FieldValue in(Space space, const x3d::FieldValue& v) {
  return space == Space::Hsv ? x3d::FieldValue(hsvFromRgb(std::get<glm::vec3>(v))) : v;
}
x3d::FieldValue out(Space space, const x3d::FieldValue& v) {
  return space == Space::Hsv ? x3d::FieldValue(rgbFromHsv(std::get<glm::vec3>(v))) : v;
}

void setValue(Fields& f, Space space, const x3d::FieldValue& v, const Sent& sent) {
  f.set("value_changed", out(space, v));
  sent("value_changed");
}

void setActive(Fields& f, bool active, const Sent& sent) {
  if (std::get<bool>(f.get("isActive")) == active) return;
  f.set("isActive", active);
  sent("isActive");
}

template <class N>
N& as(x3d::Node& node) {
  return static_cast<N&>(node);
}

// --- Dampers --------------------------------------------------------------------------------
int orderOf(x3d::Node& node) {
  return std::clamp(std::get<int32_t>(x3d::findField(*node.type, "order")->get(node)), 0, 5);
}
double damperTolerance(Fields& f) {
  float tolerance = std::get<float>(f.get("tolerance"));
  return tolerance < 0.0f ? 1e-4 : tolerance;
}

void stepDamper(Fields& f, Space space, FollowerRun& run, double dt, const Sent& sent) {
  std::vector<x3d::FieldValue>& buffer = run.buffer;
  const size_t order = buffer.size() - 1;
  const double tau = std::get<double>(f.get("tau"));
  if (tau > 0.0) {
    const float alpha = float(std::exp(-dt / tau));
    for (size_t i = 0; i < order; ++i) buffer[i + 1] = lerp(space, buffer[i], buffer[i + 1], alpha);
    setValue(f, space, buffer[order], sent);
    if (distance(space, buffer[order], buffer[0]) >= damperTolerance(f)) return;
  } else {
    setValue(f, space, buffer[0], sent);
    for (size_t i = 1; i < buffer.size(); ++i) buffer[i] = buffer[0];
    setActive(f, false, sent);
    return;
  }
  // Within the tolerance: it rests where it is (as X_ITE), a hair from the destination.
  for (size_t i = 1; i < order; ++i) buffer[i] = buffer[order];
  setActive(f, false, sent);
}

// --- Chasers --------------------------------------------------------------------------------
constexpr int kChaserBuffers = 60;
constexpr double kChaserTolerance = 1e-8;

double stepResponse(double t, double duration) {
  if (t <= 0.0) return 0.0;
  if (t >= duration) return 1.0;
  return 0.5 - 0.5 * std::cos(t / duration * M_PI);
}

// Moves the buffer on to `now`; the fraction of a buffer step left over.
double updateChaserBuffer(Space space, FollowerRun& run, double now, double stepTime) {
  std::vector<x3d::FieldValue>& buffer = run.buffer;
  const int n = int(buffer.size());
  double fraction = stepTime > 0.0 ? (now - run.bufferEndTime) / stepTime : double(n);
  if (fraction < 1.0) return fraction;
  const double whole = std::floor(fraction);
  fraction -= whole;
  if (whole < n) {
    const int seconds = int(whole);
    run.previous = buffer[size_t(n - seconds)];
    for (int i = n - 1; i >= seconds; --i) buffer[size_t(i)] = buffer[size_t(i - seconds)];
    for (int i = 0; i < seconds; ++i)
      buffer[size_t(i)] = lerp(space, run.destination, buffer[size_t(seconds)], float(i) / float(seconds));
  } else {
    run.previous = whole == n ? buffer[0] : run.destination;
    for (x3d::FieldValue& b : buffer) b = run.destination;
  }
  run.bufferEndTime += whole * stepTime;
  return fraction;
}

void stepChaser(Fields& f, Space space, FollowerRun& run, double now, const Sent& sent) {
  const double duration = std::get<double>(f.get("duration"));
  const double stepTime = duration / kChaserBuffers;
  const double fraction = updateChaserBuffer(space, run, now, stepTime);
  const std::vector<x3d::FieldValue>& buffer = run.buffer;
  const int n = int(buffer.size());
  x3d::FieldValue output =
      lerp(space, run.previous, buffer[size_t(n - 1)], float(stepResponse((n - 1 + fraction) * stepTime, duration)));
  for (int i = n - 2; i >= 0; --i)
    output = addStep(space, output, buffer[size_t(i)], buffer[size_t(i + 1)],
                     float(stepResponse((i + fraction) * stepTime, duration)));
  setValue(f, space, output, sent);
  if (distance(space, output, run.destination) < kChaserTolerance) setActive(f, false, sent);
}

size_t numbersIn(const x3d::FieldValue& v) {
  return std::visit(
      [](const auto& x) -> size_t {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::vector<glm::vec2>>) return x.size() * 2;
        else if constexpr (std::is_same_v<T, std::vector<glm::vec3>>) return x.size() * 3;
        else return 4;
      },
      v);
}

size_t buffersOf(x3d::Node& node) { return x3d::isDamper(node.kind) ? size_t(orderOf(node)) + 1 : size_t(kChaserBuffers); }

bool tooBig(x3d::Node& node, const x3d::FieldValue& v) { return numbersIn(v) * buffersOf(node) > kMaxFollowerNumbers; }

}  // namespace

std::string followerTooBig(x3d::Node& node) {
  Fields f{node};
  size_t most = std::max(numbersIn(f.get("initialValue")), numbersIn(f.get("initialDestination")));
  if (most * buffersOf(node) <= kMaxFollowerNumbers) return "";
  return "<" + std::string(node.typeName) + "> follows " + std::to_string(most) + " numbers in " +
         std::to_string(buffersOf(node)) + " buffers, more than " + std::to_string(kMaxFollowerNumbers) +
         " in all: it jumps to each destination at once";
}

FollowerRun startFollower(x3d::Node& node, const Sent& sent) {
  Fields f{node};
  const Space space = spaceOf(node.kind);
  const x3d::FieldValue value = in(space, f.get("initialValue"));
  const x3d::FieldValue destination = in(space, f.get("initialDestination"));
  FollowerRun run;
  const bool damper = x3d::isDamper(node.kind);
  run.buffer.assign(damper ? size_t(orderOf(node)) + 1 : size_t(kChaserBuffers), value);
  run.buffer[0] = destination;
  run.previous = value;
  run.destination = destination;
  run.bufferEndTime = 0.0;
  run.jumps = tooBig(node, value) || tooBig(node, destination);
  if (run.jumps) run.buffer.resize(1);  // only the destination is kept
  const double tolerance = damper ? damperTolerance(f) : kChaserTolerance;
  if (run.jumps || distance(space, destination, value) < tolerance) {
    setValue(f, space, destination, sent);
  } else {
    setValue(f, space, value, sent);
    setActive(f, true, sent);
  }
  return run;
}

void stepFollower(x3d::Node& node, FollowerRun& run, double now, double dt, const Sent& sent) {
  Fields f{node};
  if (run.jumps || !std::get<bool>(f.get("isActive"))) return;
  if (x3d::isDamper(node.kind)) stepDamper(f, spaceOf(node.kind), run, dt, sent);
  else stepChaser(f, spaceOf(node.kind), run, now, sent);
}

void followerInput(x3d::Node& node, FollowerRun& run, std::string_view input, double now, const Sent& sent) {
  if (input != "set_destination" && input != "set_value") return;  // tau, tolerance: read at each step
  if (run.buffer.empty()) run = startFollower(node, sent);
  Fields f{node};
  const Space space = spaceOf(node.kind);
  const bool active = std::get<bool>(f.get("isActive"));
  const x3d::FieldValue arrived = in(space, f.get(input));
  if (run.jumps || tooBig(node, arrived)) {  // too big to follow: straight there
    run.jumps = true;
    run.buffer.assign(1, arrived);
    run.destination = arrived;
    setValue(f, space, arrived, sent);
    setActive(f, false, sent);
    return;
  }
  if (input == "set_destination") {
    x3d::FieldValue d = in(space, f.get("set_destination"));
    if (x3d::isDamper(node.kind)) {
      run.buffer[0] = d;
    } else {
      run.destination = d;
      if (!active) run.bufferEndTime = now;
    }
    setActive(f, true, sent);
  } else if (input == "set_value") {
    x3d::FieldValue v = in(space, f.get("set_value"));
    if (x3d::isDamper(node.kind)) {
      for (size_t i = 1; i < run.buffer.size(); ++i) run.buffer[i] = v;
    } else {
      if (!active) run.bufferEndTime = now;
      for (x3d::FieldValue& b : run.buffer) b = v;
      run.previous = v;
    }
    setValue(f, space, v, sent);
    setActive(f, true, sent);
  }
}

}  // namespace scene
