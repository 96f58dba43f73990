// UNIT statements (ISO/IEC 19775-1, 4.3.6): a file may give its angles, lengths, masses and
// forces in units of its own ("UNIT angle degree 0.0174532925199433"); every value of that
// category in the file is then multiplied by the conversion factor to reach X3D's default
// units (radians, metres). The factor belongs to the file that states it: each file, and each
// prototype's body (its declaring file's units), is read with its own.
#pragma once
#include <string>
#include <string_view>

#include "x3d/node_types.h"

namespace x3d::detail {

struct Units {
  double length = 1.0;
  double angle = 1.0;
  bool any() const { return length != 1.0 || angle != 1.0; }
};

// Which numbers of a field a unit category governs.
enum class UnitScope { None, Every, EveryFourth };  // EveryFourth: a rotation's angle
struct UnitRule {
  UnitScope scope = UnitScope::None;
  bool angle = false;  // else length
};
// The rule for `field` of a node of type `nodeType`: lengths (translation, point, radius...)
// and angles (rotations, fieldOfView, creaseAngle...). Mass and force govern no field vkx3d
// draws.
UnitRule unitRule(std::string_view nodeType, const FieldBinding& field);

// `text` (a field's XML-syntax value) with the numbers `rule` governs multiplied into the
// default units, in `out`; false (out untouched) when the units change nothing in it.
bool toDefaultUnits(std::string_view text, const UnitRule& rule, const Units& units, std::string& out);

}  // namespace x3d::detail
