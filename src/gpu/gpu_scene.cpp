#include "gpu/gpu_scene.h"
#include "gpu/shader_features.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_inverse.hpp>

#include "gpu/cube_captures.h"
#include "gpu/gpu_vertex.h"
#include "gpu/texture_upload.h"
#include "shared.h"

namespace gpu {
namespace {

template <class T, class A>
VkDeviceSize bytes(const std::vector<T, A>& v) {
  return v.size() * sizeof(T);
}

// The textures a draw samples, as indices into GpuScene::textures (0: the white texel; the
// last one, 1 + the list's textures: a white cube): the surface, emissive,
// metallic-roughness, normal, cube-map and occlusion bindings of its texture set, then a
// MultiTexture's stages 1 to 3 (its stage 0 takes the surface binding).
using TextureSetKey = std::array<uint32_t, 9>;

TextureSetKey textureSetKey(const scene::DrawList& list, const scene::Draw& d) {
  auto slot = [](int32_t texture) { return texture >= 0 ? static_cast<uint32_t>(texture) + 1 : 0u; };
  const uint32_t whiteCube = static_cast<uint32_t>(list.textures.size()) + 1;
  const bool cube = d.texture >= 0 && list.textures[size_t(d.texture)].cube;
  TextureSetKey key{cube ? 0u : slot(d.texture), slot(d.emissiveTexture), slot(d.metallicRoughnessTexture),
                    slot(d.normalTexture), cube ? slot(d.texture) : whiteCube, slot(d.occlusionTexture),
                    0u, 0u, 0u};
  if (d.multiTexture) {
    const std::vector<scene::TextureStage>& stages = d.multiTexture->stages;
    for (size_t i = 0; i < stages.size() && i < scene::kMaxTextureStages; ++i)
      key[i == 0 ? 0 : 5 + i] = slot(stages[i].texture);
  }
  return key;
}

static_assert(uint32_t(scene::TextureMode::Off) == TEXTURE_MODE_OFF &&
              uint32_t(scene::TextureMode::DotProduct3) == TEXTURE_MODE_DOTPRODUCT3 &&
              uint32_t(scene::TextureSource::Factor) == TEXTURE_SOURCE_FACTOR &&
              uint32_t(scene::TextureFunction::AlphaReplicate) == TEXTURE_FUNCTION_ALPHAREPLICATE &&
              scene::kMaxTextureStages == MAX_TEXTURE_STAGES);

// (s, t, 1) -> (s', t'): the rows of a TextureTransform's affine part, translation in w.
std::array<glm::vec4, 2> textureRows(const glm::mat4& m) {
  return {glm::vec4(m[0][0], m[1][0], 0.0f, m[3][0]), glm::vec4(m[0][1], m[1][1], 0.0f, m[3][1])};
}

GpuMultiTexture gpuMultiTexture(const scene::MultiTextureParams& params) {
  GpuMultiTexture g{.factor = params.factor};
  g.stageCount = static_cast<uint32_t>(std::min(params.stages.size(), scene::kMaxTextureStages));
  for (uint32_t i = 0; i < MAX_TEXTURE_STAGES; ++i) {
    const scene::TextureStage stage = i < g.stageCount ? params.stages[i] : scene::TextureStage{};
    const std::array<glm::vec4, 2> rows = textureRows(stage.textureFromTexCoord);
    g.textureRows[2 * i] = rows[0];
    g.textureRows[2 * i + 1] = rows[1];
    g.stages[i] = uint32_t(stage.mode) | uint32_t(stage.alphaMode) << 8 |
                  uint32_t(stage.source) << 16 | uint32_t(stage.function) << 24;
    g.texGen[i] = static_cast<uint32_t>(stage.texGen);
  }
  return g;
}

static_assert(uint32_t(scene::TextureGeneration::Sphere) == TEXGEN_SPHERE &&
              uint32_t(scene::TextureGeneration::CoordEye) == TEXGEN_COORD_EYE &&
              uint32_t(scene::TextureGeneration::WorldSpaceReflectionVector) ==
                  TEXGEN_WORLDSPACEREFLECTIONVECTOR);

GpuDraw gpuDraw(const scene::Draw& d, const scene::Mesh& mesh, uint32_t firstLight,
                const scene::Texture* texture) {
  GpuDraw g{.worldFromLocal = d.worldFromLocal,
            .normalFromLocal = glm::mat4(glm::inverseTranspose(glm::mat3(d.worldFromLocal))),
            .textureRow0 = glm::vec4(1, 0, 0, 0),
            .textureRow1 = glm::vec4(0, 1, 0, 0),
            .firstLight = firstLight,
            .lightCount = static_cast<uint32_t>(d.lights.size()),
            .flags = mesh.hasColor ? DRAW_VERTEX_COLOR : 0u,
            .physical = glm::vec4(1.0f, 1.0f, d.alphaCutoff, 0.0f)};
  const bool pointsOrLines = mesh.topology != scene::Topology::Triangles;
  if (d.material) {
    const scene::MaterialParams& m = *d.material;
    g.model = static_cast<uint32_t>(m.model);
    if (m.model == scene::MaterialModel::Unlit) {
      // Not lit: the emissive colour is the colour, where unlit draws take theirs.
      g.diffuse = glm::vec4(m.emissiveColor, 1.0f - m.transparency);
    } else {
      g.diffuse = glm::vec4(m.diffuseColor, 1.0f - m.transparency);
      g.specular = glm::vec4(m.specularColor, m.shininess);
      g.emissive = glm::vec4(m.emissiveColor, m.ambientIntensity);
      g.physical.x = m.metallic;
      g.physical.y = m.roughness;
      g.physical.w = m.normalScale;
      g.occlusionStrength = m.occlusionStrength;
      g.flags |= DRAW_LIT;
    }
  } else {
    g.diffuse = glm::vec4(1.0f);
  }
  if (pointsOrLines) {
    g.flags |= DRAW_POINTS_LINES;
    g.physical.x = d.lineWidth;  // no metallic for an unlit line (shared.h)
    if (mesh.topology == scene::Topology::Points && d.pointSize) {  // nor specular for points
      g.flags |= DRAW_POINT_SIZE;
      g.specular = glm::vec4(d.pointSize->scaleFactor, d.pointSize->minValue, d.pointSize->maxValue, 0.0f);
      g.physical.x = d.pointSize->attenuation.x;
      g.physical.y = d.pointSize->attenuation.y;
      g.physical.w = d.pointSize->attenuation.z;
    }
  }
  if (texture) {
    g.flags |= DRAW_TEXTURE;
    if (texture->cube) g.flags |= DRAW_CUBE_TEXTURE;
    if (d.textureModulates) g.flags |= DRAW_TEXTURE_MODULATE;
  }
  if (d.emissiveTexture >= 0) g.flags |= DRAW_EMISSIVE_TEXTURE;
  if (d.metallicRoughnessTexture >= 0) g.flags |= DRAW_METALLIC_ROUGHNESS_TEXTURE;
  if (d.normalTexture >= 0) g.flags |= DRAW_NORMAL_TEXTURE;
  if (d.occlusionTexture >= 0) g.flags |= DRAW_OCCLUSION_TEXTURE;
  g.texGen = static_cast<uint32_t>(d.texGen);
  if (d.alphaMode == scene::AlphaMode::Opaque) g.flags |= DRAW_ALPHA_OPAQUE;
  if (d.alphaMode == scene::AlphaMode::Mask) g.flags |= DRAW_ALPHA_MASK;
  if (d.environmentLit) g.flags |= DRAW_ENVIRONMENT_LIGHT;
  // A backMaterial twin's faces are its front twin's: the front draw casts for both.
  if (d.castShadow && !d.backFacesOnly && mesh.topology == scene::Topology::Triangles)
    g.flags |= DRAW_CASTS_SHADOW;
  if (d.multiTexture) g.flags |= DRAW_MULTI_TEXTURE;
  // An opaque MultiTexture's stages may still make an alpha (flatten.cpp): it is drawn 1.
  if (d.multiTexture && !d.transparent) g.flags |= DRAW_ALPHA_OPAQUE;
  if (texture || d.emissiveTexture >= 0 || d.metallicRoughnessTexture >= 0 ||
      d.normalTexture >= 0 || d.occlusionTexture >= 0) {
    const std::array<glm::vec4, 2> rows = textureRows(d.textureFromLocalTexCoord);
    g.textureRow0 = rows[0];
    g.textureRow1 = rows[1];
  }
  return g;
}

GpuLight gpuLight(const scene::LightInstance& l) {
  return {.color = glm::vec4(l.color, l.intensity),
          .location = glm::vec4(l.location, 1.0f),
          .direction = glm::vec4(l.direction, 0.0f),
          .attenuation = glm::vec4(l.attenuation, l.radius),
          .params = {l.ambientIntensity, l.beamWidth, l.cutOffAngle, l.lightFromWorldScale},
          .type = static_cast<uint32_t>(l.type),
          .shadowMap = NO_SHADOW_MAP,  // placeShadowMaps() gives it one
          .shadowIntensity = l.shadowIntensity,
          .shadowBias = l.shadowBias,
          .shadowFromWorld = glm::mat4(1.0f)};
}

// Sky entries then ground entries: rgb and the angle each colour sits at (see background.frag).
std::vector<glm::vec4> backgroundEntries(const scene::Background& b) {
  std::vector<glm::vec4> out;
  auto add = [&](const std::vector<glm::vec3>& colors, const std::vector<float>& angles) {
    for (size_t i = 0; i < colors.size(); ++i)
      out.emplace_back(colors[i], i == 0 ? 0.0f : angles[i - 1]);
  };
  add(b.skyColor, b.skyAngle);
  add(b.groundColor, b.groundAngle);
  return out;
}

// One scene set (the storage buffers) and one texture set per distinct TextureSetKey.
void allocateSets(const Device& device, const Pipelines& pipelines, GpuScene& s) {
  const uint32_t textureSets = static_cast<uint32_t>(s.textureSetKeys.size());
  constexpr uint32_t kBindings = std::tuple_size_v<TextureSetKey>;
  std::array<VkDescriptorPoolSize, 3> sizes{
      {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 9},
       {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1},
       // + the shadow maps and environment light in the scene set, and the background's faces
       {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, textureSets * kBindings + 4 + kBackgroundFaces}}};
  VkDescriptorPoolCreateInfo poolInfo{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                      .maxSets = 2 + textureSets,
                                      .poolSizeCount = static_cast<uint32_t>(sizes.size()),
                                      .pPoolSizes = sizes.data()};
  VK_CHECK(vkCreateDescriptorPool(device.device, &poolInfo, nullptr, &s.pool));

  std::vector<VkDescriptorSetLayout> layouts(2 + textureSets, pipelines.textureSetLayout);
  layouts[0] = pipelines.sceneSetLayout;
  layouts.back() = pipelines.backgroundSetLayout;
  std::vector<VkDescriptorSet> sets(layouts.size());
  VkDescriptorSetAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                    .descriptorPool = s.pool,
                                    .descriptorSetCount = static_cast<uint32_t>(layouts.size()),
                                    .pSetLayouts = layouts.data()};
  VK_CHECK(vkAllocateDescriptorSets(device.device, &alloc, sets.data()));
  s.sceneSet = sets[0];
  s.backgroundSet = sets.back();
  s.textureSets.assign(sets.begin() + 1, sets.end() - 1);

  // The storage buffers by binding (bindings.glsl): 0 to 6, then the clip planes at 12 and
  // the multi-textures at 13.
  std::array<VkDescriptorBufferInfo, 9> buffers{{{s.draws.buffer, 0, VK_WHOLE_SIZE},
                                                 {s.lights.buffer, 0, VK_WHOLE_SIZE},
                                                 {s.lightIndices.buffer, 0, VK_WHOLE_SIZE},
                                                 {s.backgroundColors.buffer, 0, VK_WHOLE_SIZE},
                                                 {s.vertices.buffer, 0, VK_WHOLE_SIZE},
                                                 {s.indices.buffer, 0, VK_WHOLE_SIZE},
                                                 {s.instances.buffer, 0, VK_WHOLE_SIZE},
                                                 {s.clipPlanes.buffer, 0, VK_WHOLE_SIZE},
                                                 {s.multiTextures.buffer, 0, VK_WHOLE_SIZE}}};
  std::vector<VkDescriptorImageInfo> images;
  images.reserve(textureSets * kBindings);
  std::vector<VkWriteDescriptorSet> writes;
  for (uint32_t i = 0; i < buffers.size(); ++i)
    writes.push_back({.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                      .dstSet = s.sceneSet,
                      .dstBinding = i < 7 ? i : i + 5u,
                      .descriptorCount = 1,
                      .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                      .pBufferInfo = &buffers[i]});
  VkDescriptorImageInfo shadowMaps{s.shadowMaps.sampler, s.shadowMaps.depth.view,
                                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  writes.push_back({.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                    .dstSet = s.sceneSet,
                    .dstBinding = 7,
                    .descriptorCount = 1,
                    .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                    .pImageInfo = &shadowMaps});
  // The environment light's maps; without one, the white cube and texel (never read).
  const EnvironmentMaps& env = s.environment;
  const GpuTexture& whiteCube = s.textures.back();
  const std::array<VkDescriptorImageInfo, 3> environment{{
      {env.exists() ? env.sampler : whiteCube.sampler, env.exists() ? env.diffuse.view : whiteCube.image.view,
       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
      {env.exists() ? env.sampler : whiteCube.sampler, env.exists() ? env.specular.view : whiteCube.image.view,
       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
      {env.exists() ? env.sampler : s.textures[0].sampler, env.exists() ? env.brdfTable.view : s.textures[0].image.view,
       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}}};
  writes.push_back({.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                    .dstSet = s.sceneSet,
                    .dstBinding = 9,
                    .descriptorCount = uint32_t(environment.size()),
                    .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                    .pImageInfo = environment.data()});
  VkDescriptorBufferInfo view{s.view.buffer, 0, VK_WHOLE_SIZE};
  writes.push_back({.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                    .dstSet = s.sceneSet,
                    .dstBinding = 8,
                    .descriptorCount = 1,
                    .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                    .pBufferInfo = &view});
  std::array<VkDescriptorImageInfo, kBackgroundFaces> faces;
  for (uint32_t i = 0; i < kBackgroundFaces; ++i) {
    const int32_t t = s.background.faceTextures[i];
    const GpuTexture& face = s.textures[t >= 0 ? size_t(t) + 1 : 0];
    faces[i] = {face.sampler, face.image.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  }
  writes.push_back({.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                    .dstSet = s.backgroundSet,
                    .dstBinding = 0,
                    .descriptorCount = kBackgroundFaces,
                    .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                    .pImageInfo = faces.data()});
  for (uint32_t set = 0; set < textureSets; ++set)
    for (uint32_t binding = 0; binding < kBindings; ++binding) {
      const GpuTexture& t = s.textures[s.textureSetKeys[set][binding]];
      images.push_back({t.sampler, t.image.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
      writes.push_back({.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                        .dstSet = s.textureSets[set],
                        .dstBinding = binding,
                        .descriptorCount = 1,
                        .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                        .pImageInfo = &images.back()});
    }
  vkUpdateDescriptorSets(device.device, static_cast<uint32_t>(writes.size()), writes.data(), 0,
                         nullptr);
}

// Everything a GpuScene holds, computed on the CPU: where the meshes lie one after another in
// one vertex and one index buffer (their bytes are copied from the DrawList straight to the
// device, never gathered in a second host copy), the draws, the lights and the background.
struct SceneData {
  size_t vertexCount = 0, indexCount = 0;
  std::vector<MeshRange> meshes;
  std::vector<GpuDraw> draws;
  std::vector<uint32_t> lightIndices;
  std::vector<glm::vec4> clipPlanes;  // each draw's, one after another
  std::vector<GpuMultiTexture> multiTextures;  // the MultiTextured draws'
  std::vector<GpuLight> lights;
  std::vector<glm::vec4> background;
  std::vector<uint32_t> instances;
  std::vector<DrawCall> calls;
  std::vector<TextureSetKey> textureSets;  // distinct, in first-use order
  std::vector<ShadowMap> shadowMaps;
};

bool sameState(const DrawCall& a, const DrawCall& b) {
  return a.firstIndex == b.firstIndex && a.indexCount == b.indexCount &&
         a.vertexOffset == b.vertexOffset && a.topology == b.topology && a.cullMode == b.cullMode &&
         a.frontFace == b.frontFace && a.transparent == b.transparent &&
         a.textureSet == b.textureSet && a.layer == b.layer;  // castsShadow: shadow.vert asks each instance
}

// The instance slots: opaque draws in scene order, then transparent ones. A run of opaque draws
// of one mesh with one state becomes one call of consecutive slots (see DrawCall).
void groupInstances(std::vector<DrawCall> perDraw, SceneData& d) {
  d.instances.reserve(perDraw.size());
  d.calls.reserve(perDraw.size());
  for (bool transparent : {false, true})
    for (DrawCall& call : perDraw) {
      if (call.transparent != transparent) continue;
      call.firstInstance = static_cast<uint32_t>(d.instances.size());
      call.instanceCount = 1;
      d.instances.push_back(call.draw);
      if (!transparent && !d.calls.empty() && sameState(d.calls.back(), call)) {
        ++d.calls.back().instanceCount;
        d.calls.back().castsShadow |= call.castsShadow;
      } else
        d.calls.push_back(call);
    }
}

SceneData sceneData(const scene::DrawList& list) {
  SceneData d;
  size_t& vertexCount = d.vertexCount;
  size_t& indexCount = d.indexCount;
  d.meshes.reserve(list.meshes.size());
  for (const scene::Mesh& mesh : list.meshes) {
    d.meshes.push_back({.firstVertex = static_cast<uint32_t>(vertexCount),
                        .vertexCount = static_cast<uint32_t>(mesh.vertices.size()),
                        .firstIndex = static_cast<uint32_t>(indexCount),
                        .indexCount = static_cast<uint32_t>(mesh.indices.size())});
    vertexCount += mesh.vertices.size();
    indexCount += mesh.indices.size();
  }
  std::vector<DrawCall> perDraw;
  perDraw.reserve(list.draws.size());
  d.draws.reserve(list.draws.size());
  for (uint32_t i = 0; i < list.draws.size(); ++i) {
    const scene::Draw& draw = list.draws[i];
    const scene::Mesh& mesh = list.meshes[draw.mesh];
    const scene::Texture* texture = draw.texture >= 0 ? &list.textures[draw.texture] : nullptr;
    TextureSetKey key = textureSetKey(list, draw);
    auto known = std::find(d.textureSets.begin(), d.textureSets.end(), key);
    if (known == d.textureSets.end()) known = d.textureSets.insert(known, key);
    const auto textureSet = static_cast<uint32_t>(known - d.textureSets.begin());
    d.draws.push_back(gpuDraw(draw, mesh, static_cast<uint32_t>(d.lightIndices.size()), texture));
    d.draws.back().firstIndex = d.meshes[draw.mesh].firstIndex;
    d.draws.back().vertexOffset = static_cast<int32_t>(d.meshes[draw.mesh].firstVertex);
    d.lightIndices.insert(d.lightIndices.end(), draw.lights.begin(), draw.lights.end());
    d.draws.back().firstClipPlane = static_cast<uint32_t>(d.clipPlanes.size());
    d.draws.back().clipPlaneCount = static_cast<uint32_t>(draw.clipPlanes.size());
    for (uint32_t c : draw.clipPlanes) d.clipPlanes.push_back(list.clipPlanes[c].plane);
    if (draw.multiTexture) {
      d.draws.back().multiTexture = static_cast<uint32_t>(d.multiTextures.size());
      d.multiTextures.push_back(gpuMultiTexture(*draw.multiTexture));
    }
    // A mirroring transform turns counter-clockwise faces clockwise on screen.
    bool mirrored = glm::determinant(glm::mat3(draw.worldFromLocal)) < 0.0f;
    bool culled = draw.solid && mesh.topology == scene::Topology::Triangles;
    perDraw.push_back({.draw = i,
                       .firstIndex = d.meshes[draw.mesh].firstIndex,
                       .indexCount = static_cast<uint32_t>(mesh.indices.size()),
                       .vertexOffset = static_cast<int32_t>(d.meshes[draw.mesh].firstVertex),
                       .topology = mesh.topology,
                       .cullMode = VkCullModeFlags(draw.backFacesOnly ? VK_CULL_MODE_FRONT_BIT
                                                   : culled           ? VK_CULL_MODE_BACK_BIT
                                                                      : VK_CULL_MODE_NONE),
                       .frontFace = mirrored ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE,
                       .transparent = draw.transparent,
                       .textureSet = textureSet,
                       .generatedTexture = texture && texture->generated ? draw.texture + 1 : -1,
                       .castsShadow = (d.draws.back().flags & DRAW_CASTS_SHADOW) != 0u,
                       .worldCenter = glm::vec3(draw.worldFromLocal * glm::vec4(mesh.bounds.center(), 1.0f)),
                       .layer = draw.layer});
  }
  groupInstances(std::move(perDraw), d);
  for (const scene::LightInstance& l : list.lights) d.lights.push_back(gpuLight(l));
  d.shadowMaps = placeShadowMaps(list, d.lights);
  d.background = backgroundEntries(list.background);
  return d;
}

// A mesh's vertices and indices, into its range of the shared buffers.
void addMeshUploads(const GpuScene& s, const scene::Mesh& mesh, const MeshRange& r,
                    std::vector<BufferUpload>& uploads) {
  uploads.push_back({.destination = &s.vertices,
                     .data = &mesh,
                     .size = mesh.vertices.size() * sizeof(GpuVertex),
                     .offset = r.firstVertex * sizeof(GpuVertex),
                     .write = writeGpuVertices});
  uploads.push_back({&s.indices, mesh.indices.data(), bytes(mesh.indices),
                     r.firstIndex * sizeof(uint32_t)});
}

void fill(const Device& device, const Pipelines& pipelines, const scene::DrawList& list,
          const GpuSceneOptions& options, GpuScene& s) {
  s.background = list.background;
  s.fog = list.fog;
  s.layers = list.layers;
  s.layerOrder = list.layerOrder;
  s.activeLayer = list.activeLayer;
  s.features = shaderFeatures(list);
  SceneData d = sceneData(list);
  s.calls = std::move(d.calls);
  s.meshes = std::move(d.meshes);
  s.textureSetKeys = std::move(d.textureSets);
  s.shadowMaps = createShadowMaps(device, std::move(d.shadowMaps));

  const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  // Also storage buffers: lines.vert pulls its vertices from them.
  s.vertices = createDeviceBuffer(device, d.vertexCount * sizeof(GpuVertex),
                                  VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | storage);
  s.indices = createDeviceBuffer(device, d.indexCount * sizeof(uint32_t),
                                 VK_BUFFER_USAGE_INDEX_BUFFER_BIT | storage);
  s.draws = createDeviceBuffer(device, bytes(d.draws), storage);
  s.lights = createDeviceBuffer(device, bytes(d.lights), storage);
  s.lightIndices = createDeviceBuffer(device, bytes(d.lightIndices), storage);
  s.clipPlanes = createDeviceBuffer(device, bytes(d.clipPlanes), storage);
  s.multiTextures = createDeviceBuffer(device, bytes(d.multiTextures), storage);
  s.backgroundColors = createDeviceBuffer(device, bytes(d.background), storage);
  s.instances = createDeviceBuffer(device, bytes(d.instances), storage);
  s.view = createDeviceBuffer(device, sizeof(GpuView), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
  std::vector<BufferUpload> uploads;
  for (size_t m = 0; m < list.meshes.size(); ++m) addMeshUploads(s, list.meshes[m], s.meshes[m], uploads);
  uploads.insert(uploads.end(), {{&s.draws, d.draws.data(), bytes(d.draws)},
                         {&s.lights, d.lights.data(), bytes(d.lights)},
                         {&s.lightIndices, d.lightIndices.data(), bytes(d.lightIndices)},
                         {&s.clipPlanes, d.clipPlanes.data(), bytes(d.clipPlanes)},
                         {&s.multiTextures, d.multiTextures.data(), bytes(d.multiTextures)},
                         {&s.backgroundColors, d.background.data(), bytes(d.background)},
                         {&s.instances, d.instances.data(), bytes(d.instances)}});
  uploadBuffers(device, uploads);
  s.drawData = std::move(d.draws);
  s.lightData = std::move(d.lights);
  s.lightIndexData = std::move(d.lightIndices);
  s.clipPlaneData = std::move(d.clipPlanes);
  s.multiTextureData = std::move(d.multiTextures);
  s.backgroundData = std::move(d.background);
  s.instanceData = std::move(d.instances);

  // Texture 0 is one white texel, bound for untextured draws (the shader ignores it), and the
  // last a white cube, bound where a draw has no cube map.
  scene::Texture white{.width = 1, .height = 1, .channels = 4, .rgba = {255, 255, 255, 255}};
  scene::Texture whiteCube = white;
  whiteCube.cube = true;
  whiteCube.rgba.resize(6 * 4, 255);
  std::vector<const scene::Texture*> textures{&white};
  for (const scene::Texture& t : list.textures) textures.push_back(&t);
  textures.push_back(&whiteCube);
  s.textures.reserve(textures.size());
  for (const scene::Texture* t : textures) {
    s.textures.emplace_back();
    if (t->generated) {
      createGeneratedCubeImage(device, *t, s.textures.back());
      s.textures.back().sampler = createSampler(device, t->sampling, 1, options.textureFilter);
    } else {
      uploadTexture(device, *t, options.textureFilter, s.textures.back());
    }
  }
  s.captures = createCubeCaptures(device, list, s.textures);
  if (list.environment) {
    const uint32_t source = list.environment->texture;
    s.environment = createEnvironmentMaps(device, pipelines, list, s.textures[source + 1].image,
                                          list.textures[source].width);
  }
  allocateSets(device, pipelines, s);
}

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), bytes(a)) == 0);
}

bool sameLayout(const GpuScene& s, const SceneData& d, const scene::DrawList& list) {
  if (s.meshes.size() != d.meshes.size() || s.drawData.size() != d.draws.size() ||
      s.lightData.size() != d.lights.size() || s.lightIndexData.size() != d.lightIndices.size() ||
      s.clipPlaneData.size() != d.clipPlanes.size() ||
      s.multiTextureData.size() != d.multiTextures.size() ||
      s.backgroundData.size() != d.background.size() || s.textures.size() != list.textures.size() + 2 ||
      list.texelsChanged ||
      s.textureSetKeys != d.textureSets || s.shadowMaps.maps.size() != d.shadowMaps.size() ||
      s.background.faceTextures != list.background.faceTextures ||
      s.captures.size() != list.generatedCubes.size() ||
      s.environment.exists() != list.environment.has_value() ||
      (list.environment && s.environment.sourceTexture != list.environment->texture))
    return false;
  for (size_t i = 0; i < d.meshes.size(); ++i)
    if (s.meshes[i].vertexCount != d.meshes[i].vertexCount ||
        s.meshes[i].indexCount != d.meshes[i].indexCount)
      return false;
  return true;
}

}  // namespace

GpuScene createGpuScene(const Device& device, const Pipelines& pipelines,
                        const scene::DrawList& drawList, const GpuSceneOptions& options) {
  GpuScene s;
  try {
    s.options = options;
    fill(device, pipelines, drawList, options, s);
  } catch (...) {
    destroyGpuScene(device, s);
    throw;
  }
  return s;
}

GpuUpdate updateGpuScene(const Device& device, const Pipelines& pipelines, GpuScene& s,
                         const scene::DrawList& list, const std::vector<uint32_t>& rebuiltMeshes) {
  SceneData d = sceneData(list);
  GpuUpdate update;
  if (!sameLayout(s, d, list)) {
    GpuSceneOptions options = s.options;
    destroyGpuScene(device, s);
    s = createGpuScene(device, pipelines, list, options);
    update.recreated = true;
    return update;
  }
  std::vector<BufferUpload> uploads;
  for (uint32_t m : rebuiltMeshes) {
    if (m >= d.meshes.size()) continue;
    addMeshUploads(s, list.meshes[m], d.meshes[m], uploads);
    ++update.meshes;
  }
  auto replace = [&](const Buffer& buffer, auto& kept, auto& now, bool& flag) {
    if (sameBytes(kept, now)) return;
    kept = std::move(now);
    uploads.push_back({&buffer, kept.data(), bytes(kept)});
    flag = true;
  };
  replace(s.draws, s.drawData, d.draws, update.draws);
  replace(s.lights, s.lightData, d.lights, update.lights);
  replace(s.lightIndices, s.lightIndexData, d.lightIndices, update.lightIndices);
  replace(s.clipPlanes, s.clipPlaneData, d.clipPlanes, update.clipPlanes);
  replace(s.multiTextures, s.multiTextureData, d.multiTextures, update.multiTextures);
  replace(s.backgroundColors, s.backgroundData, d.background, update.background);
  replace(s.instances, s.instanceData, d.instances, update.instances);
  for (const BufferUpload& u : uploads) update.bytes += u.size;
  uploadBuffers(device, uploads);
  s.calls = std::move(d.calls);
  s.shadowMaps.maps = std::move(d.shadowMaps);  // where the lights look now
  s.background = list.background;
  s.fog = list.fog;
  s.layers = list.layers;
  s.layerOrder = list.layerOrder;
  s.activeLayer = list.activeLayer;
  s.features = shaderFeatures(list);
  if (list.environment) {  // how the environment light turns and how bright it is now
    s.environment.cubeFromWorld = list.environment->cubeFromWorld;
    s.environment.color = list.environment->color;
  }
  for (size_t i = 0; i < s.captures.size(); ++i) {  // where the cubes are now
    s.captures[i].worldFromCube = list.generatedCubes[i].worldFromCube;
    s.captures[i].update = list.generatedCubes[i].update;
  }
  return update;
}

void destroyGpuScene(const Device& device, GpuScene& s) {
  for (GpuTexture& t : s.textures) {
    destroyImage(device, t.image);
    if (t.sampler) vkDestroySampler(device.device, t.sampler, nullptr);
  }
  if (s.pool) vkDestroyDescriptorPool(device.device, s.pool, nullptr);
  destroyShadowMaps(device, s.shadowMaps);
  destroyCubeCaptures(device, s.captures);
  destroyEnvironmentMaps(device, s.environment);
  for (Buffer* b : {&s.vertices, &s.indices, &s.draws, &s.lights, &s.lightIndices,
                    &s.clipPlanes, &s.multiTextures, &s.backgroundColors, &s.instances, &s.view})
    destroyBuffer(device, *b);
  s = {};
}

}  // namespace gpu
