// Descriptor bindings and push constants of the mesh pipeline (see gpu/renderer.cpp).
#include "shared.h"

layout(constant_id = 0) const int SHADING = SHADING_PHONG;

layout(set = 0, binding = 0) uniform FrameBlock { GpuFrame frame; };
layout(std430, set = 0, binding = 1) readonly buffer DrawBlock { GpuDraw draws[]; };
layout(std430, set = 0, binding = 2) readonly buffer LightBlock { GpuLight lights[]; };
layout(std430, set = 0, binding = 3) readonly buffer LightIndexBlock { uint lightIndices[]; };

layout(push_constant) uniform PushBlock { uint drawIndex; };
