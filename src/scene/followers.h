// The followers (ISO/IEC 19775-1, 39): dampers and chasers, whose value_changed moves towards
// set_destination over time. The stepped event runtime (animation.h) starts each at the
// world's start, steps it before each timestamp's cascade (a browser's prepareEvents) and
// hands it its input events. The algorithms are the spec's, as X_ITE runs them: a damper is
// `order` first-order filters in a row (alpha = exp(-dt / tau)); a chaser sums 60 buffered
// steps of its destination, each eased in by a half cosine over `duration`.
#pragma once
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "x3d/node_types.h"
#include "x3d/nodes.h"

namespace scene {

// A follower's state between timestamps. Values are held as the field's type; a colour as
// HSV (hue in turns), in which colour followers interpolate.
struct FollowerRun {
  std::vector<x3d::FieldValue> buffer;
  x3d::FieldValue previous, destination;  // chasers
  double bufferEndTime = 0.0;             // chasers
  bool jumps = false;                     // too big to follow (kMaxFollowerNumbers): jumps to its destination
};

// A follower steps every number of every buffer at each timestamp: one whose values times its
// buffers (60 for a chaser, order + 1 for a damper) hold more numbers than this jumps to each
// destination at once instead, with a warning (followerTooBig) when the scene is prepared.
inline constexpr size_t kMaxFollowerNumbers = 1'000'000;
// The warning for a follower too big to follow, or "".
std::string followerTooBig(x3d::Node& node);

using Sent = std::function<void(std::string_view output)>;

// At the world's start (time 0): the buffers from initialValue and initialDestination, and the
// first value_changed (sent).
FollowerRun startFollower(x3d::Node& node, const Sent& sent);
// Before the cascade of timestamp `now`, `dt` after the previous one: an active follower moves.
void stepFollower(x3d::Node& node, FollowerRun& run, double now, double dt, const Sent& sent);
// An input event (set_destination or set_value), already set on the node, at `now`.
void followerInput(x3d::Node& node, FollowerRun& run, std::string_view input, double now, const Sent& sent);

}  // namespace scene
