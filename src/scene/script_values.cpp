#include "scene/script_values.h"

#include <cmath>

#include "x3d/script_node.h"

namespace scene {
namespace {

using x3d::FieldType;

void construct(duk_context* ctx, const char* type, std::initializer_list<double> numbers) {
  duk_get_global_string(ctx, type);
  for (double n : numbers) duk_push_number(ctx, n);
  duk_new(ctx, duk_idx_t(numbers.size()));
}

void pushVec(duk_context* ctx, FieldType, const glm::vec2& v) { construct(ctx, "SFVec2f", {v.x, v.y}); }
void pushVec(duk_context* ctx, FieldType type, const glm::vec3& v) {
  construct(ctx, type == FieldType::SFColor || type == FieldType::MFColor ? "SFColor" : "SFVec3f", {v.x, v.y, v.z});
}
void pushVec(duk_context* ctx, FieldType type, const glm::vec4& v) {
  const char* name = type == FieldType::SFRotation || type == FieldType::MFRotation                   ? "SFRotation"
                     : type == FieldType::MFColorRGBA || type == FieldType::SFColorRGBA ? "SFColorRGBA"
                                                                                          : "SFVec4f";
  construct(ctx, name, {v.x, v.y, v.z, v.w});
}

template <class T>
void pushArray(duk_context* ctx, const std::vector<T>& values, FieldType type) {
  duk_get_global_string(ctx, "__vkx3d");
  duk_get_prop_string(ctx, -1, "mf");  // the prelude's growing array
  duk_remove(ctx, -2);
  std::string_view name = x3d::fieldTypeName(type);
  duk_push_lstring(ctx, name.data(), name.size());
  duk_push_array(ctx);
  for (size_t i = 0; i < values.size(); ++i) {
    if constexpr (std::is_same_v<T, float>) duk_push_number(ctx, values[i]);
    else if constexpr (std::is_same_v<T, int32_t>) {
      if (type == FieldType::MFBool) duk_push_boolean(ctx, values[i] != 0);
      else duk_push_int(ctx, values[i]);
    } else if constexpr (std::is_same_v<T, std::string>) duk_push_lstring(ctx, values[i].data(), values[i].size());
    else pushVec(ctx, type, values[i]);
    duk_put_prop_index(ctx, -2, duk_uarridx_t(i));
  }
  duk_call(ctx, 2);
}

// A number from a JS value: a number or a boolean; anything else is not one.
std::optional<double> number(duk_context* ctx, duk_idx_t i) {
  if (duk_is_number(ctx, i)) return duk_get_number(ctx, i);
  if (duk_is_boolean(ctx, i)) return duk_get_boolean(ctx, i) ? 1.0 : 0.0;
  return std::nullopt;
}

// An SF vector from an object's named components (v.x) or an array's (v[0]).
template <int N>
std::optional<glm::vec<N, float>> components(duk_context* ctx, duk_idx_t i, const char* const (&names)[N], std::string& why) {
  i = duk_normalize_index(ctx, i);
  if (!duk_is_object(ctx, i)) {
    why = std::string("expected an object with ") + names[0] + ", " + names[1] + "...";
    return std::nullopt;
  }
  glm::vec<N, float> v;
  for (int c = 0; c < N; ++c) {
    if (!duk_get_prop_string(ctx, i, names[c])) {
      duk_pop(ctx);
      duk_get_prop_index(ctx, i, duk_uarridx_t(c));
    }
    std::optional<double> n = number(ctx, -1);
    duk_pop(ctx);
    if (!n) {
      why = std::string("its ") + names[c] + " is not a number";
      return std::nullopt;
    }
    v[c] = float(*n);
  }
  return v;
}

constexpr const char* kXy[] = {"x", "y"};
constexpr const char* kXyz[] = {"x", "y", "z"};
constexpr const char* kXyzw[] = {"x", "y", "z", "w"};
constexpr const char* kRgb[] = {"r", "g", "b"};
constexpr const char* kRgba[] = {"r", "g", "b", "a"};
constexpr const char* kRotation[] = {"x", "y", "z", "angle"};

std::optional<x3d::FieldValue> readSingle(duk_context* ctx, duk_idx_t i, FieldType type, std::string& why) {
  switch (type) {
    case FieldType::SFBool:
    case FieldType::MFBool:
      if (duk_is_boolean(ctx, i) || duk_is_number(ctx, i)) return bool(duk_to_boolean(ctx, i));
      why = "expected a boolean";
      return std::nullopt;
    case FieldType::SFFloat:
    case FieldType::MFFloat:
    case FieldType::SFTime:
    case FieldType::SFDouble:
    case FieldType::SFInt32:
    case FieldType::MFInt32: {
      std::optional<double> n = number(ctx, i);
      if (!n) {
        why = "expected a number";
        return std::nullopt;
      }
      if (type == FieldType::SFTime || type == FieldType::SFDouble) return *n;
      if (type == FieldType::SFInt32 || type == FieldType::MFInt32)
        return std::isfinite(*n) ? int32_t(std::fmod(std::trunc(*n), 4294967296.0)) : int32_t(0);
      return float(*n);
    }
    case FieldType::SFString:
    case FieldType::MFString: {
      duk_size_t size = 0;
      const char* s = duk_safe_to_lstring(ctx, i, &size);
      return std::string(s, size);
    }
    case FieldType::SFVec2f:
    case FieldType::MFVec2f:
    case FieldType::SFVec2d:
    case FieldType::MFVec2d:
      if (auto v = components<2>(ctx, i, kXy, why)) return *v;
      return std::nullopt;
    case FieldType::SFVec3f:
    case FieldType::MFVec3f:
    case FieldType::SFVec3d:
    case FieldType::MFVec3d:
      if (auto v = components<3>(ctx, i, kXyz, why)) return *v;
      return std::nullopt;
    case FieldType::SFColor:
    case FieldType::MFColor:
      if (auto v = components<3>(ctx, i, kRgb, why)) return *v;
      return std::nullopt;
    case FieldType::MFColorRGBA:
    case FieldType::SFColorRGBA:
      if (auto v = components<4>(ctx, i, kRgba, why)) return *v;
      return std::nullopt;
    case FieldType::SFVec4f:
    case FieldType::SFVec4d:
    case FieldType::MFVec4f:
      if (auto v = components<4>(ctx, i, kXyzw, why)) return *v;
      return std::nullopt;
    case FieldType::SFRotation:
    case FieldType::MFRotation:
      if (auto v = components<4>(ctx, i, kRotation, why)) return *v;
      return std::nullopt;
  }
  return std::nullopt;
}

template <class T>
constexpr bool isStdVector = false;
template <class E>
constexpr bool isStdVector<std::vector<E>> = true;

}  // namespace

void pushValue(duk_context* ctx, FieldType type, const x3d::FieldValue& value) {
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) duk_push_boolean(ctx, v);
        else if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) duk_push_number(ctx, v);
        else if constexpr (std::is_same_v<T, int32_t>) duk_push_int(ctx, v);
        else if constexpr (std::is_same_v<T, std::string>) duk_push_lstring(ctx, v.data(), v.size());
        else if constexpr (std::is_same_v<T, glm::vec2> || std::is_same_v<T, glm::vec3> || std::is_same_v<T, glm::vec4>)
          pushVec(ctx, type, v);
        else pushArray(ctx, v, type);
      },
      value);
}

std::optional<x3d::FieldValue> readValue(duk_context* ctx, duk_idx_t index, FieldType type, std::string& why) {
  index = duk_normalize_index(ctx, index);
  if (!x3d::isMultipleValued(type)) return readSingle(ctx, index, type, why);
  // An array, or the prelude's MF array (a Proxy of one).
  duk_size_t n = 0;
  bool array = false;
  if (duk_is_object(ctx, index) && !duk_is_function(ctx, index)) {
    duk_get_prop_string(ctx, index, "length");  // (duk_get_length does not see through a Proxy)
    array = duk_is_number(ctx, -1) && duk_get_number(ctx, -1) >= 0;
    if (array) n = duk_size_t(duk_get_number(ctx, -1));
    duk_pop(ctx);
  }
  if (!array) {
    why = "expected an array";
    return std::nullopt;
  }
  x3d::FieldValue out = x3d::defaultValue(type);
  for (duk_size_t i = 0; i < n; ++i) {
    duk_get_prop_index(ctx, index, duk_uarridx_t(i));
    std::optional<x3d::FieldValue> one = readSingle(ctx, -1, type, why);
    duk_pop(ctx);
    if (!one) {
      why = "element " + std::to_string(i) + ": " + why;
      return std::nullopt;
    }
    std::visit(
        [&](auto& array) {
          using A = std::decay_t<decltype(array)>;
          if constexpr (isStdVector<A>) {
            using E = typename A::value_type;
            if constexpr (std::is_same_v<E, int32_t>) {
              if (type == FieldType::MFBool) array.push_back(std::get<bool>(*one) ? 1 : 0);
              else array.push_back(std::get<int32_t>(*one));
            } else {
              array.push_back(std::get<E>(*one));
            }
          }
        },
        out);
  }
  return out;
}

}  // namespace scene
