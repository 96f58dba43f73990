// X3D field values from XML attribute text (ISO/IEC 19776-1, 5.3). Commas count as white space,
// SFBool is TRUE/FALSE (true/false accepted too), MFString items are "quoted".
// Each parser returns an empty string on success or a message saying what is wrong; on failure
// the target is left unchanged.
#pragma once
#include <glm/glm.hpp>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace x3d {

// A message starting with kValueKept is a warning about a value that was still set (partly):
// the parser reports it without "default kept".
inline constexpr std::string_view kValueKept = "(kept) ";
// What an MFInt32 holds in place of a number it could not read: out of range for every index
// and count, so the faces that use it are dropped and the rest are kept.
inline constexpr int32_t kBadInt32 = 0x7fffffff;

std::string parseField(std::string_view text, bool& out);                     // SFBool
std::string parseField(std::string_view text, float& out);                    // SFFloat
std::string parseField(std::string_view text, double& out);                   // SFTime
std::string parseField(std::string_view text, int32_t& out);                  // SFInt32
std::string parseField(std::string_view text, glm::vec2& out);                // SFVec2f
std::string parseField(std::string_view text, glm::vec3& out);                // SFVec3f, SFColor
std::string parseField(std::string_view text, glm::vec4& out);                // SFRotation
std::string parseField(std::string_view text, std::vector<float>& out);       // MFFloat
std::string parseField(std::string_view text, std::vector<int32_t>& out);     // MFInt32
std::string parseField(std::string_view text, std::vector<glm::vec2>& out);   // MFVec2f
std::string parseField(std::string_view text, std::vector<glm::vec3>& out);  // MFVec3f, MFColor
std::string parseField(std::string_view text, std::vector<glm::vec4>& out);   // MFColorRGBA
std::string parseField(std::string_view text, std::string& out);              // SFString
std::string parseField(std::string_view text, std::vector<std::string>& out); // MFString
std::string parseBools(std::string_view text, std::vector<int32_t>& out);      // MFBool as 0 and 1
// SFImage (width height components, then pixels) as its integers, each up to 0xFFFFFFFF.
std::string parseImage(std::string_view text, std::vector<int32_t>& out);

}  // namespace x3d
