#include "x3d/units.h"

#include <charconv>
#include <cstring>

namespace x3d::detail {
namespace {

struct NamedFields {
  std::string_view node;
  std::initializer_list<std::string_view> fields;
};

// The fields that are lengths, by node type (a field's name alone does not say: a
// TextureTransform's translation is in texture space, an OrthoViewpoint's fieldOfView is a
// length where a Viewpoint's is an angle).
const NamedFields kLengths[] = {
    {"Transform", {"translation", "center"}},
    {"Coordinate", {"point"}},
    {"Box", {"size"}},
    {"Sphere", {"radius"}},
    {"Cone", {"bottomRadius", "height"}},
    {"Cylinder", {"radius", "height"}},
    {"ElevationGrid", {"height", "xSpacing", "zSpacing"}},
    {"Extrusion", {"crossSection", "spine"}},
    {"Polyline2D", {"lineSegments"}},
    {"Polypoint2D", {"point"}},
    {"Circle2D", {"radius"}},
    {"Arc2D", {"radius"}},
    {"ArcClose2D", {"radius"}},
    {"Disk2D", {"innerRadius", "outerRadius"}},
    {"Rectangle2D", {"size"}},
    {"TriangleSet2D", {"vertices"}},
    {"Viewpoint", {"position", "centerOfRotation"}},
    {"OrthoViewpoint", {"position", "centerOfRotation", "fieldOfView"}},
    {"NavigationInfo", {"avatarSize", "visibilityLimit"}},
    {"Fog", {"visibilityRange"}},
    {"PointLight", {"location", "radius"}},
    {"SpotLight", {"location", "radius"}},
    {"FontStyle", {"size"}},
    {"Text", {"length", "maxExtent"}},
    {"LOD", {"center", "range"}},
    {"PlaneSensor", {"minPosition", "maxPosition", "offset"}},
    {"PositionInterpolator", {"keyValue"}},
    {"CoordinateInterpolator", {"keyValue"}},
};

// Angles that are not part of a rotation (every SFRotation and MFRotation is: its fourth number).
const NamedFields kAngles[] = {
    {"Viewpoint", {"fieldOfView"}},
    {"IndexedFaceSet", {"creaseAngle"}},
    {"ElevationGrid", {"creaseAngle"}},
    {"Extrusion", {"creaseAngle"}},
    {"Background", {"skyAngle", "groundAngle"}},
    {"TextureBackground", {"skyAngle", "groundAngle"}},
    {"SpotLight", {"beamWidth", "cutOffAngle"}},
    {"Arc2D", {"startAngle", "endAngle"}},
    {"ArcClose2D", {"startAngle", "endAngle"}},
    {"TextureTransform", {"rotation"}},
    {"CylinderSensor", {"diskAngle", "minAngle", "maxAngle", "offset"}},
};

bool listed(const NamedFields* table, size_t n, std::string_view node, std::string_view field) {
  for (size_t i = 0; i < n; ++i)
    if (table[i].node == node)
      for (std::string_view f : table[i].fields)
        if (f == field) return true;
  return false;
}

bool separator(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == ','; }

}  // namespace

UnitRule unitRule(std::string_view nodeType, const FieldBinding& field) {
  if (field.type == FieldType::SFRotation || field.type == FieldType::MFRotation)
    return {UnitScope::EveryFourth, true};
  if (listed(kAngles, std::size(kAngles), nodeType, field.name)) return {UnitScope::Every, true};
  if (listed(kLengths, std::size(kLengths), nodeType, field.name)) return {UnitScope::Every, false};
  return {};
}

bool toDefaultUnits(std::string_view text, const UnitRule& rule, const Units& units, std::string& out) {
  const double factor = rule.angle ? units.angle : units.length;
  if (rule.scope == UnitScope::None || factor == 1.0) return false;
  out.clear();
  out.reserve(text.size() + text.size() / 4);
  size_t index = 0;  // of the number, for EveryFourth
  for (size_t i = 0; i < text.size();) {
    if (separator(text[i])) {
      ++i;
      continue;
    }
    size_t end = i;
    while (end < text.size() && !separator(text[end])) ++end;
    std::string_view word = text.substr(i, end - i);
    double value = 0;
    std::string_view digits = word.starts_with('+') ? word.substr(1) : word;  // from_chars takes no '+'
    auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    const bool scaled = rule.scope == UnitScope::Every || index % 4 == 3;
    if (!out.empty()) out += ' ';
    if (ec == std::errc() && ptr == digits.data() + digits.size() && scaled) {
      char buffer[32];
      auto written = std::to_chars(buffer, buffer + sizeof buffer, value * factor);
      out.append(buffer, written.ptr);
    } else {
      out.append(word);  // not a number: the field's own parser says what is wrong with it
    }
    ++index;
    i = end;
  }
  return true;
}

}  // namespace x3d::detail
