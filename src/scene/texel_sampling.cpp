#include "scene/texel_sampling.h"

#include <algorithm>
#include <cmath>

namespace scene {

glm::vec4 sampleBilinear(const uint8_t* texels, uint32_t width, uint32_t height, bool repeatS,
                         bool repeatT, glm::vec2 st) {
  auto wrap = [](int i, int n, bool repeat) {
    return repeat ? ((i % n) + n) % n : std::clamp(i, 0, n - 1);
  };
  float u = st.x * float(width) - 0.5f, v = st.y * float(height) - 0.5f;
  int u0 = int(std::floor(u)), v0 = int(std::floor(v));
  float fu = u - float(u0), fv = v - float(v0);
  glm::vec4 sum(0.0f);
  for (int dv = 0; dv <= 1; ++dv)
    for (int du = 0; du <= 1; ++du) {
      int x = wrap(u0 + du, int(width), repeatS), y = wrap(v0 + dv, int(height), repeatT);
      const uint8_t* p = &texels[(size_t(y) * width + x) * 4];
      float w = (du ? fu : 1 - fu) * (dv ? fv : 1 - fv);
      sum += w * glm::vec4(p[0], p[1], p[2], p[3]) / 255.0f;
    }
  return sum;
}

glm::vec4 sampleBilinear(const Texture& tex, glm::vec2 st) {
  return sampleBilinear(tex.rgba.data(), tex.width, tex.height, tex.repeatS, tex.repeatT, st);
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
  return sampleBilinear(tex.rgba.data() + c.face * faceBytes, tex.width, tex.height, false, false,
                        {c.st.x, 1.0f - c.st.y});
}

}  // namespace scene
