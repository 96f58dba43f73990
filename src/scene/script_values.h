// Field values into and out of a duktape heap, by X3D type: numbers, booleans and strings as
// themselves, the SF vectors, colours and rotations as the prelude's objects
// (script_prelude.cpp), the MF types as arrays of those. Not part of the interface.
#pragma once
#include <duktape.h>

#include <optional>
#include <string>

#include "x3d/node_types.h"

namespace scene {

// Pushes `value` (which holds `type`'s C++ type). Call inside a protected call.
void pushValue(duk_context* ctx, x3d::FieldType type, const x3d::FieldValue& value);
// The value at `index` as `type`; nullopt, with `why`, when it is not one. Reading may run
// the script's getters: call inside a protected call.
std::optional<x3d::FieldValue> readValue(duk_context* ctx, duk_idx_t index, x3d::FieldType type, std::string& why);

}  // namespace scene
