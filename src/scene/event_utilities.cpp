#include "scene/event_utilities.h"

#include <algorithm>

namespace scene {
namespace {

// 30.3.1: the key interval the fraction falls in picks a keyValue (a step function, no
// interpolation); below the first key the first value, from the last key on the last value.
// As X_ITE: an event only when the chosen value changes index, so a TimeSensor's fraction
// every frame does not repeat the same value. Sizes that differ use what pairs up.
void sequenceFraction(x3d::SequencerNode& s, const std::function<void(int64_t)>& choose) {
  const std::vector<float>& key = s.key;
  if (key.empty()) return;
  const int64_t size = int64_t(s.keyValue.size());
  int64_t i = 0;
  if (key.size() == 1 || s.set_fraction <= key.front()) i = 0;
  else if (s.set_fraction >= key.back()) i = size - 1;
  else i = int64_t(std::upper_bound(key.begin(), key.end(), s.set_fraction) - key.begin()) - 1;
  if (i != s.index && i >= 0 && i < size) choose(i);
}

bool sequence(x3d::SequencerNode& s, std::string_view input, const std::function<void(int64_t)>& choose) {
  const int64_t size = int64_t(s.keyValue.size());
  if (input == "set_fraction") {
    sequenceFraction(s, choose);
  } else if (input == "next" && s.next && size > 0) {  // 30.3.1: next and previous wrap around
    choose(s.index >= size - 1 ? 0 : s.index + 1);
  } else if (input == "previous" && s.previous && size > 0) {
    choose(s.index <= 0 ? size - 1 : s.index - 1);
  }
  return true;
}

}  // namespace

bool reactToEvent(x3d::Node& node, std::string_view input, double now,
                  const std::function<void(std::string_view output)>& sent) {
  switch (node.kind) {
    case x3d::NodeKind::BooleanFilter: {  // 30.4.1
      auto& f = static_cast<x3d::BooleanFilter&>(node);
      if (input != "set_boolean") return true;
      if (f.set_boolean) f.inputTrue = true, sent("inputTrue");
      else f.inputFalse = false, sent("inputFalse");
      f.inputNegate = !f.set_boolean;
      sent("inputNegate");
      return true;
    }
    case x3d::NodeKind::BooleanToggle: {  // 30.4.3: TRUE flips the toggle, FALSE is ignored
      auto& t = static_cast<x3d::BooleanToggle&>(node);
      if (input == "set_boolean" && t.set_boolean) t.toggle = !t.toggle, sent("toggle");
      return true;
    }
    case x3d::NodeKind::BooleanTrigger:  // 30.4.4: any time in, TRUE out
      if (input == "set_triggerTime") static_cast<x3d::BooleanTrigger&>(node).triggerTrue = true, sent("triggerTrue");
      return true;
    case x3d::NodeKind::IntegerTrigger: {  // 30.4.6: any boolean in (TRUE or FALSE, as X_ITE), integerKey out
      auto& t = static_cast<x3d::IntegerTrigger&>(node);
      if (input == "set_boolean") t.triggerValue = t.integerKey, sent("triggerValue");
      return true;
    }
    case x3d::NodeKind::TimeTrigger:  // 30.4.7: any boolean in, the event's timestamp out
      if (input == "set_boolean") static_cast<x3d::TimeTrigger&>(node).triggerTime = now, sent("triggerTime");
      return true;
    case x3d::NodeKind::BooleanSequencer: {  // 30.4.2
      auto& s = static_cast<x3d::BooleanSequencer&>(node);
      return sequence(s, input, [&](int64_t i) {
        s.index = i;
        s.value_changed = s.keyValue[size_t(i)] != 0;
        sent("value_changed");
      });
    }
    case x3d::NodeKind::IntegerSequencer: {  // 30.4.5
      auto& s = static_cast<x3d::IntegerSequencer&>(node);
      return sequence(s, input, [&](int64_t i) {
        s.index = i;
        s.value_changed = s.keyValue[size_t(i)];
        sent("value_changed");
      });
    }
    default: return false;
  }
}

}  // namespace scene
