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

// What the layer of a draw binds: the DrawList's own (a scene without layers, or the active
// layer), or those of another layer of a LayerSet.
struct Seen {
  const scene::Camera& camera;
  bool headlight;
  const scene::Fog& fog;
};
Seen seenBy(const scene::DrawList& list, const scene::Draw& draw) {
  if (list.layers.empty() || draw.layer == list.activeLayer) return {list.camera, list.headlight, list.fog};
  const scene::Layer& layer = list.layers[draw.layer];
  return {layer.camera, layer.headlight, layer.fog};
}

// The lights as the renderer applies them to this draw: its scoped lights, then the headlight.
std::vector<std::pair<int, scene::LightInstance>> lightsOf(const scene::DrawList& list,
                                                           const scene::Draw& draw, const Seen& seen) {
  std::vector<std::pair<int, scene::LightInstance>> out;
  for (uint32_t i : draw.lights) out.emplace_back(int(i), list.lights[i]);
  if (seen.headlight) out.emplace_back(-1, scene::headlightFor(seen.camera));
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
                const std::vector<std::pair<int, scene::LightInstance>>& lights, glm::vec3 eye,
                const scene::Fog& fog) {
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
      mode.color = fogged(fog, base, hit.position, eye);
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
      mode.color = scene::encodeGamma(fogged(fog, linear, hit.position, eye));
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
  const Seen seen = seenBy(list, draw);
  if (!list.layers.empty()) r.layer = list.layers[draw.layer].index;
  r.fog = seen.fog.type != scene::FogType::None && seen.fog.visibilityRange > 0.0f;
  const glm::vec3 eye = seen.camera.position();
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
                                                       .viewFromWorld = glm::inverse(seen.camera.worldFromView)});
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
  // A MultiTexture (scene/multi_texture.h): each stage's texel at its coordinates, combined
  // with OD before lighting, and in Gouraud with the lit colour (mesh.frag).
  const scene::MultiTextureParams* multi = draw.multiTexture ? &*draw.multiTexture : nullptr;
  glm::vec4 multiSpecular(1.0f);
  float alpha = 1.0f;
  if (multi) {
    const glm::vec3 normal = rendered == vkx3d::Shading::Flat ? hit.faceNormal : hit.normal;
    const glm::vec2 meshUv = b.x * hit.triangle[0].texCoord + b.y * hit.triangle[1].texCoord +
                             b.z * hit.triangle[2].texCoord;
    for (const scene::TextureStage& stage : multi->stages) {
      glm::vec2 st = meshUv;
      if (stage.texGen != scene::TextureGeneration::None)
        st = glm::vec2(scene::generatedTexCoord(stage.texGen, {.worldPosition = hit.position,
                                                               .worldNormal = hit.backFace ? -normal : normal,
                                                               .worldFromLocal = draw.worldFromLocal,
                                                               .viewFromWorld = glm::inverse(seen.camera.worldFromView)}));
      st = glm::vec2(stage.textureFromTexCoord * glm::vec4(st, 0.0f, 1.0f));
      glm::vec4 texel(1.0f);
      if (size_t(stage.texture) < list.textures.size()) {
        const scene::Texture& tex = list.textures[stage.texture];
        r.texelOnGpu |= tex.generated;
        if (!tex.generated && !tex.cube) texel = scene::sampleTexture(tex, st);
      }
      r.stageTexels.push_back(texel);
    }
    if (r.material) {
      alpha = 1.0f - r.material->transparency;
      if (r.material->model == scene::MaterialModel::Phong) multiSpecular = glm::vec4(r.material->specularColor, alpha);
      else multiSpecular.a = alpha;
    }
    if (!draw.material || draw.material->model == scene::MaterialModel::Phong)
      fragmentOD = glm::vec3(scene::combineStages(*multi, r.stageTexels, glm::vec4(fragmentOD, alpha), multiSpecular));
  }
  // Back faces of solid FALSE geometry are lit from their own side (mesh.frag flips N).
  const float side = hit.backFace ? -1.0f : 1.0f;
  const auto lights = lightsOf(list, draw, seen);
  if (r.material && r.material->model != scene::MaterialModel::Phong) {
    otherModel(r, list, draw, glm::vec3(vertexColor), uv, side, lights, eye, seen.fog);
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
      if (multi)  // the stages combine with the lit colour, which was lit with the untextured OD
        color = glm::clamp(glm::vec3(scene::combineStages(*multi, r.stageTexels,
                                                          glm::vec4(glm::clamp(color, 0.0f, 1.0f), alpha),
                                                          multiSpecular)),
                           0.0f, 1.0f);
      m.color = color;
    } else {
      glm::vec3 N = side * (s == vkx3d::Shading::Flat ? hit.faceNormal : hit.normal);
      m.normals.push_back(N);
      m.lights = terms(list, *draw.material, fragmentOD, hit.position, N, eye, lights);
      m.color = sumOf(*draw.material, m.lights);
    }
    m.color = fogged(seen.fog, m.color, hit.position, eye);
    r.modes.push_back(std::move(m));
  }
  r.diffuseColor = fragmentOD;
  if (r.lit) r.emissive = draw.material->emissiveColor;
  return r;
}

}  // namespace probe
