// Buffer layouts shared by the GLSL shaders and the C++ renderer (std140/std430 compatible:
// only vec4, mat4 and 4-byte scalars in groups of four). Included by both languages.
#ifndef VKX3D_SHADERS_SHARED_H
#define VKX3D_SHADERS_SHARED_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
namespace gpu {
using vec4 = glm::vec4;
using mat4 = glm::mat4;
using uint = uint32_t;
#endif

#define SHADING_FLAT 0
#define SHADING_GOURAUD 1
#define SHADING_PHONG 2

#define LIGHT_DIRECTIONAL 0u
#define LIGHT_POINT 1u
#define LIGHT_SPOT 2u

#define DRAW_LIT 1u               // has a Material; otherwise unlit
#define DRAW_VERTEX_COLOR 2u      // vertex colours replace the diffuse colour (or are the colour)
#define DRAW_TEXTURE 4u           // an RGB(A) texture replaces the diffuse colour (X3D 3)
#define DRAW_TEXTURE_MODULATE 8u  // ... multiplies it instead (X3D 4, or one or two channels)
#define DRAW_POINTS_LINES 16u     // points and lines: unlit, emissiveColor or the vertex colour
#define DRAW_EMISSIVE_TEXTURE 32u         // texture binding 1 multiplies the emissive colour
#define DRAW_METALLIC_ROUGHNESS_TEXTURE 64u  // binding 2: B scales metallic, G roughness
#define DRAW_ALPHA_OPAQUE 128u    // alphaMode OPAQUE: alpha 1
#define DRAW_ALPHA_MASK 256u      // alphaMode MASK: discard below alphaCutoff, else alpha 1
#define DRAW_NORMAL_TEXTURE 512u  // binding 3: tangent-space normals (per fragment only)
#define DRAW_CASTS_SHADOW 1024u   // Shape.castShadow: drawn into the shadow maps (shadow.vert)
#define DRAW_CUBE_TEXTURE 2048u   // the surface texture is a cube map (texture binding 4)
#define DRAW_ENVIRONMENT_LIGHT 4096u  // a PhysicalMaterial the EnvironmentLight reaches
#define DRAW_OCCLUSION_TEXTURE 8192u  // binding 5: R darkens the EnvironmentLight's light
#define DRAW_POINT_SIZE 16384u    // points with PointProperties: specular and physical hold it
#define DRAW_MULTI_TEXTURE 32768u  // a MultiTexture: GpuDraw::multiTexture, texture bindings 0, 6-8

// Shader features a scene may need (gpu/shader_features.h): each is a specialization constant
// of the mesh shaders (bindings.glsl), so a pipeline made for scenes without one has none of
// its code for the driver to compile and run (lavapipe's LLVM compiles per pipeline). A draw
// flag whose feature is off is never set; the flags still choose per draw within a pipeline.
#define FEATURE_LIT 1u               // a Material or PhysicalMaterial (lighting at all)
#define FEATURE_PHYSICAL 2u          // a PhysicalMaterial
#define FEATURE_TEXTURE 4u           // DRAW_TEXTURE
#define FEATURE_EMISSIVE_TEXTURE 8u  // DRAW_EMISSIVE_TEXTURE
#define FEATURE_METALLIC_ROUGHNESS_TEXTURE 16u
#define FEATURE_NORMAL_TEXTURE 32u
#define FEATURE_LIGHTS 64u           // light nodes (beyond the headlight)
#define FEATURE_FOG 128u
#define FEATURE_ALPHA_MODE 256u      // DRAW_ALPHA_OPAQUE or DRAW_ALPHA_MASK (MASK discards)
// What the fragment shader reads of the vertices beyond the normal: each interpolated input
// costs lavapipe per triangle and per pixel (a fifth of a 1M-triangle frame for these two).
#define FEATURE_VERTEX_COLOR 512u    // DRAW_VERTEX_COLOR: inColor
// inWorldPosition: the eye vector of a specular colour, point and spot lights, fog, normal
// textures and PhysicalMaterial need the fragment's position.
#define FEATURE_POSITION 1024u
// --tone-mapping or --exposure (a render option, not the scene's: gpu/renderer.cpp adds it).
#define FEATURE_TONE_MAPPING 2048u
#define FEATURE_SHADOWS 4096u  // a light with shadows lights a draw (scene/shadows.h)
#define FEATURE_TEXTURE_GENERATION 8192u  // GpuDraw::texGen: a TextureCoordinateGenerator
#define FEATURE_ENVIRONMENT_LIGHT 16384u  // DRAW_ENVIRONMENT_LIGHT (gpu/environment_maps.h)
#define FEATURE_CLIP_PLANES 32768u  // GpuDraw::clipPlaneCount: ClipPlanes discard fragments
// DRAW_POINT_SIZE: points of PointProperties, round (the pipelines of such points take
// mesh.frag built with POINT_SPRITES, which writes gl_SampleMask).
#define FEATURE_POINT_SIZE 65536u
#define FEATURE_MULTI_TEXTURE 131072u  // DRAW_MULTI_TEXTURE
#define FEATURE_COUNT 18
#define FEATURES_ALL 262143u

// GpuLight::shadowMap of a light without one.
#define NO_SHADOW_MAP 0xffffffffu
// Texels on a side of each shadow map (scene::kShadowMapSize, X_ITE's default).
#define SHADOW_MAP_SIZE 1024

// GpuFrame::toneMapping (tone_mapping.glsl), as X_ITE's ToneMapping option names them.
#define TONE_MAPPING_NONE 0u
#define TONE_MAPPING_ACES_NARKOWICZ 1u
#define TONE_MAPPING_ACES_HILL 2u
#define TONE_MAPPING_ACES_HILL_EXPOSURE_BOOST 3u
#define TONE_MAPPING_KHR_PBR_NEUTRAL 4u

// GpuDraw::model: which lighting equation (X3D 4 17.2.2).
#define MODEL_PHONG 0u     // Material
#define MODEL_UNLIT 1u     // UnlitMaterial: the colour is emissiveColor (in `diffuse`)
#define MODEL_PHYSICAL 2u  // PhysicalMaterial: glTF metallic-roughness

// GpuDraw::texGen (scene::TextureGeneration): texture coordinates made per fragment.
#define TEXGEN_NONE 0u
#define TEXGEN_SPHERE 1u
#define TEXGEN_CAMERASPACENORMAL 2u
#define TEXGEN_CAMERASPACEPOSITION 3u
#define TEXGEN_CAMERASPACEREFLECTIONVECTOR 4u
#define TEXGEN_SPHERE_LOCAL 5u
#define TEXGEN_COORD 6u
#define TEXGEN_COORD_EYE 7u
#define TEXGEN_WORLDSPACENORMAL 8u
#define TEXGEN_WORLDSPACEREFLECTIONVECTOR 9u

// GpuMultiTexture::stages (scene::TextureMode, TextureSource, TextureFunction): a stage's RGB
// mode in bits 0-7, its alpha mode in 8-15, source in 16-23, function in 24-31.
#define TEXTURE_MODE_REPLACE 0u
#define TEXTURE_MODE_MODULATE 1u
#define TEXTURE_MODE_MODULATE2X 2u
#define TEXTURE_MODE_MODULATE4X 3u
#define TEXTURE_MODE_ADD 4u
#define TEXTURE_MODE_ADDSIGNED 5u
#define TEXTURE_MODE_ADDSIGNED2X 6u
#define TEXTURE_MODE_ADDSMOOTH 7u
#define TEXTURE_MODE_SUBTRACT 8u
#define TEXTURE_MODE_BLENDDIFFUSEALPHA 9u
#define TEXTURE_MODE_BLENDTEXTUREALPHA 10u
#define TEXTURE_MODE_BLENDFACTORALPHA 11u
#define TEXTURE_MODE_BLENDCURRENTALPHA 12u
#define TEXTURE_MODE_MODULATEALPHA_ADDCOLOR 13u
#define TEXTURE_MODE_MODULATEINVALPHA_ADDCOLOR 14u
#define TEXTURE_MODE_MODULATEINVCOLOR_ADDALPHA 15u
#define TEXTURE_MODE_DOTPRODUCT3 16u
#define TEXTURE_MODE_SELECTARG1 17u
#define TEXTURE_MODE_SELECTARG2 18u
#define TEXTURE_MODE_OFF 19u
#define TEXTURE_SOURCE_DEFAULT 0u  // the stage's texel
#define TEXTURE_SOURCE_DIFFUSE 1u
#define TEXTURE_SOURCE_SPECULAR 2u
#define TEXTURE_SOURCE_FACTOR 3u
#define TEXTURE_FUNCTION_DEFAULT 0u
#define TEXTURE_FUNCTION_COMPLEMENT 1u
#define TEXTURE_FUNCTION_ALPHAREPLICATE 2u
#define MAX_TEXTURE_STAGES 4u  // scene::kMaxTextureStages

#define FOG_NONE 0u
#define FOG_LINEAR 1u
#define FOG_EXPONENTIAL 2u

// Per-frame data, in the push-constant block (128 bytes, lavapipe's limit): a moving camera
// or headlight costs no upload.
struct GpuFrame {
  mat4 clipFromWorld;
  vec4 eyeWorld;   // xyz: camera position in world space, w: the exposure (--exposure)
  vec4 headlight;  // xyz: the direction it travels in world space, w: 1 on, 0 off
  vec4 fog;        // rgb: fog colour, a: visibilityRange in world units
  uint toneMapping;  // TONE_MAPPING_* (the draw comes from the instance buffer: bindings.glsl)
  uint fogType;    // FOG_*
  uint viewportWidth;  // pixels: lines are widened in screen space
  uint viewportHeight;
};

// Per-frame data that does not fit the push constants, in a uniform buffer (scene set binding
// 8) that record() fills at the start of each frame's commands.
struct GpuView {
  mat4 viewFromWorld;
  // The EnvironmentLight (gpu/environment_maps.h): world directions -> its cube's (upper 3x3),
  mat4 cubeFromWorld;
  vec4 environment;  // rgb: colour times intensity, a: the specular cube's last level
  uint samples;      // the target's samples per pixel (a round point's coverage, mesh.frag)
  uint viewPad0, viewPad1, viewPad2;
};

// The background pass reads the same push-constant range with this layout.
struct GpuBackgroundFrame {
  mat4 backgroundFromClip;  // clip -> directions in the Background's coordinate system
  uint skyCount;            // skyColor entries, then groundColor entries, in the buffer
  uint groundCount;
  uint toneMapping;  // TONE_MAPPING_*: X_ITE tone maps its background as it does shapes
  float exposure;
  uint faces;        // bit i: the panorama's face i has a texture (background.frag)
  uint samples;      // the target's MSAA samples
  uint pad1;
  uint pad2;
};

// The environment prefilter (environment_filter.frag, gpu/environment_maps.h): what one
// level of one face is filtered with.
#define FILTER_LAMBERTIAN 0u   // the diffuse cube: cosine-weighted
#define FILTER_GGX 1u          // a level of the specular cube: GGX of `roughness`
#define FILTER_BRDF_TABLE 2u   // the split-sum table over (N.V, roughness): no source read
struct GpuFilterFrame {
  uint face;         // the layer drawn, Vulkan's order +X -X +Y -Y +Z -Z
  uint distribution; // FILTER_*
  uint sampleCount;
  float roughness;
  float targetSize;  // texels on a side of the level drawn
  float flipX;       // -1: the source's directions mirrored in x, as X_ITE reads cube maps
  float pad0;
  float pad1;
};

// The shadow pass (shadow.vert) reads the same push-constant range with this layout.
struct GpuShadowFrame {
  mat4 clipFromWorld;  // the light's map (Vulkan clip space: depth 0 near, 1 far)
  uint light;          // into the light buffer: draws it does not reach cast nothing here
  uint pad0;
  uint pad1;
  uint pad2;
};

struct GpuLight {
  vec4 color;        // rgb: colour, a: intensity
  vec4 location;     // xyz: world location (point, spot)
  vec4 direction;    // xyz: world direction the light travels, normalized
  vec4 attenuation;  // xyz: a1 a2 a3, w: radius (both in the light's own space)
  vec4 params;       // x: ambientIntensity, y: beamWidth, z: cutOffAngle, w: lightFromWorldScale
  uint type;         // LIGHT_*
  uint shadowMap;    // its layer of the shadow maps, or NO_SHADOW_MAP
  float shadowIntensity;
  float shadowBias;  // subtracted from the point's map depth before the divide by w (X_ITE)
  // world -> the map's texture coordinates and depth (before / w); a PointLight's: world -> the
  // vector from the light (scene/shadows.h)
  mat4 shadowFromWorld;
};

// A vertex as the GPU reads it: 36 bytes where scene::Vertex has 60 (a million-triangle mesh
// is 3M vertices: 108 MB instead of 180 to fetch). Each normal is an
// octahedral encoding in two snorm16 (direction error ~1e-4), the colour RGBA unorm16:
// 10-bit normals and 8-bit colours both gave the conformance scenes a measurable bias (strips_fans,
// crease_angle, mineiro). Position and texture coordinates stay float (repeated textures
// need their precision).
#ifdef __cplusplus
struct GpuVertex {
  glm::vec3 position;
  uint normal;      // smooth normal, octahedral snorm16 x2
  uint faceNormal;  // the triangle's own normal, the same
  uint color[2];    // RGBA unorm16
  glm::vec2 texCoord;
};
#endif
#define GPU_VERTEX_UINTS 9u  // lines.vert reads the vertex buffer as uints

struct GpuDraw {
  mat4 worldFromLocal;
  mat4 normalFromLocal;  // inverse transpose of worldFromLocal (upper 3x3 used)
  vec4 diffuse;          // rgb: OD (Physical: baseColor; Unlit: emissiveColor), a: 1 - transparency
  vec4 specular;         // rgb: OS, a: shininess
  vec4 emissive;         // rgb: OE, a: ambientIntensity (Oa)
  vec4 textureRow0;      // TextureTransform as a 2x3 affine map of (s, t, 1)
  vec4 textureRow1;
  uint firstLight;       // into the light index buffer
  uint lightCount;
  uint flags;            // DRAW_*
  uint model;            // MODEL_*
  uint firstIndex;       // lines: where the draw's segments start in the index buffer
  int vertexOffset;      // ... and its vertices in the vertex buffer
  uint texGen;           // TEXGEN_*
  float occlusionStrength;  // Physical, with DRAW_OCCLUSION_TEXTURE
  vec4 physical;         // x: metallic, y: roughness (Physical), z: alphaCutoff (MASK),
                         // w: normalScale; lines (DRAW_POINTS_LINES, never lit): x is the
                         // width in pixels (scene::Draw::lineWidth); points with
                         // DRAW_POINT_SIZE: x y w the attenuation, and specular holds
                         // scaleFactor, minValue, maxValue (scene::Draw::PointSize)
  uint firstClipPlane;   // into the clip plane buffer (bindings.glsl): the ClipPlanes that
  uint clipPlaneCount;   // cut it (FEATURE_CLIP_PLANES), world-space planes
  uint multiTexture;     // DRAW_MULTI_TEXTURE: into the multi-texture buffer
  uint drawPad0;
};

// A MultiTexture's stages (scene/multi_texture.h), in the multi-texture buffer (bindings.glsl).
struct GpuMultiTexture {
  vec4 factor;           // color, alpha: the FACTOR source and BLENDFACTORALPHA
  vec4 textureRows[8];   // stage i's TextureTransform: rows 2i and 2i + 1 (as GpuDraw's)
  uint stages[4];        // TEXTURE_MODE_* | alpha mode << 8 | TEXTURE_SOURCE_* << 16 | function << 24
  uint texGen[4];        // TEXGEN_*: the stage's MultiTextureCoordinate generator
  uint stageCount;
  uint multiPad0, multiPad1, multiPad2;
};

#ifdef __cplusplus
static_assert(sizeof(GpuFrame) == 128);
static_assert(sizeof(GpuBackgroundFrame) <= sizeof(GpuFrame));
static_assert(sizeof(GpuShadowFrame) <= sizeof(GpuFrame));
static_assert(sizeof(GpuFilterFrame) == 32);
static_assert(sizeof(GpuLight) == 160);
static_assert(sizeof(GpuView) % 16 == 0);
static_assert(sizeof(GpuDraw) == 272 && offsetof(GpuDraw, firstLight) == 208);
static_assert(sizeof(GpuMultiTexture) == 192);
static_assert(sizeof(GpuVertex) == GPU_VERTEX_UINTS * 4 && offsetof(GpuVertex, color) == 20 &&
              offsetof(GpuVertex, texCoord) == 28);  // as lines.vert reads it
}  // namespace gpu
#endif

#endif
