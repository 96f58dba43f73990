#include "scene/texel_sampling.h"

#include <algorithm>
#include <cmath>

namespace scene {

namespace {

// Texel index i of n along one axis, or -1 for the border colour.
int wrapped(int i, int n, TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::Repeat: return ((i % n) + n) % n;
    case TextureWrap::MirroredRepeat: {
      const int period = ((i % (2 * n)) + 2 * n) % (2 * n);
      return period < n ? period : 2 * n - 1 - period;
    }
    case TextureWrap::ClampToBorder: return i < 0 || i >= n ? -1 : i;
    default: return std::clamp(i, 0, n - 1);
  }
}

glm::vec4 borderColor(TextureBorder border) {
  switch (border) {
    case TextureBorder::OpaqueBlack: return glm::vec4(0, 0, 0, 1);
    case TextureBorder::OpaqueWhite: return glm::vec4(1);
    default: return glm::vec4(0);
  }
}

glm::vec4 texel(const uint8_t* texels, uint32_t width, int x, int y, TextureBorder border) {
  if (x < 0 || y < 0) return borderColor(border);
  const uint8_t* p = &texels[(size_t(y) * width + x) * 4];
  return glm::vec4(p[0], p[1], p[2], p[3]) / 255.0f;
}

}  // namespace

glm::vec4 sampleBilinear(const uint8_t* texels, uint32_t width, uint32_t height, TextureWrap wrapS,
                         TextureWrap wrapT, glm::vec2 st, TextureBorder border) {
  float u = st.x * float(width) - 0.5f, v = st.y * float(height) - 0.5f;
  int u0 = int(std::floor(u)), v0 = int(std::floor(v));
  float fu = u - float(u0), fv = v - float(v0);
  glm::vec4 sum(0.0f);
  for (int dv = 0; dv <= 1; ++dv)
    for (int du = 0; du <= 1; ++du) {
      int x = wrapped(u0 + du, int(width), wrapS), y = wrapped(v0 + dv, int(height), wrapT);
      float w = (du ? fu : 1 - fu) * (dv ? fv : 1 - fv);
      sum += w * texel(texels, width, x, y, border);
    }
  return sum;
}

glm::vec4 sampleTexture(const Texture& tex, glm::vec2 st) {
  const TextureSampling& s = tex.sampling;
  if (s.nearestMagnification) {
    const int x = wrapped(int(std::floor(st.x * float(tex.width))), int(tex.width), s.wrapS);
    const int y = wrapped(int(std::floor(st.y * float(tex.height))), int(tex.height), s.wrapT);
    return texel(tex.rgba.data(), tex.width, x, y, s.border);
  }
  return sampleBilinear(tex.rgba.data(), tex.width, tex.height, s.wrapS, s.wrapT, st, s.border);
}

CubeCoordinates cubeCoordinates(glm::vec3 d) {
  const glm::vec3 a = glm::abs(d);
  int face;
  float sc, tc, ma;
  if (a.x >= a.y && a.x >= a.z) face = d.x >= 0 ? 0 : 1, sc = d.x >= 0 ? -d.z : d.z, tc = -d.y, ma = a.x;
  else if (a.y >= a.z) face = d.y >= 0 ? 2 : 3, sc = d.x, tc = d.y >= 0 ? d.z : -d.z, ma = a.y;
  else face = d.z >= 0 ? 4 : 5, sc = d.z >= 0 ? d.x : -d.x, tc = -d.y, ma = a.z;
  if (ma == 0.0f) return {};
  return {face, {(sc / ma + 1.0f) * 0.5f, (tc / ma + 1.0f) * 0.5f}};
}

glm::vec4 sampleCube(const Texture& tex, glm::vec3 d) {
  if (d == glm::vec3(0.0f)) return glm::vec4(0.0f);
  const CubeCoordinates c = cubeCoordinates(d);
  const size_t faceBytes = size_t(tex.width) * tex.height * 4;
  return sampleBilinear(tex.rgba.data() + c.face * faceBytes, tex.width, tex.height,
                        TextureWrap::ClampToEdge, TextureWrap::ClampToEdge,
                        {c.st.x, 1.0f - c.st.y});
}

}  // namespace scene
