#include "scene/probe.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "scene/flatten.h"
#include "scene/image_based_light.h"
#include "scene/lighting.h"
#include "scene/texel_sampling.h"
#include "scene/shadows.h"

namespace probe {

namespace {

const char* modeName(vkx3d::Shading s) {
  return s == vkx3d::Shading::Flat ? "flat" : s == vkx3d::Shading::Gouraud ? "gouraud" : "phong";
}

const char* lightName(scene::LightType t) {
  return t == scene::LightType::Directional ? "DirectionalLight"
         : t == scene::LightType::Point     ? "PointLight"
                                            : "SpotLight";
}

// The lights as the renderer applies them to this draw: its scoped lights, then the headlight.
std::vector<std::pair<int, scene::LightInstance>> lightsOf(const scene::DrawList& list,
                                                           const scene::Draw& draw) {
  std::vector<std::pair<int, scene::LightInstance>> out;
  for (uint32_t i : draw.lights) out.emplace_back(int(i), list.lights[i]);
  if (list.headlight) out.emplace_back(-1, scene::headlightFor(list.camera));
  return out;
}

// What blocks a light with shadows from P, and the terms it leaves (lighting.glsl shadowAmount:
// Material loses diffuse and specular where N.L > 0, PhysicalMaterial all of its light).
void addShadow(LightTerm& t, const scene::DrawList& list, glm::vec3 P, bool physical) {
  if (t.index < 0) return;
  std::optional<scene::ShadowAtPoint> at = scene::shadowAt(list, uint32_t(t.index), P);
  if (!at) return;
  t.castsShadows = true;
  t.shadowIntensity = list.lights[size_t(t.index)].shadowIntensity;
  t.coverage = at->coverage;
  if (const auto& b = at->blocker) {
    t.blocker = b->draw < list.origins.size() ? list.origins[b->draw] : scene::DrawOrigin{};
    t.blockerDistance = b->distance;
    t.shadowed = b->shadows;
  }
  if (physical || t.NdotL > 0) {
    t.diffuse *= 1.0f - t.shadowIntensity * t.coverage;
    t.specular *= 1.0f - t.shadowIntensity * t.coverage;
  }
}

// lighting.h's shade(), one light at a time (the same helpers, so the sum is shade()'s), with
// the shadows of the lights that have them.
std::vector<LightTerm> terms(const scene::DrawList& list, const scene::MaterialParams& m, glm::vec3 OD,
                             glm::vec3 P, glm::vec3 N, glm::vec3 eye,
                             const std::vector<std::pair<int, scene::LightInstance>>& lights) {
  glm::vec3 V = glm::normalize(eye - P);
  float Oa = std::clamp(m.ambientIntensity, 0.0f, 1.0f);
  float shininess = std::clamp(m.shininess, 0.0f, 1.0f);
  std::vector<LightTerm> out;
  for (const auto& [index, light] : lights) {
    glm::vec3 L = light.type == scene::LightType::Directional ? -light.direction
                                                              : glm::normalize(light.location - P);
    glm::vec3 H = scene::halfway(L, V);
    LightTerm t{.index = index, .type = light.type, .location = light.location,
                .direction = light.direction, .NdotL = glm::dot(N, L), .NdotH = glm::dot(N, H)};
    t.attenuation = scene::attenuation(light, P);
    t.spot = scene::spotFactor(light, L);
    glm::vec3 scale = t.attenuation * t.spot * light.color;
    t.ambient = scale * light.ambientIntensity * OD * Oa;
    t.diffuse = scale * light.intensity * OD * std::max(glm::dot(N, L), 0.0f);
    t.specular = scale * light.intensity * m.specularColor *
                 scene::specularPower(glm::dot(N, H), shininess);
    addShadow(t, list, P, false);
    out.push_back(t);
  }
  return out;
}

glm::vec3 sumOf(const scene::MaterialParams& m, const std::vector<LightTerm>& lights) {
  glm::vec3 I = m.emissiveColor;
  for (const LightTerm& t : lights) I += t.total();
  return glm::clamp(I, 0.0f, 1.0f);
}

// shaders/lighting.glsl applyFog.
glm::vec3 fogged(const scene::Fog& fog, glm::vec3 color, glm::vec3 P, glm::vec3 eye) {
  if (fog.type == scene::FogType::None || fog.visibilityRange <= 0.0f) return color;
  float d = glm::length(eye - P), range = fog.visibilityRange;
  float f = d >= range ? 0.0f
            : fog.type == scene::FogType::Linear ? (range - d) / range
                                                 : std::exp(-d / (range - d));
  return glm::mix(fog.color, color, std::clamp(f, 0.0f, 1.0f));
}

}  // namespace

const ModeResult& Result::mode(vkx3d::Shading s) const {
  for (const ModeResult& m : modes)
    if (m.mode == s) return m;
  return modes.front();
}

namespace {

// UnlitMaterial and PhysicalMaterial, as shaders/lighting.glsl baseColor and physical.glsl
// make them: the same in every shading mode but for the flat normal.
void otherModel(Result& r, const scene::DrawList& list, const scene::Draw& draw,
                glm::vec3 vertexColor, glm::vec2 uv, float side,
                const std::vector<std::pair<int, scene::LightInstance>>& lights, glm::vec3 eye) {
  const scene::MaterialParams& m = *r.material;
  const bool physical = m.model == scene::MaterialModel::Physical;
  const glm::vec2 st = glm::vec2(draw.textureFromLocalTexCoord * glm::vec4(uv, 0.0f, 1.0f));
  auto texel = [&](int32_t texture) {
    if (size_t(texture) >= list.textures.size()) return glm::vec4(1.0f);
    const scene::Texture& tex = list.textures[texture];
    if (tex.generated) r.texelOnGpu = true;  // drawn on the GPU: white in its place
    return tex.generated ? glm::vec4(1.0f) : scene::sampleTexture(tex, st);
  };
  auto decode = [&](glm::vec3 c) { return physical ? glm::pow(c, glm::vec3(2.2f)) : c; };
  glm::vec3 base = physical ? m.diffuseColor : m.emissiveColor;
  if (r.vertexColor) base = physical ? base * vertexColor : vertexColor;
  if (r.textured) {
    r.texCoord = st;
    r.texel = texel(draw.texture);
    r.textureModulates = draw.textureModulates;
    glm::vec3 t = decode(glm::vec3(r.texel));
    base = r.textureModulates ? base * t : t;
  }
  r.diffuseColor = base;
  r.emissive = physical ? m.emissiveColor : glm::vec3(0.0f);
  if (physical && draw.emissiveTexture >= 0) r.emissive *= decode(glm::vec3(texel(draw.emissiveTexture)));
  float metallic = m.metallic, roughness = m.roughness;
  if (physical && draw.metallicRoughnessTexture >= 0) {
    glm::vec4 mr = texel(draw.metallicRoughnessTexture);
    metallic *= mr.b;
    roughness *= mr.g;
  }
  metallic = std::clamp(metallic, 0.0f, 1.0f);
  roughness = std::clamp(roughness, 0.0f, 1.0f);
  const scene::Hit& hit = *r.hit;
  for (vkx3d::Shading s : {vkx3d::Shading::Flat, vkx3d::Shading::Gouraud, vkx3d::Shading::Phong}) {
    ModeResult mode{.mode = s};
    glm::vec3 N = side * (s == vkx3d::Shading::Flat ? hit.faceNormal : hit.normal);
    mode.normals.push_back(N);
    if (!physical) {
      mode.color = fogged(list.fog, base, hit.position, eye);
    } else {
      glm::vec3 V = glm::normalize(eye - hit.position);
      glm::vec3 linear = r.emissive;
      for (const auto& [index, light] : lights) {
        scene::PhysicalTerms p =
            scene::physicalTerms(light, base, metallic, roughness, hit.position, N, V);
        // For the physical model `attenuation` holds the whole falloff (range and spot).
        mode.lights.push_back({.index = index, .type = light.type, .location = light.location,
                               .direction = light.direction, .NdotL = p.NdotL, .NdotH = p.NdotH,
                               .attenuation = p.falloff, .spot = 1.0f,
                               .diffuse = p.diffuse, .specular = p.specular});
        addShadow(mode.lights.back(), list, hit.position, true);
        linear += mode.lights.back().diffuse + mode.lights.back().specular;
      }
      if (draw.environmentLit) {
        scene::EnvironmentTerms e = scene::environmentTerms(list, base, metallic, roughness, N, V);
        if (draw.occlusionTexture >= 0) {  // physical.glsl: 1 + strength (R - 1)
          e.occlusion = 1.0f + m.occlusionStrength * (texel(draw.occlusionTexture).r - 1.0f);
          e.diffuse *= e.occlusion;
          e.specular *= e.occlusion;
        }
        mode.environment = e;
        linear += e.diffuse + e.specular;
      }
      // Fog in linear colour, then X_ITE's gamma 1/2.2.
      mode.color = scene::encodeGamma(fogged(list.fog, linear, hit.position, eye));
    }
    r.modes.push_back(std::move(mode));
  }
}

}  // namespace

glm::ivec3 toLevels(glm::vec3 c) {
  return glm::ivec3(glm::round(glm::clamp(c, 0.0f, 1.0f) * 255.0f));
}

Result probe(const scene::DrawList& list, const image::Image& picture, vkx3d::Shading rendered,
             uint32_t x, uint32_t y) {
  Result r{.x = x, .y = y, .renderedMode = rendered};
  if (x < picture.width && y < picture.height) {
    const uint8_t* p = picture.pixel(x, y);
    r.rendered = {p[0], p[1], p[2]};
  }
  for (const scene::Draw& d : list.draws)
    r.linesOrPoints |= list.meshes[d.mesh].topology != scene::Topology::Triangles;
  r.hit = scene::castRay(list, picture.width, picture.height, x, y);
  if (!r.hit) return r;
  const scene::Hit& hit = *r.hit;
  const scene::Draw& draw = list.draws[hit.draw];
  const scene::Mesh& mesh = list.meshes[draw.mesh];
  if (hit.draw < list.origins.size()) r.origin = list.origins[hit.draw];
  if (hit.clippedNearer && hit.clippedNearer->draw < list.origins.size())
    r.clipped = Result::Clipped{list.origins[hit.clippedNearer->draw], list.clipPlanes[hit.clippedNearer->plane]};
  r.material = draw.material;
  r.lit = draw.material.has_value();
  r.vertexColor = mesh.hasColor;
  r.textured = draw.texture >= 0;
  r.fog = list.fog.type != scene::FogType::None && list.fog.visibilityRange > 0.0f;
  const glm::vec3 eye = list.camera.position();
  const glm::vec3 b = hit.barycentric;
  glm::vec4 vertexColor =
      b.x * hit.triangle[0].color + b.y * hit.triangle[1].color + b.z * hit.triangle[2].color;
  // OD at the fragment, as shaders/lighting.glsl baseColor makes it: the Material's diffuse
  // colour or the vertex colour, then modulated or replaced by the texture.
  glm::vec3 fragmentOD = !r.lit ? glm::vec3(1.0f) : mesh.hasColor ? glm::vec3(vertexColor)
                                                                  : draw.material->diffuseColor;
  if (!r.lit && mesh.hasColor) fragmentOD = glm::vec3(vertexColor);
  // The texture coordinates before the TextureTransform: the mesh's, interpolated, or a
  // TextureCoordinateGenerator's from the normal the rendered mode interpolates (mesh.frag).
  glm::vec2 uv = b.x * hit.triangle[0].texCoord + b.y * hit.triangle[1].texCoord +
                 b.z * hit.triangle[2].texCoord;
  glm::vec3 direction(uv, 0.0f);  // what a cube map reads (s t p)
  r.texGen = draw.texGen;
  if (draw.texGen != scene::TextureGeneration::None) {
    const glm::vec3 normal = rendered == vkx3d::Shading::Flat ? hit.faceNormal : hit.normal;
    direction = scene::generatedTexCoord(draw.texGen, {.worldPosition = hit.position,
                                                       .worldNormal = hit.backFace ? -normal : normal,
                                                       .worldFromLocal = draw.worldFromLocal,
                                                       .viewFromWorld = glm::inverse(list.camera.worldFromView)});
    uv = glm::vec2(direction);
  }
  if (r.textured && size_t(draw.texture) < list.textures.size()) {
    const scene::Texture& tex = list.textures[draw.texture];
    r.texCoord = glm::vec2(draw.textureFromLocalTexCoord * glm::vec4(uv, 0.0f, 1.0f));
    r.texelOnGpu = tex.generated;
    r.texel = tex.generated ? glm::vec4(1.0f)
              : tex.cube    ? scene::sampleCube(tex, glm::vec3(r.texCoord, direction.z))
                            : scene::sampleTexture(tex, r.texCoord);
    r.textureModulates = draw.textureModulates;
    fragmentOD = r.textureModulates ? fragmentOD * glm::vec3(r.texel) : glm::vec3(r.texel);
  }
  // Back faces of solid FALSE geometry are lit from their own side (mesh.frag flips N).
  const float side = hit.backFace ? -1.0f : 1.0f;
  const auto lights = lightsOf(list, draw);
  if (r.material && r.material->model != scene::MaterialModel::Phong) {
    otherModel(r, list, draw, glm::vec3(vertexColor), uv, side, lights, eye);
    return r;
  }

  for (vkx3d::Shading s : {vkx3d::Shading::Flat, vkx3d::Shading::Gouraud, vkx3d::Shading::Phong}) {
    ModeResult m{.mode = s};
    if (!r.lit) {
      m.color = fragmentOD;  // unlit: the vertex colours or white, with the texture
      m.normals.push_back(side * (s == vkx3d::Shading::Flat ? hit.faceNormal : hit.normal));
    } else if (s == vkx3d::Shading::Gouraud) {
      glm::mat3 normalFromLocal = glm::transpose(glm::inverse(glm::mat3(draw.worldFromLocal)));
      glm::vec3 color(0.0f);
      for (int k = 0; k < 3; ++k) {
        const scene::Vertex& v = hit.triangle[k];
        glm::vec3 P = glm::vec3(draw.worldFromLocal * glm::vec4(v.position, 1));
        glm::vec3 N = side * glm::normalize(normalFromLocal * v.normal);
        // Without a texture OD is lit and clamped per vertex; with one, the vertex stage passes
        // the factors of OD (the terms for OD = 1) and the fragment applies its texel.
        glm::vec3 OD = r.textured ? glm::vec3(1.0f)
                       : mesh.hasColor ? glm::vec3(v.color) : draw.material->diffuseColor;
        std::vector<LightTerm> at = terms(list, *draw.material, OD, P, N, eye, lights);
        if (!r.textured) color += b[k] * sumOf(*draw.material, at);
        m.normals.push_back(N);
        if (m.lights.empty()) {
          m.lights = at;
          for (LightTerm& t : m.lights) t.ambient = t.diffuse = t.specular = glm::vec3(0.0f);
        }
        for (size_t i = 0; i < at.size(); ++i) {
          m.lights[i].ambient += b[k] * at[i].ambient;
          m.lights[i].diffuse += b[k] * at[i].diffuse;
          m.lights[i].specular += b[k] * at[i].specular;
          // The factors of the vertex nearest the hit stand for the interpolation.
          if (b[k] >= std::max({b.x, b.y, b.z})) {
            m.lights[i].attenuation = at[i].attenuation;
            m.lights[i].spot = at[i].spot;
            m.lights[i].NdotL = at[i].NdotL;
            m.lights[i].NdotH = at[i].NdotH;
            m.lights[i].blocker = at[i].blocker;
            m.lights[i].blockerDistance = at[i].blockerDistance;
            m.lights[i].shadowed = at[i].shadowed;
            m.lights[i].coverage = at[i].coverage;
          }
        }
      }
      if (r.textured) {
        for (LightTerm& t : m.lights) t.ambient *= fragmentOD, t.diffuse *= fragmentOD;
        color = sumOf(*draw.material, m.lights);
      }
      m.color = color;
    } else {
      glm::vec3 N = side * (s == vkx3d::Shading::Flat ? hit.faceNormal : hit.normal);
      m.normals.push_back(N);
      m.lights = terms(list, *draw.material, fragmentOD, hit.position, N, eye, lights);
      m.color = sumOf(*draw.material, m.lights);
    }
    m.color = fogged(list.fog, m.color, hit.position, eye);
    r.modes.push_back(std::move(m));
  }
  r.diffuseColor = fragmentOD;
  if (r.lit) r.emissive = draw.material->emissiveColor;
  return r;
}

namespace {

std::string vec(glm::vec3 v, int precision = 3) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.*f, %.*f, %.*f)", precision, v.x, precision, v.y,
                precision, v.z);
  return buffer;
}

std::string levels(glm::ivec3 v) {
  return std::to_string(v.x) + " " + std::to_string(v.y) + " " + std::to_string(v.z);
}

// JSON has no NaN or Infinity: a value that is not finite is written as null, and the result
// names it in "not_finite" with what it was, so a script can tell a null from a missing value.
struct JsonNumbers {
  std::vector<std::pair<std::string, std::string>> notFinite;  // field path, "NaN"/"Infinity"

  std::string number(const std::string& path, double v) {
    if (!std::isfinite(v)) {
      notFinite.emplace_back(path, std::isnan(v) ? "NaN" : v > 0 ? "Infinity" : "-Infinity");
      return "null";
    }
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
  }
  std::string vec(const std::string& path, glm::vec3 v) {
    return "[" + number(path + "[0]", v.x) + ", " + number(path + "[1]", v.y) + ", " +
           number(path + "[2]", v.z) + "]";
  }
};

std::string jsonLevels(glm::ivec3 v) {
  return "[" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + "]";
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    } else out += c;
  }
  return out + "\"";
}

// "      shadow ..." for a light with shadows: what blocks it, or that nothing does.
std::string shadowLine(const LightTerm& t, const std::string& sceneFile) {
  if (!t.castsShadows) return "";
  std::ostringstream out;
  out << "      shadow: ";
  if (!t.blocker) {
    out << "none (shadows TRUE; nothing lies between the point and the light)";
  } else {
    const scene::DrawOrigin& o = *t.blocker;
    out << "blocked by " << (o.def.empty() ? "a Shape" : "Shape DEF '" + o.def + "'") << " ("
        << o.nodeType << ") at " << (o.loc.file.empty() ? sceneFile : o.loc.file) << ":" << o.loc.line
        << ", " << t.blockerDistance << " from the point"
        << (t.shadowed ? "" : ", but within shadowBias of it in the light's map");
  }
  if (t.coverage > 0.0f) {
    char share[160];
    std::snprintf(share, sizeof share,
                  "; %d of the 9 map texels around it shadow it: shadowIntensity %.3g takes %.0f%% "
                  "of diffuse and specular",
                  int(std::lround(t.coverage * 9)), t.shadowIntensity, t.shadowIntensity * t.coverage * 100.0f);
    out << share;
  } else if (t.blocker) {
    out << ": lit";
  }
  return out.str() + "\n";
}

std::string lightLabel(const LightTerm& t) {
  return t.index < 0 ? std::string("headlight") : "#" + std::to_string(t.index) + " " + lightName(t.type);
}

}  // namespace

std::string formatText(const Result& r, const std::string& sceneFile) {
  std::ostringstream out;
  out << "probe (" << r.x << "," << r.y << "): ";
  if (!r.hit) {
    out << "hits nothing (background); rendered " << levels(r.rendered) << "\n";
    if (r.linesOrPoints) out << "  (lines and points are not probed)\n";
    return out.str();
  }
  const scene::DrawOrigin& o = r.origin;
  out << (o.def.empty() ? "a Shape" : "Shape DEF '" + o.def + "'") << " (" << o.nodeType << ") at "
      << (o.loc.file.empty() ? sceneFile : o.loc.file) << ":" << o.loc.line << "\n";
  out << "  position  " << vec(r.hit->position) << (r.hit->backFace ? "  (back face)" : "") << "\n";
  if (r.clipped) {
    const scene::DrawOrigin& c = r.clipped->surface;
    const x3d::FileLoc& at = r.clipped->plane.loc;
    out << "  clipped   in front of it, " << (c.def.empty() ? "a Shape" : "Shape DEF '" + c.def + "'") << " ("
        << c.nodeType << ") at " << (c.loc.file.empty() ? sceneFile : c.loc.file) << ":" << c.loc.line
        << " is cut away here by the ClipPlane at " << (at.file.empty() ? sceneFile : at.file) << ":" << at.line
        << " (world plane " << vec(glm::vec3(r.clipped->plane.plane)) << " " << r.clipped->plane.plane.w << ")\n";
  }
  out << "  normal    flat " << vec(r.mode(vkx3d::Shading::Flat).normals[0]) << "  phong "
      << vec(r.mode(vkx3d::Shading::Phong).normals[0]) << "\n";
  const ModeResult& g = r.mode(vkx3d::Shading::Gouraud);
  if (g.normals.size() == 3)
    out << "            gouraud at the vertices " << vec(g.normals[0]) << " " << vec(g.normals[1])
        << " " << vec(g.normals[2]) << "\n";
  if (r.material && r.material->model == scene::MaterialModel::Unlit) {
    out << "  material  UnlitMaterial emissive " << vec(r.material->emissiveColor)
        << " transparency " << r.material->transparency << ": not lit\n  colour    "
        << vec(r.diffuseColor) << "\n";
  } else if (r.material && r.material->model == scene::MaterialModel::Physical) {
    const scene::MaterialParams& m = *r.material;
    out << "  material  PhysicalMaterial base " << vec(m.diffuseColor) << " metallic " << m.metallic
        << " roughness " << m.roughness << " emissive " << vec(m.emissiveColor)
        << " transparency " << m.transparency << "\n  base      " << vec(r.diffuseColor)
        << " (linear; lit in linear colour, shown with gamma 1/2.2 as X_ITE does)\n";
  } else if (!r.material) {
    out << "  material  none: unlit, "
        << (r.textured ? "the texture" : r.vertexColor ? "the vertex colour" : "white") << "\n";
  } else {
    const scene::MaterialParams& m = *r.material;
    out << "  material  diffuse " << vec(m.diffuseColor) << " specular " << vec(m.specularColor)
        << " emissive " << vec(m.emissiveColor) << "\n            shininess " << m.shininess
        << " ambientIntensity " << m.ambientIntensity << " transparency " << m.transparency << "\n";
    if (r.vertexColor || r.textured)
      out << "  OD        " << vec(r.diffuseColor) << " (" << (r.textured ? "with the texture" : "the vertex colour")
          << ")\n";
  }
  if (r.textured)
    out << "  texture   at st " << r.texCoord.x << " " << r.texCoord.y << ": texel "
        << vec(glm::vec3(r.texel)) << " alpha " << r.texel.a << " ("
        << (r.textureModulates ? "modulates" : "replaces") << " the colour; sampled bilinearly "
        << "at level 0, the GPU uses mipmaps)\n"
        << (r.texelOnGpu ? "            a GeneratedCubeMapTexture's, drawn on the GPU: its texels are not known "
                           "here, the texel above is white in their place\n"
                         : "")
        << (r.texGen != scene::TextureGeneration::None
                ? "            st made by a TextureCoordinateGenerator from this point's "
                  "position or normal\n"
                : "");
  if (r.fog) out << "  fog       applied to the equation's colours\n";
  const ModeResult& shown = r.mode(r.renderedMode);
  if (r.lit && r.material->model == scene::MaterialModel::Physical) {
    out << "  lights (linear; atten is the whole falloff: X3D attenuation, 1/d^2 range, spot):\n";
    if (shown.lights.empty() && !shown.environment) out << "    none reach it\n";
    for (const LightTerm& t : shown.lights)
      out << "    " << lightLabel(t) << ": N.L " << t.NdotL << " N.H " << t.NdotH << " atten "
          << t.attenuation << "\n      diffuse " << vec(t.diffuse) << " specular "
          << vec(t.specular) << "\n" << shadowLine(t, sceneFile);
    if (shown.environment)
      out << "    EnvironmentLight (its cube filtered as the GPU filters it)"
          << (shown.environment->occlusion != 1.0f
                  ? ", times " + std::to_string(shown.environment->occlusion) + " of the occlusion texture"
                  : std::string())
          << "\n      diffuse " << vec(shown.environment->diffuse) << " specular "
          << vec(shown.environment->specular) << "\n";
    out << "  emissive  " << vec(r.emissive) << "\n";
  } else if (r.lit && r.material->model == scene::MaterialModel::Phong) {
    out << "  lights (" << modeName(r.renderedMode)
        << (r.renderedMode == vkx3d::Shading::Gouraud
                ? ", interpolated from the vertices; N.L, N.H and factors at the nearest"
                : "")
        << "; terms include atten x spot x colour):\n";
    if (shown.lights.empty()) out << "    none reach it\n";
    for (const LightTerm& t : shown.lights)
      out << "    " << lightLabel(t)
          << (t.type == scene::LightType::Directional ? " direction " + vec(t.direction)
                                                      : " at " + vec(t.location))
          << ": N.L " << t.NdotL << " N.H " << t.NdotH << " atten " << t.attenuation << " spot " << t.spot
          << "\n      ambient " << vec(t.ambient) << " diffuse " << vec(t.diffuse) << " specular "
          << vec(t.specular) << "\n" << shadowLine(t, sceneFile);
    out << "  emissive  " << vec(r.emissive) << "\n";
  }
  out << "  equation  ";
  for (const ModeResult& m : r.modes)
    out << modeName(m.mode) << " " << levels(toLevels(m.color)) << (&m == &r.modes.back() ? "" : "   ");
  glm::ivec3 gap = glm::abs(r.rendered - toLevels(shown.color));
  out << "\n  rendered  " << levels(r.rendered) << " (" << modeName(r.renderedMode) << "; "
      << std::max({gap.x, gap.y, gap.z}) << " levels from the equation)\n";
  if (r.linesOrPoints) out << "  (lines and points in the scene are not probed)\n";
  return out.str();
}

std::string formatJson(const std::vector<Result>& results) {
  std::ostringstream out;
  out << "[";
  for (size_t i = 0; i < results.size(); ++i) {
    const Result& r = results[i];
    JsonNumbers n;
    out << (i ? ",\n " : "\n ") << "{\"x\": " << r.x << ", \"y\": " << r.y
        << ", \"hit\": " << (r.hit ? "true" : "false") << ", \"rendered\": " << jsonLevels(r.rendered)
        << ", \"rendered_mode\": \"" << modeName(r.renderedMode) << "\"";
    if (r.hit) {
      out << ", \"def\": " << jsonString(r.origin.def) << ", \"node\": " << jsonString(r.origin.nodeType)
          << ", \"file\": " << jsonString(r.origin.loc.file) << ", \"line\": " << r.origin.loc.line
          << ", \"position\": " << n.vec("position", r.hit->position)
          << ", \"back_face\": " << (r.hit->backFace ? "true" : "false");
      if (r.clipped)
        out << ", \"clipped\": {\"def\": " << jsonString(r.clipped->surface.def)
            << ", \"node\": " << jsonString(r.clipped->surface.nodeType)
            << ", \"file\": " << jsonString(r.clipped->surface.loc.file)
            << ", \"line\": " << r.clipped->surface.loc.line
            << ", \"clip_plane_file\": " << jsonString(r.clipped->plane.loc.file)
            << ", \"clip_plane_line\": " << r.clipped->plane.loc.line << "}";
      out
          << ", \"textured\": " << (r.textured ? "true" : "false")
          << ", \"vertex_color\": " << (r.vertexColor ? "true" : "false")
          << ", \"fog\": " << (r.fog ? "true" : "false")
          << ", \"diffuse_used\": " << n.vec("diffuse_used", r.diffuseColor);
      if (r.textured)
        out << ", \"texture\": {\"st\": [" << n.number("texture.st[0]", r.texCoord.x) << ", "
            << n.number("texture.st[1]", r.texCoord.y)
            << "], \"texel\": " << n.vec("texture.texel", glm::vec3(r.texel))
            << ", \"alpha\": " << n.number("texture.alpha", r.texel.a)
            << ", \"modulates\": " << (r.textureModulates ? "true" : "false")
            << ", \"texel_on_gpu\": " << (r.texelOnGpu ? "true" : "false") << "}";
      if (r.material) {
        const scene::MaterialParams& m = *r.material;
        const char* model = m.model == scene::MaterialModel::Unlit      ? "unlit"
                            : m.model == scene::MaterialModel::Physical ? "physical"
                                                                        : "phong";
        out << ", \"material\": {\"model\": \"" << model
            << "\", \"diffuse\": " << n.vec("material.diffuse", m.diffuseColor)
            << ", \"specular\": " << n.vec("material.specular", m.specularColor)
            << ", \"emissive\": " << n.vec("material.emissive", m.emissiveColor)
            << ", \"shininess\": " << n.number("material.shininess", m.shininess)
            << ", \"ambient_intensity\": " << n.number("material.ambient_intensity", m.ambientIntensity)
            << ", \"transparency\": " << n.number("material.transparency", m.transparency)
            << ", \"metallic\": " << n.number("material.metallic", m.metallic)
            << ", \"roughness\": " << n.number("material.roughness", m.roughness) << "}";
      } else {
        out << ", \"material\": null";
      }
      out << ", \"emissive\": " << n.vec("emissive", r.emissive) << ", \"modes\": {";
      for (size_t k = 0; k < r.modes.size(); ++k) {
        const ModeResult& m = r.modes[k];
        const std::string at = std::string("modes.") + modeName(m.mode);
        out << (k ? ", " : "") << "\"" << modeName(m.mode) << "\": {\"normals\": [";
        for (size_t i = 0; i < m.normals.size(); ++i)
          out << (i ? ", " : "") << n.vec(at + ".normals[" + std::to_string(i) + "]", m.normals[i]);
        out << "], \"color\": " << n.vec(at + ".color", m.color)
            << ", \"levels\": " << jsonLevels(toLevels(m.color)) << ", \"lights\": [";
        for (size_t l = 0; l < m.lights.size(); ++l) {
          const LightTerm& t = m.lights[l];
          const std::string light = at + ".lights[" + std::to_string(l) + "].";
          out << (l ? ", " : "") << "{\"light\": " << jsonString(lightLabel(t))
              << ", \"index\": " << t.index << ", \"location\": " << n.vec(light + "location", t.location)
              << ", \"direction\": " << n.vec(light + "direction", t.direction)
              << ", \"n_dot_l\": " << n.number(light + "n_dot_l", t.NdotL)
              << ", \"n_dot_h\": " << n.number(light + "n_dot_h", t.NdotH)
              << ", \"attenuation\": " << n.number(light + "attenuation", t.attenuation)
              << ", \"spot\": " << n.number(light + "spot", t.spot)
              << ", \"ambient\": " << n.vec(light + "ambient", t.ambient)
              << ", \"diffuse\": " << n.vec(light + "diffuse", t.diffuse)
              << ", \"specular\": " << n.vec(light + "specular", t.specular);
          if (t.castsShadows) {
            out << ", \"shadow\": {\"intensity\": " << n.number(light + "shadow.intensity", t.shadowIntensity)
                << ", \"blocked_by\": ";
            if (t.blocker)
              out << "{\"def\": " << jsonString(t.blocker->def) << ", \"node\": " << jsonString(t.blocker->nodeType)
                  << ", \"file\": " << jsonString(t.blocker->loc.file) << ", \"line\": " << t.blocker->loc.line
                  << ", \"distance\": " << n.number(light + "shadow.blocked_by.distance", t.blockerDistance) << "}";
            else
              out << "null";
            out << ", \"shadowed\": " << (t.shadowed ? "true" : "false")
                << ", \"coverage\": " << n.number(light + "shadow.coverage", t.coverage) << "}";
          }
          out << "}";
        }
        out << "]";
        if (m.environment)
          out << ", \"environment\": {\"diffuse\": " << n.vec(at + ".environment.diffuse", m.environment->diffuse)
              << ", \"specular\": " << n.vec(at + ".environment.specular", m.environment->specular)
              << ", \"occlusion\": " << n.number(at + ".environment.occlusion", m.environment->occlusion) << "}";
        out << "}";
      }
      out << "}";
    }
    out << ", \"not_finite\": [";
    for (size_t k = 0; k < n.notFinite.size(); ++k)
      out << (k ? ", " : "") << "{\"field\": " << jsonString(n.notFinite[k].first)
          << ", \"value\": \"" << n.notFinite[k].second << "\"}";
    out << "]}";
  }
  out << "\n]\n";
  return out.str();
}

}  // namespace probe
