// What the event utility nodes do when an event arrives (ISO/IEC 19775-1, 30): BooleanFilter,
// BooleanToggle, BooleanTrigger, IntegerTrigger, TimeTrigger, BooleanSequencer and
// IntegerSequencer. The event cascade (event_cascade.h) calls reactToEvent() after it set the
// input field; the node sets its outputs and names each one, and the cascade sends it on.
#pragma once
#include <functional>
#include <string_view>

#include "x3d/nodes_animation.h"

namespace scene {

// `input` is the field that just received an event (its value already set on the node), `now`
// the event's timestamp. Calls sent(name) for each output set. False if `node` is not an event
// utility.
bool reactToEvent(x3d::Node& node, std::string_view input, double now,
                  const std::function<void(std::string_view output)>& sent);

}  // namespace scene
