// Node type tables by family: time and interpolation, Text, grouping nodes and Inline, and the
// nodes with nothing to draw (node_types.cpp has the rest and the lookup).
#include "x3d/node_bindings.h"

namespace x3d::node_tables {

// --- Time and interpolation -------------------------------------------------------------------
std::vector<FieldBinding> timeSensorFields() {
  return {field("cycleInterval", &TimeSensor::cycleInterval), field("enabled", &TimeSensor::enabled),
          field("loop", &TimeSensor::loop), field("startTime", &TimeSensor::startTime),
          field("stopTime", &TimeSensor::stopTime), field("pauseTime", &TimeSensor::pauseTime),
          field("resumeTime", &TimeSensor::resumeTime),
          outputOnly("cycleTime", &TimeSensor::cycleTime),
          outputOnly("elapsedTime", &TimeSensor::elapsedTime),
          outputOnly("fraction_changed", &TimeSensor::fraction_changed),
          outputOnly("isActive", &TimeSensor::isActive),
          outputOnly("isPaused", &TimeSensor::isPaused), outputOnly("time", &TimeSensor::time)};
}

std::vector<FieldBinding> interpolatorFields() {
  return {field("key", &InterpolatorNode::key),
          inputOnly("set_fraction", &InterpolatorNode::set_fraction)};
}
// `one` is the X3D type of one value (value_changed), `many` that of keyValue.
template <class I>
std::vector<FieldBinding> keyedFields(FieldType one, FieldType many) {
  return concat(interpolatorFields(), {field("keyValue", &I::keyValue, many),
                                       outputOnly("value_changed", &I::value_changed, one)});
}
template <class I>
std::vector<FieldBinding> arrayFields(FieldType many) {
  return concat(interpolatorFields(), {field("keyValue", &I::keyValue, many),
                                       outputOnly("value_changed", &I::value_changed, many)});
}
template <class I>
std::vector<FieldBinding> splineFields(FieldType one, FieldType many) {
  return concat(keyedFields<I>(one, many),
                {field("closed", &I::closed), field("keyVelocity", &I::keyVelocity, many),
                 field("normalizeVelocity", &I::normalizeVelocity)});
}

std::vector<NodeType> animationTypes() {
  using F = FieldType;
  return {
      {"TimeSensor", "children", creator<TimeSensor>(), timeSensorFields(), {}, {"description"}},
      {"ScalarInterpolator", "children", creator<ScalarInterpolator>(),
       keyedFields<ScalarInterpolator>(F::SFFloat, F::MFFloat), {}, {}},
      {"PositionInterpolator", "children", creator<PositionInterpolator>(),
       keyedFields<PositionInterpolator>(F::SFVec3f, F::MFVec3f), {}, {}},
      {"PositionInterpolator2D", "children", creator<PositionInterpolator2D>(),
       keyedFields<PositionInterpolator2D>(F::SFVec2f, F::MFVec2f), {}, {}},
      {"ColorInterpolator", "children", creator<ColorInterpolator>(),
       keyedFields<ColorInterpolator>(F::SFColor, F::MFColor), {}, {}},
      {"OrientationInterpolator", "children", creator<OrientationInterpolator>(),
       keyedFields<OrientationInterpolator>(F::SFRotation, F::MFRotation), {}, {}},
      {"CoordinateInterpolator", "children", creator<CoordinateInterpolator>(),
       arrayFields<CoordinateInterpolator>(F::MFVec3f), {}, {}},
      {"CoordinateInterpolator2D", "children", creator<CoordinateInterpolator2D>(),
       arrayFields<CoordinateInterpolator2D>(F::MFVec2f), {}, {}},
      {"NormalInterpolator", "children", creator<NormalInterpolator>(),
       arrayFields<NormalInterpolator>(F::MFVec3f), {}, {}},
      {"SplinePositionInterpolator", "children", creator<SplinePositionInterpolator>(),
       splineFields<SplinePositionInterpolator>(F::SFVec3f, F::MFVec3f), {}, {}},
      {"SplinePositionInterpolator2D", "children", creator<SplinePositionInterpolator2D>(),
       splineFields<SplinePositionInterpolator2D>(F::SFVec2f, F::MFVec2f), {}, {}},
      {"SplineScalarInterpolator", "children", creator<SplineScalarInterpolator>(),
       splineFields<SplineScalarInterpolator>(F::SFFloat, F::MFFloat), {}, {}},
  };
}

// --- Event utilities (30) ---------------------------------------------------------------------
// MFBool is a vector of int32_t 0 and 1 with its own parser: not an MFInt32 to ROUTEs.
inline FieldBinding boolsField(std::string_view name, std::vector<int32_t> SequencerNode::*member) {
  FieldBinding b = field(name, member, FieldType::MFBool);
  b.parse = [member](Node& node, std::string_view text) {
    return parseBools(text, static_cast<SequencerNode&>(node).*member);
  };
  return b;
}

std::vector<FieldBinding> sequencerFields() {
  return {field("key", &SequencerNode::key), inputOnly("set_fraction", &SequencerNode::set_fraction),
          inputOnly("next", &SequencerNode::next), inputOnly("previous", &SequencerNode::previous)};
}

// --- Environmental sensors (22.4) --------------------------------------------------------------
template <class S>
std::vector<FieldBinding> environmentSensorFields() {
  return {field("enabled", &S::enabled), field("center", &S::center), field("size", &S::size),
          outputOnly("isActive", &S::isActive), outputOnly("enterTime", &S::enterTime),
          outputOnly("exitTime", &S::exitTime)};
}

// --- Pointing device sensors (20.3) ------------------------------------------------------------
template <class S>
std::vector<FieldBinding> pointingSensorFields() {
  return {field("enabled", &S::enabled), outputOnly("isOver", &S::isOver), outputOnly("isActive", &S::isActive)};
}
template <class S>
std::vector<FieldBinding> dragSensorFields() {
  return concat(pointingSensorFields<S>(), {field("autoOffset", &S::autoOffset),
                                            outputOnly("trackPoint_changed", &S::trackPoint_changed)});
}

std::vector<NodeType> environmentSensorTypes() {
  using F = FieldType;
  return {
      {"ProximitySensor", "children", creator<ProximitySensor>(),
       concat(environmentSensorFields<ProximitySensor>(),
              {outputOnly("position_changed", &ProximitySensor::position_changed),
               outputOnly("orientation_changed", &ProximitySensor::orientation_changed, F::SFRotation),
               outputOnly("centerOfRotation_changed", &ProximitySensor::centerOfRotation_changed)}),
       {}, {"description"}},
      {"TransformSensor", "children", creator<TransformSensor>(),
       concat(environmentSensorFields<TransformSensor>(),
              {outputOnly("position_changed", &TransformSensor::position_changed),
               outputOnly("orientation_changed", &TransformSensor::orientation_changed, F::SFRotation)}),
       {singleNode("targetObject", &TransformSensor::targetObject)}, {"description"}},
      {"VisibilitySensor", "children", creator<VisibilitySensor>(), environmentSensorFields<VisibilitySensor>(),
       {}, {"description"}},
      // 20.4 (pointing device sensors, kept with these: both are stepped by the runtime)
      {"TouchSensor", "children", creator<TouchSensor>(),
       concat(pointingSensorFields<TouchSensor>(),
              {outputOnly("touchTime", &TouchSensor::touchTime),
               outputOnly("hitPoint_changed", &TouchSensor::hitPoint_changed),
               outputOnly("hitNormal_changed", &TouchSensor::hitNormal_changed),
               outputOnly("hitTexCoord_changed", &TouchSensor::hitTexCoord_changed)}),
       {}, {"description"}},
      {"PlaneSensor", "children", creator<PlaneSensor>(),
       concat(dragSensorFields<PlaneSensor>(),
              {field("axisRotation", &PlaneSensor::axisRotation, F::SFRotation),
               field("minPosition", &PlaneSensor::minPosition), field("maxPosition", &PlaneSensor::maxPosition),
               field("offset", &PlaneSensor::offset),
               outputOnly("translation_changed", &PlaneSensor::translation_changed)}),
       {}, {"description"}},
      {"CylinderSensor", "children", creator<CylinderSensor>(),
       concat(dragSensorFields<CylinderSensor>(),
              {field("axisRotation", &CylinderSensor::axisRotation, F::SFRotation),
               field("diskAngle", &CylinderSensor::diskAngle), field("minAngle", &CylinderSensor::minAngle),
               field("maxAngle", &CylinderSensor::maxAngle), field("offset", &CylinderSensor::offset),
               outputOnly("rotation_changed", &CylinderSensor::rotation_changed, F::SFRotation)}),
       {}, {"description"}},
      // 21.4 (key device sensors)
      {"KeySensor", "children", creator<KeySensor>(),
       {field("enabled", &KeySensor::enabled), outputOnly("isActive", &KeySensor::isActive),
        outputOnly("actionKeyPress", &KeySensor::actionKeyPress),
        outputOnly("actionKeyRelease", &KeySensor::actionKeyRelease), outputOnly("altKey", &KeySensor::altKey),
        outputOnly("controlKey", &KeySensor::controlKey), outputOnly("shiftKey", &KeySensor::shiftKey),
        outputOnly("keyPress", &KeySensor::keyPress), outputOnly("keyRelease", &KeySensor::keyRelease)},
       {}, {"description"}},
      {"StringSensor", "children", creator<StringSensor>(),
       {field("enabled", &StringSensor::enabled), field("deletionAllowed", &StringSensor::deletionAllowed),
        outputOnly("isActive", &StringSensor::isActive), outputOnly("enteredText", &StringSensor::enteredText),
        outputOnly("finalText", &StringSensor::finalText)},
       {}, {"description"}},
      {"SphereSensor", "children", creator<SphereSensor>(),
       concat(dragSensorFields<SphereSensor>(),
              {field("offset", &SphereSensor::offset, F::SFRotation),
               outputOnly("rotation_changed", &SphereSensor::rotation_changed, F::SFRotation)}),
       {}, {"description"}},
  };
}

std::vector<NodeType> eventUtilityTypes() {
  using F = FieldType;
  return {
      {"BooleanFilter", "children", creator<BooleanFilter>(),
       {inputOnly("set_boolean", &BooleanFilter::set_boolean), outputOnly("inputFalse", &BooleanFilter::inputFalse),
        outputOnly("inputTrue", &BooleanFilter::inputTrue), outputOnly("inputNegate", &BooleanFilter::inputNegate)},
       {}, {}},
      {"BooleanToggle", "children", creator<BooleanToggle>(),
       {inputOnly("set_boolean", &BooleanToggle::set_boolean), field("toggle", &BooleanToggle::toggle)}, {}, {}},
      {"BooleanTrigger", "children", creator<BooleanTrigger>(),
       {inputOnly("set_triggerTime", &BooleanTrigger::set_triggerTime),
        outputOnly("triggerTrue", &BooleanTrigger::triggerTrue)},
       {}, {}},
      {"IntegerTrigger", "children", creator<IntegerTrigger>(),
       {inputOnly("set_boolean", &IntegerTrigger::set_boolean), field("integerKey", &IntegerTrigger::integerKey),
        outputOnly("triggerValue", &IntegerTrigger::triggerValue)},
       {}, {}},
      {"TimeTrigger", "children", creator<TimeTrigger>(),
       {inputOnly("set_boolean", &TimeTrigger::set_boolean), outputOnly("triggerTime", &TimeTrigger::triggerTime)},
       {}, {}},
      {"BooleanSequencer", "children", creator<BooleanSequencer>(),
       concat(sequencerFields(), {boolsField("keyValue", &SequencerNode::keyValue),
                                  outputOnly("value_changed", &BooleanSequencer::value_changed)}),
       {}, {}},
      {"IntegerSequencer", "children", creator<IntegerSequencer>(),
       concat(sequencerFields(), {field("keyValue", &SequencerNode::keyValue, F::MFInt32),
                                  outputOnly("value_changed", &IntegerSequencer::value_changed)}),
       {}, {}},
  };
}

// --- Followers (39) ---------------------------------------------------------------------------
template <class N, class T>
std::vector<FieldBinding> followerFields(FieldType type) {
  using F = FollowerNode<T>;
  return {field("initialDestination", &F::initialDestination, type, Access::InitializeOnly),
          field("initialValue", &F::initialValue, type, Access::InitializeOnly),
          inputOnly("set_destination", &F::set_destination, type), inputOnly("set_value", &F::set_value, type),
          outputOnly("value_changed", &F::value_changed, type), outputOnly("isActive", &F::isActive)};
}
template <class N, class T>
NodeType damper(std::string_view name, FieldType type) {
  using D = DamperNode<T>;
  return {name, "children", creator<N>(),
          concat(followerFields<N, T>(type), {field("order", &D::order, FieldType::SFInt32, Access::InitializeOnly),
                                              field("tau", &D::tau), field("tolerance", &D::tolerance)}),
          {}, {}};
}
template <class N, class T>
NodeType chaser(std::string_view name, FieldType type) {
  using C = ChaserNode<T>;
  return {name, "children", creator<N>(),
          concat(followerFields<N, T>(type), {field("duration", &C::duration, FieldType::SFTime, Access::InitializeOnly)}),
          {}, {}};
}

std::vector<NodeType> followerTypes() {
  using F = FieldType;
  using V2 = glm::vec2;
  using V3 = glm::vec3;
  return {
      damper<ColorDamper, V3>("ColorDamper", F::SFColor),
      damper<CoordinateDamper, std::vector<V3>>("CoordinateDamper", F::MFVec3f),
      damper<OrientationDamper, glm::vec4>("OrientationDamper", F::SFRotation),
      damper<PositionDamper, V3>("PositionDamper", F::SFVec3f),
      damper<PositionDamper2D, V2>("PositionDamper2D", F::SFVec2f),
      damper<ScalarDamper, float>("ScalarDamper", F::SFFloat),
      damper<TexCoordDamper2D, std::vector<V2>>("TexCoordDamper2D", F::MFVec2f),
      chaser<ColorChaser, V3>("ColorChaser", F::SFColor),
      chaser<CoordinateChaser, std::vector<V3>>("CoordinateChaser", F::MFVec3f),
      chaser<OrientationChaser, glm::vec4>("OrientationChaser", F::SFRotation),
      chaser<PositionChaser, V3>("PositionChaser", F::SFVec3f),
      chaser<PositionChaser2D, V2>("PositionChaser2D", F::SFVec2f),
      chaser<ScalarChaser, float>("ScalarChaser", F::SFFloat),
      chaser<TexCoordChaser2D, std::vector<V2>>("TexCoordChaser2D", F::MFVec2f),
  };
}

// --- Text -------------------------------------------------------------------------------------
std::vector<NodeType> textTypes() {
  return {
      {"Text", "geometry", creator<Text>(),
       {field("string", &Text::string), field("length", &Text::length),
        field("maxExtent", &Text::maxExtent), field("solid", &GeometryNode::solid)},
       {singleNode("fontStyle", &Text::fontStyle)},
       // Outputs X3D computes for scripts; nothing in the picture.
       {"lineBounds", "origin", "textBounds"}},
      {"FontStyle", "fontStyle", creator<FontStyle>(),
       {field("family", &FontStyle::family), field("justify", &FontStyle::justify),
        field("style", &FontStyle::style), field("language", &FontStyle::language),
        field("size", &FontStyle::size), field("spacing", &FontStyle::spacing),
        field("horizontal", &FontStyle::horizontal), field("leftToRight", &FontStyle::leftToRight),
        field("topToBottom", &FontStyle::topToBottom)},
       {}, {}},
  };
}

// --- Grouping nodes and Inline (nodes_grouping.h) ----------------------------------------------
// A single-node slot that fills children, for CADFace's `shape`.
SlotBinding shapeSlot() {
  return {"shape",
          [](Node& node, const NodePtr& child) {
            static_cast<GroupingNode&>(node).children = {child};
            return true;
          },
          [](const Node& node) { return static_cast<const GroupingNode&>(node).children; },
          [](Node& node) { static_cast<GroupingNode&>(node).children.clear(); }};
}
// VRML's name for a group's children (Switch `choice`, LOD `level`), still met in old files.
SlotBinding childrenSlotNamed(std::string_view name) {
  SlotBinding s = childrenSlot();
  s.name = name;
  return s;
}

std::vector<NodeType> groupingTypes() {
  const std::vector<std::string_view> kBounds = kBoundsFields;
  auto with = [&](std::vector<std::string_view> more) {
    more.insert(more.end(), kBounds.begin(), kBounds.end());
    return more;
  };
  // Inline's children come from its file, never from XML children: the slot refuses them.
  SlotBinding inlineChildren = childrenSlot();
  inlineChildren.assign = [](Node&, const NodePtr&) { return false; };
  return {
      {"Collision", "children", creator<Collision>(), {},
       {childrenSlot(), singleNode("proxy", &Collision::proxy)}, with({"enabled"})},
      {"Anchor", "children", creator<Anchor>(),
       {field("url", &Anchor::url), field("description", &Anchor::description),
        field("parameter", &Anchor::parameter)},
       {childrenSlot()}, with({"autoRefresh", "autoRefreshTimeLimit", "load"})},
      {"StaticGroup", "children", creator<StaticGroup>(), {}, {childrenSlot()}, kBounds},
      // 23.4.6: its Viewpoints (and ViewpointGroups) are the scene's, bound and listed as any
      // other; the menu it describes and its proximity box (center, size) are not used.
      {"ViewpointGroup", "children", creator<Group>(), {}, {childrenSlot()},
       {"center", "description", "displayed", "retainUserOffsets", "size"}},
      {"Switch", "children", creator<Switch>(), {field("whichChoice", &Switch::whichChoice)},
       {childrenSlot(), childrenSlotNamed("choice")}, kBounds},
      {"LOD", "children", creator<LOD>(),
       {field("center", &LOD::center, FieldType::SFVec3f, Access::InitializeOnly),
        field("range", &LOD::range, FieldType::MFFloat, Access::InitializeOnly),
        field("forceTransitions", &LOD::forceTransitions, FieldType::SFBool,
              Access::InitializeOnly)},
       {childrenSlot(), childrenSlotNamed("level")}, kBounds},
      {"Billboard", "children", creator<Billboard>(),
       {field("axisOfRotation", &Billboard::axisOfRotation)}, {childrenSlot()}, kBounds},
      {"CADAssembly", "children", creator<CADAssembly>(), {}, {childrenSlot()}, with({"name"})},
      {"CADLayer", "children", creator<CADLayer>(), {}, {childrenSlot()}, with({"name", "visible"})},
      {"CADPart", "children", creator<CADPart>(), transformFields(), {childrenSlot()},
       with({"name"})},
      // Files often leave a Shape in CADFace at its default containerField, children.
      {"CADFace", "children", creator<CADFace>(), {}, {shapeSlot(), childrenSlot()}, with({"name"})},
      // url and load are inputOutput as X3D has them, so ROUTEs to them are valid; the file
      // is read once while parsing, and an event changes nothing.
      {"Inline", "children", creator<Inline>(),
       {field("url", &Inline::url, FieldType::MFString), field("load", &Inline::load)},
       {inlineChildren}, with({"description", "autoRefresh", "autoRefreshTimeLimit"})},
  };
}

// LayerSet.layers: Layers only (a LayoutLayer is a type vkx3d does not have yet).
SlotBinding layersSlot() {
  return {"layers",
          [](Node& node, const NodePtr& child) {
            auto layer = std::dynamic_pointer_cast<Layer>(child);
            if (!layer) return false;
            static_cast<LayerSet&>(node).layers.push_back(layer);
            return true;
          },
          [](const Node& node) {
            const auto& layers = static_cast<const LayerSet&>(node).layers;
            return std::vector<NodePtr>(layers.begin(), layers.end());
          },
          [](Node& node) { static_cast<LayerSet&>(node).layers.clear(); }};
}

std::vector<NodeType> layeringTypes() {
  return {
      // A LayerSet's containerField is children: it is one of the root nodes.
      {"LayerSet", "children", creator<LayerSet>(),
       {field("activeLayer", &LayerSet::activeLayer), field("order", &LayerSet::order)},
       {layersSlot()}, {}},
      {"Layer", "layers", creator<Layer>(),
       {field("isPickable", &Layer::isPickable), field("pickable", &Layer::isPickable),
        field("visible", &Layer::visible)},
       {childrenSlot(), singleNode("viewport", &Layer::viewport)}, {"objectType", "pointerEvents"}},
      {"Viewport", "viewport", creator<Viewport>(),
       {field("clipBoundary", &Viewport::clipBoundary)}, {childrenSlot()},
       {"visible", "bboxDisplay", "bboxSize", "bboxCenter"}},
  };
}

// Nodes with nothing to draw: accepted without a word (7 Metadata; 16 Sound).
std::vector<NodeType> noPictureTypes() {
  std::vector<NodeType> out;
  auto add = [&](std::string_view name, std::string_view container) {
    NodeType t{name, container, creator<Node>(), {}, {}, {}};
    t.noPicture = true;
    out.push_back(std::move(t));
  };
  for (std::string_view name : {"MetadataBoolean", "MetadataDouble", "MetadataFloat",
                                "MetadataInteger", "MetadataSet", "MetadataString"})
    add(name, "metadata");
  for (std::string_view name :
       {"Sound", "SpatialSound"})
    add(name, "children");
  add("AudioClip", "source");
  return out;
}

}  // namespace x3d::node_tables
