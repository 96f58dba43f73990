// Graphics pipelines keyed by the state that varies between draws, made on first use through a
// VkPipelineCache kept on disk ($XDG_CACHE_HOME/vkx3d, else ~/.cache/vkx3d), so a later process
// skips the compilation the driver lets it skip. Also owns the layouts every pipeline shares.
#pragma once
#include <vulkan/vulkan.h>

#include <filesystem>
#include <map>
#include <tuple>

#include "base/render_modes.h"
#include "gpu/device.h"
#include "scene/drawlist.h"
#include "shared.h"

namespace gpu {

using vkx3d::Shading;  // base/render_modes.h
using vkx3d::ToneMapping;

constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;  // no sRGB: X3D colours as is
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr uint32_t kBackgroundFaces = 6;  // scene::Background::faceTextures

struct PipelineKey {
  // Shadow: depth only, into a shadow map (shadow_maps.h); shading, topology, blending, samples
  // and features are ignored. OitCompose: --oit's last pass (oit.h), at `samples`.
  // EnvironmentFilter: an EnvironmentLight's prefilter (environment_maps.h); nothing else counts.
  enum class Kind { Mesh, Background, Shadow, OitCompose, EnvironmentFilter } kind = Kind::Mesh;
  Shading shading = Shading::Phong;
  scene::Topology topology = scene::Topology::Triangles;
  bool blended = false;  // transparent: alpha blending, no depth writes
  bool oit = false;      // blended into --oit's two targets (oit.h) instead of the colour
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  // FEATURE_* bits (shaders/shared.h) the mesh shaders are specialized to; ignored for the
  // background.
  uint32_t features = FEATURES_ALL;
  // Cull mode and front face are dynamic state: they change per draw without a new pipeline.
  auto tie() const { return std::tie(kind, shading, topology, blended, oit, samples, features); }
  bool operator<(const PipelineKey& o) const { return tie() < o.tie(); }
};

class Pipelines {
 public:
  explicit Pipelines(const Device& device);
  ~Pipelines();  // writes the cache back to disk (saveCache())
  // Writes the cache to disk when this process added to it (also before an exit that skips
  // the destructor: process_exit.h).
  void saveCache();
  Pipelines(const Pipelines&) = delete;
  Pipelines& operator=(const Pipelines&) = delete;

  VkPipeline get(PipelineKey key);
  // Off: every mesh pipeline has all features, one pipeline for any scene (tests compare the
  // two). On by default, batches included: 48 course scenes render in 0.83 s specialized
  // against 1.47 s with the one full pipeline, though they make more pipelines.
  void setSpecialized(bool on) { specialized_ = on; }
  // Seconds spent making pipelines so far (for --stats; a cache hit costs nothing here).
  double creationSeconds() const { return creationSeconds_; }

  VkDescriptorSetLayout sceneSetLayout = VK_NULL_HANDLE;    // set 0: draws, lights, background, shadow maps
  VkDescriptorSetLayout textureSetLayout = VK_NULL_HANDLE;  // set 1: one sampled texture
  VkPipelineLayout layout = VK_NULL_HANDLE;                 // + the 128-byte frame block
  // The background pass: set 0 as above, set 1 the panorama's six faces (background.frag).
  VkDescriptorSetLayout backgroundSetLayout = VK_NULL_HANDLE;
  VkPipelineLayout backgroundLayout = VK_NULL_HANDLE;
  // The OIT compose pass: set 0 its two targets (oit.h).
  VkDescriptorSetLayout oitSetLayout = VK_NULL_HANDLE;
  VkPipelineLayout oitLayout = VK_NULL_HANDLE;
  // The environment prefilter: set 0 the source cube, + its GpuFilterFrame (environment_maps.h).
  VkDescriptorSetLayout filterSetLayout = VK_NULL_HANDLE;
  VkPipelineLayout filterLayout = VK_NULL_HANDLE;

 private:
  VkPipeline create(const PipelineKey& key);
  VkPipeline createShadow();
  void release();

  const Device& device_;
  VkPipelineCache cache_ = VK_NULL_HANDLE;
  std::filesystem::path cacheFile_;  // empty: no cache on disk
  std::map<PipelineKey, VkPipeline> pipelines_;
  double creationSeconds_ = 0;
  bool specialized_ = true;
  size_t loadedCacheSize_ = 0;  // bytes read from cacheFile_ at start
};

// Where the pipeline cache lives; VKX3D_PIPELINE_CACHE=off disables it.
std::filesystem::path pipelineCacheFile(const VkPhysicalDeviceProperties& properties);

}  // namespace gpu
