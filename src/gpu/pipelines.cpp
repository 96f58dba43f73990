#include "gpu/pipelines.h"

#include <chrono>

#include <array>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <unistd.h>
#include <string>
#include <vector>

#include "background_frag.h"
#include "background_vert.h"
#include "lines_vert.h"
#include "gpu/environment_maps.h"
#include "gpu/oit.h"
#include "mesh_frag.h"
#include "mesh_oit_frag.h"
#include "mesh_points_frag.h"
#include "mesh_variants.h"
#include "mesh_vert.h"
#include "shadow_vert.h"
#include "shared.h"

namespace gpu {
namespace {

VkShaderModule createShaderModule(VkDevice device, const uint32_t* code, size_t bytes) {
  VkShaderModuleCreateInfo info{.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
                                .codeSize = bytes,
                                .pCode = code};
  VkShaderModule module;
  VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &module));
  return module;
}

VkPrimitiveTopology primitiveTopology(scene::Topology t) {
  switch (t) {
    case scene::Topology::Lines: return VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
    case scene::Topology::Points: return VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
    default: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  }
}

// The cache file's data is only handed to the driver when its header names this device: the
// driver checks too, but a foreign file should never get that far.
std::vector<char> readCache(const std::filesystem::path& file,
                            const VkPhysicalDeviceProperties& props) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return {};
  std::vector<char> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t headerSize = 16 + VK_UUID_SIZE;
  if (data.size() < headerSize) return {};
  uint32_t vendor, deviceId;
  std::memcpy(&vendor, data.data() + 8, 4);
  std::memcpy(&deviceId, data.data() + 12, 4);
  if (vendor != props.vendorID || deviceId != props.deviceID ||
      std::memcmp(data.data() + 16, props.pipelineCacheUUID, VK_UUID_SIZE) != 0)
    return {};
  return data;
}

// The smallest precompiled mesh shader pair (cmake/mesh_variants.cmake) with every feature in
// `features`, in this shading mode; nullptr: none, the full shaders.
const MeshShaderVariant* meshVariant(Shading shading, uint32_t features) {
  for (const MeshShaderVariant* v = kMeshShaderVariants; v->shading >= 0; ++v)
    if (v->shading == static_cast<int32_t>(shading) && (features & ~v->features) == 0) return v;
  return nullptr;
}

// What every pipeline here shares: one viewport and scissor, filled polygons, and viewport,
// scissor, cull mode and front face as dynamic state (they change per draw or pass).
constexpr std::array<VkDynamicState, 4> kDynamicStates{VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR,
                                                       VK_DYNAMIC_STATE_CULL_MODE, VK_DYNAMIC_STATE_FRONT_FACE};
constexpr VkPipelineDynamicStateCreateInfo kDynamic{
    .sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO,
    .dynamicStateCount = static_cast<uint32_t>(kDynamicStates.size()),
    .pDynamicStates = kDynamicStates.data()};
constexpr VkPipelineViewportStateCreateInfo kViewport{
    .sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO, .viewportCount = 1, .scissorCount = 1};
constexpr VkPipelineRasterizationStateCreateInfo kRaster{
    .sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
    .polygonMode = VK_POLYGON_MODE_FILL,
    .lineWidth = 1.0f};

}  // namespace

std::filesystem::path pipelineCacheFile(const VkPhysicalDeviceProperties& props) {
  const char* off = std::getenv("VKX3D_PIPELINE_CACHE");
  if (off && std::string(off) == "off") return {};
  std::filesystem::path dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) dir = xdg;
  else if (const char* home = std::getenv("HOME"); home && *home)
    dir = std::filesystem::path(home) / ".cache";
  else return {};
  char name[64];
  std::snprintf(name, sizeof name, "pipelines-%04x-%04x.bin", props.vendorID, props.deviceID);
  return dir / "vkx3d" / name;
}

Pipelines::Pipelines(const Device& device) : device_(device) {
  try {
    // Storage buffers 0-6 (bindings.glsl), the shadow maps, the per-frame uniform buffer, the
    // environment light's two cubes and BRDF table, and the clip planes' and multi-textures'
    // storage buffers.
    std::array<VkDescriptorSetLayoutBinding, 14> scene{};
    for (uint32_t i = 0; i < scene.size(); ++i)
      scene[i] = {.binding = i,
                  .descriptorType = i == 8                ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER
                                    : i >= 7 && i <= 11   ? VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER
                                                          : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                  .descriptorCount = 1,
                  .stageFlags = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT};
    VkDescriptorSetLayoutCreateInfo sceneInfo{
        .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
        .bindingCount = static_cast<uint32_t>(scene.size()),
        .pBindings = scene.data()};
    VK_CHECK(vkCreateDescriptorSetLayout(device_.device, &sceneInfo, nullptr, &sceneSetLayout));
    // The surface, emissive, metallic-roughness and normal textures, the surface cube map, the
    // occlusion texture and a MultiTexture's stages 1-3 (bindings.glsl); the vertex stage too:
    // Gouraud shares baseColor().
    std::array<VkDescriptorSetLayoutBinding, 9> textures{};
    for (uint32_t i = 0; i < textures.size(); ++i)
      textures[i] = {.binding = i,
                     .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                     .descriptorCount = 1,
                     .stageFlags = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT};
    VkDescriptorSetLayoutCreateInfo textureInfo{
        .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
        .bindingCount = static_cast<uint32_t>(textures.size()),
        .pBindings = textures.data()};
    VK_CHECK(vkCreateDescriptorSetLayout(device_.device, &textureInfo, nullptr, &textureSetLayout));

    std::array<VkDescriptorSetLayout, 2> sets{sceneSetLayout, textureSetLayout};
    VkPushConstantRange push{.stageFlags = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                             .offset = 0,
                             .size = sizeof(GpuFrame)};
    VkPipelineLayoutCreateInfo layoutInfo{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                          .setLayoutCount = static_cast<uint32_t>(sets.size()),
                                          .pSetLayouts = sets.data(),
                                          .pushConstantRangeCount = 1,
                                          .pPushConstantRanges = &push};
    VK_CHECK(vkCreatePipelineLayout(device_.device, &layoutInfo, nullptr, &layout));
    VkDescriptorSetLayoutBinding faces{.binding = 0,
                                       .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                       .descriptorCount = kBackgroundFaces,
                                       .stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT};
    VkDescriptorSetLayoutCreateInfo facesInfo{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
                                              .bindingCount = 1,
                                              .pBindings = &faces};
    VK_CHECK(vkCreateDescriptorSetLayout(device_.device, &facesInfo, nullptr, &backgroundSetLayout));
    std::array<VkDescriptorSetLayout, 2> backgroundSets{sceneSetLayout, backgroundSetLayout};
    layoutInfo.pSetLayouts = backgroundSets.data();
    VK_CHECK(vkCreatePipelineLayout(device_.device, &layoutInfo, nullptr, &backgroundLayout));
    oitSetLayout = createOitSetLayout(device_.device);
    VkPipelineLayoutCreateInfo oitInfo{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                       .setLayoutCount = 1,
                                       .pSetLayouts = &oitSetLayout};
    VK_CHECK(vkCreatePipelineLayout(device_.device, &oitInfo, nullptr, &oitLayout));
    filterSetLayout = createEnvironmentFilterSetLayout(device_.device);
    filterLayout = createEnvironmentFilterLayout(device_.device, filterSetLayout);

    cacheFile_ = pipelineCacheFile(device_.properties);
    std::vector<char> initial = cacheFile_.empty() ? std::vector<char>{}
                                                   : readCache(cacheFile_, device_.properties);
    VkPipelineCacheCreateInfo cacheInfo{.sType = VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO,
                                        .initialDataSize = initial.size(),
                                        .pInitialData = initial.empty() ? nullptr : initial.data()};
    VK_CHECK(vkCreatePipelineCache(device_.device, &cacheInfo, nullptr, &cache_));
    loadedCacheSize_ = initial.size();
  } catch (...) {
    release();
    throw;
  }
}

Pipelines::~Pipelines() {
  saveCache();
  release();
}

void Pipelines::saveCache() {
  // Written to a temporary file and renamed, so processes running side by side never read a
  // half-written cache. A cache that cannot be written costs only time.
  if (!cacheFile_.empty() && cache_ && !pipelines_.empty()) {
    size_t size = 0;
    // A run whose pipelines all came from the cache adds nothing to it: rewriting the same
    // bytes would cost every later run a file write at exit (most of them, once warm).
    if (vkGetPipelineCacheData(device_.device, cache_, &size, nullptr) == VK_SUCCESS && size &&
        size != loadedCacheSize_) {
      std::vector<char> data(size);
      if (vkGetPipelineCacheData(device_.device, cache_, &size, data.data()) == VK_SUCCESS) {
        std::error_code ec;
        std::filesystem::create_directories(cacheFile_.parent_path(), ec);
        std::filesystem::path tmp = cacheFile_;
        tmp += "." + std::to_string(::getpid()) + ".tmp";
        std::ofstream out(tmp, std::ios::binary);
        if (out.write(data.data(), std::streamsize(size)) && (out.close(), !out.fail())) {
          std::filesystem::rename(tmp, cacheFile_, ec);
          loadedCacheSize_ = size;  // saved: a second call writes nothing new
        } else {
          std::filesystem::remove(tmp, ec);
        }
      }
    }
  }
}

void Pipelines::release() {
  for (auto& [key, pipeline] : pipelines_) vkDestroyPipeline(device_.device, pipeline, nullptr);
  pipelines_.clear();
  if (cache_) vkDestroyPipelineCache(device_.device, cache_, nullptr);
  if (layout) vkDestroyPipelineLayout(device_.device, layout, nullptr);
  if (backgroundLayout) vkDestroyPipelineLayout(device_.device, backgroundLayout, nullptr);
  if (backgroundSetLayout) vkDestroyDescriptorSetLayout(device_.device, backgroundSetLayout, nullptr);
  backgroundLayout = VK_NULL_HANDLE;
  backgroundSetLayout = VK_NULL_HANDLE;
  if (oitLayout) vkDestroyPipelineLayout(device_.device, oitLayout, nullptr);
  if (oitSetLayout) vkDestroyDescriptorSetLayout(device_.device, oitSetLayout, nullptr);
  oitLayout = VK_NULL_HANDLE;
  oitSetLayout = VK_NULL_HANDLE;
  if (filterLayout) vkDestroyPipelineLayout(device_.device, filterLayout, nullptr);
  if (filterSetLayout) vkDestroyDescriptorSetLayout(device_.device, filterSetLayout, nullptr);
  filterLayout = VK_NULL_HANDLE;
  filterSetLayout = VK_NULL_HANDLE;
  if (textureSetLayout) vkDestroyDescriptorSetLayout(device_.device, textureSetLayout, nullptr);
  if (sceneSetLayout) vkDestroyDescriptorSetLayout(device_.device, sceneSetLayout, nullptr);
  cache_ = VK_NULL_HANDLE;
  layout = VK_NULL_HANDLE;
  textureSetLayout = sceneSetLayout = VK_NULL_HANDLE;
}

VkPipeline Pipelines::get(PipelineKey key) {
  if (key.kind == PipelineKey::Kind::Shadow) key = {.kind = PipelineKey::Kind::Shadow};  // one
  else if (key.kind == PipelineKey::Kind::OitCompose) key = {.kind = key.kind, .samples = key.samples};
  else if (key.kind == PipelineKey::Kind::EnvironmentFilter) key = {.kind = key.kind};
  else if (key.kind == PipelineKey::Kind::Background || !specialized_) key.features = FEATURES_ALL;
  // Keys that get the same precompiled shaders share one pipeline (none has OIT's outputs).
  else if (const MeshShaderVariant* v = key.oit ? nullptr : meshVariant(key.shading, key.features))
    key.features = v->features;
  auto it = pipelines_.find(key);
  if (it != pipelines_.end()) return it->second;
  auto start = std::chrono::steady_clock::now();
  VkPipeline pipeline = create(key);
  creationSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  pipelines_.emplace(key, pipeline);
  return pipeline;
}

// Depth only, no culling (dynamic), the position attribute only, depth as OpenGL's (less, 1
// cleared): shadow_maps.h.
VkPipeline Pipelines::createShadow() {
  VkShaderModule vert = createShaderModule(device_.device, shadow_vert_spv, sizeof(shadow_vert_spv));
  VkPipelineShaderStageCreateInfo stage{.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                                        .stage = VK_SHADER_STAGE_VERTEX_BIT,
                                        .module = vert,
                                        .pName = "main"};
  VkVertexInputBindingDescription binding{.binding = 0,
                                          .stride = sizeof(GpuVertex),
                                          .inputRate = VK_VERTEX_INPUT_RATE_VERTEX};
  VkVertexInputAttributeDescription position{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(GpuVertex, position)};
  VkPipelineVertexInputStateCreateInfo vertexInput{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO,
      .vertexBindingDescriptionCount = 1,
      .pVertexBindingDescriptions = &binding,
      .vertexAttributeDescriptionCount = 1,
      .pVertexAttributeDescriptions = &position};
  VkPipelineInputAssemblyStateCreateInfo inputAssembly{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
      .topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST};
  VkPipelineMultisampleStateCreateInfo multisample{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
      .rasterizationSamples = VK_SAMPLE_COUNT_1_BIT};
  VkPipelineDepthStencilStateCreateInfo depth{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO,
      .depthTestEnable = VK_TRUE,
      .depthWriteEnable = VK_TRUE,
      .depthCompareOp = VK_COMPARE_OP_LESS};
  VkPipelineRenderingCreateInfo rendering{.sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO,
                                          .depthAttachmentFormat = kDepthFormat};
  VkGraphicsPipelineCreateInfo info{.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
                                    .pNext = &rendering,
                                    .stageCount = 1,
                                    .pStages = &stage,
                                    .pVertexInputState = &vertexInput,
                                    .pInputAssemblyState = &inputAssembly,
                                    .pViewportState = &kViewport,
                                    .pRasterizationState = &kRaster,
                                    .pMultisampleState = &multisample,
                                    .pDepthStencilState = &depth,
                                    .pDynamicState = &kDynamic,
                                    .layout = layout};
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkResult result = vkCreateGraphicsPipelines(device_.device, cache_, 1, &info, nullptr, &pipeline);
  vkDestroyShaderModule(device_.device, vert, nullptr);
  VK_CHECK(result);
  return pipeline;
}

VkPipeline Pipelines::create(const PipelineKey& key) {
  if (key.kind == PipelineKey::Kind::Shadow) return createShadow();
  if (key.kind == PipelineKey::Kind::OitCompose)
    return createOitComposePipeline(device_.device, cache_, oitLayout, key.samples);
  if (key.kind == PipelineKey::Kind::EnvironmentFilter)
    return createEnvironmentFilterPipeline(device_.device, cache_, filterLayout);
  const bool background = key.kind == PipelineKey::Kind::Background;
  // Lines are drawn as triangles by lines.vert, which pulls its own vertices.
  const bool lines = !background && key.topology == scene::Topology::Lines;
  const bool pulled = background || lines;
  // Precompiled mesh shaders have their constants frozen: the specialization info below
  // names constants they no longer have, which Vulkan ignores. Lines keep lines.vert.
  const MeshShaderVariant* variant =
      background || key.oit || key.features == FEATURES_ALL ? nullptr : meshVariant(key.shading, key.features);
  VkShaderModule vert =
      background ? createShaderModule(device_.device, background_vert_spv, sizeof(background_vert_spv))
      : lines    ? createShaderModule(device_.device, lines_vert_spv, sizeof(lines_vert_spv))
      : variant  ? createShaderModule(device_.device, variant->vert, variant->vertBytes)
                 : createShaderModule(device_.device, mesh_vert_spv, sizeof(mesh_vert_spv));
  // Points of PointProperties: mesh.frag built to write gl_SampleMask (shared.h).
  const bool sprites = !background && key.topology == scene::Topology::Points &&
                       (key.features & FEATURE_POINT_SIZE) != 0u;
  VkShaderModule frag = VK_NULL_HANDLE;
  try {
    frag = background
               ? createShaderModule(device_.device, background_frag_spv, sizeof(background_frag_spv))
           : variant ? createShaderModule(device_.device, variant->frag, variant->fragBytes)
           : key.oit ? createShaderModule(device_.device, mesh_oit_frag_spv, sizeof(mesh_oit_frag_spv))
           : sprites ? createShaderModule(device_.device, mesh_points_frag_spv, sizeof(mesh_points_frag_spv))
                     : createShaderModule(device_.device, mesh_frag_spv, sizeof(mesh_frag_spv));
  } catch (...) {
    vkDestroyShaderModule(device_.device, vert, nullptr);
    throw;
  }
  // Constant 0: SHADING; 1 + i: FEATURE bit i as a VkBool32 (bindings.glsl).
  std::array<uint32_t, 1 + FEATURE_COUNT> specValues{};
  std::array<VkSpecializationMapEntry, 1 + FEATURE_COUNT> entries{};
  specValues[0] = static_cast<uint32_t>(key.shading);
  for (uint32_t i = 0; i < specValues.size(); ++i) {
    if (i > 0) specValues[i] = (key.features >> (i - 1)) & 1u;
    entries[i] = {.constantID = i, .offset = uint32_t(i * sizeof(uint32_t)), .size = sizeof(uint32_t)};
  }
  VkSpecializationInfo spec{.mapEntryCount = uint32_t(entries.size()),
                            .pMapEntries = entries.data(),
                            .dataSize = sizeof(specValues),
                            .pData = specValues.data()};
  std::array<VkPipelineShaderStageCreateInfo, 2> stages{{
      {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
       .stage = VK_SHADER_STAGE_VERTEX_BIT, .module = vert, .pName = "main",
       .pSpecializationInfo = background ? nullptr : &spec},
      {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
       .stage = VK_SHADER_STAGE_FRAGMENT_BIT, .module = frag, .pName = "main",
       .pSpecializationInfo = background ? nullptr : &spec},
  }};

  VkVertexInputBindingDescription binding{.binding = 0,
                                          .stride = sizeof(GpuVertex),
                                          .inputRate = VK_VERTEX_INPUT_RATE_VERTEX};
  std::array<VkVertexInputAttributeDescription, 5> attributes{{
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(GpuVertex, position)},
      {1, 0, VK_FORMAT_R32_UINT, offsetof(GpuVertex, normal)},  // unpacked by mesh.vert
      {2, 0, VK_FORMAT_R32_UINT, offsetof(GpuVertex, faceNormal)},
      {3, 0, VK_FORMAT_R16G16B16A16_UNORM, offsetof(GpuVertex, color)},
      {4, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(GpuVertex, texCoord)},
  }};
  VkPipelineVertexInputStateCreateInfo vertexInput{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO,
      .vertexBindingDescriptionCount = pulled ? 0u : 1u,
      .pVertexBindingDescriptions = &binding,
      .vertexAttributeDescriptionCount = pulled ? 0u : uint32_t(attributes.size()),
      .pVertexAttributeDescriptions = attributes.data()};
  VkPipelineInputAssemblyStateCreateInfo inputAssembly{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
      .topology = pulled ? VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST : primitiveTopology(key.topology)};
  VkPipelineMultisampleStateCreateInfo multisample{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
      .rasterizationSamples = key.samples};
  VkPipelineDepthStencilStateCreateInfo depth{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO,
      .depthTestEnable = background ? VK_FALSE : VK_TRUE,
      .depthWriteEnable = (background || key.blended) ? VK_FALSE : VK_TRUE,
      .depthCompareOp = VK_COMPARE_OP_GREATER};  // reversed depth, see scene/camera.h
  VkPipelineColorBlendAttachmentState blendAttachment{
      .blendEnable = key.blended ? VK_TRUE : VK_FALSE,
      .srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA,
      .dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
      .colorBlendOp = VK_BLEND_OP_ADD,
      .srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE,
      .dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
      .alphaBlendOp = VK_BLEND_OP_ADD,
      // The background leaves alpha as cleared: 1 - transparency, or 0 when the caller asked
      // for a transparent background (FrameParams), so alpha says where a surface is drawn.
      .colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                        VK_COLOR_COMPONENT_B_BIT |
                        (background ? VkColorComponentFlags(0) : VkColorComponentFlags(VK_COLOR_COMPONENT_A_BIT))};
  const std::array<VkPipelineColorBlendAttachmentState, 2> oitBlend = oitBlendAttachments();
  VkPipelineColorBlendStateCreateInfo blend{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
      .attachmentCount = key.oit ? 2u : 1u,
      .pAttachments = key.oit ? oitBlend.data() : &blendAttachment};
  const std::array<VkFormat, 2> colorFormats{kColorFormat, kColorFormat};
  const std::array<VkFormat, 2> oitFormats{kOitAccumulatedFormat, kOitWeightFormat};
  VkPipelineRenderingCreateInfo rendering{.sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO,
                                          .colorAttachmentCount = key.oit ? 2u : 1u,
                                          .pColorAttachmentFormats = key.oit ? oitFormats.data() : colorFormats.data(),
                                          .depthAttachmentFormat = kDepthFormat};
  VkGraphicsPipelineCreateInfo info{.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
                                    .pNext = &rendering,
                                    .stageCount = static_cast<uint32_t>(stages.size()),
                                    .pStages = stages.data(),
                                    .pVertexInputState = &vertexInput,
                                    .pInputAssemblyState = &inputAssembly,
                                    .pViewportState = &kViewport,
                                    .pRasterizationState = &kRaster,
                                    .pMultisampleState = &multisample,
                                    .pDepthStencilState = &depth,
                                    .pColorBlendState = &blend,
                                    .pDynamicState = &kDynamic,
                                    .layout = background ? backgroundLayout : layout};
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkResult result = vkCreateGraphicsPipelines(device_.device, cache_, 1, &info, nullptr, &pipeline);
  vkDestroyShaderModule(device_.device, vert, nullptr);
  vkDestroyShaderModule(device_.device, frag, nullptr);
  VK_CHECK(result);
  return pipeline;
}

}  // namespace gpu
