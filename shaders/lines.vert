#version 450
#extension GL_GOOGLE_include_directive : require
#define VERTEX_STAGE
#include "bindings.glsl"
#include "lighting.glsl"

// Line segments as screen-space parallelograms, 6 vertices (two triangles) per segment:
// OpenGL's (and WebGL's) non-strict wide-line rule, one pixel across along the minor axis
// (vertical for x-major lines), which is what the reference browsers rasterize. A wider line
// (LineProperties, GpuDraw.physical.x pixels) is a rectangle that wide perpendicular to the
// segment, as X_ITE draws the lines its WebGL cannot widen. Vulkan's
// strict lines (lavapipe) are rectangles one pixel across perpendicular to the line, whose
// MSAA coverage of a diagonal differs visibly. The vertices are pulled from the same buffers
// the mesh pipelines bind as vertex and index buffers.
layout(std430, set = 0, binding = 4) readonly buffer VertexBlock { uint vertexData[]; };
layout(std430, set = 0, binding = 5) readonly buffer IndexBlock { uint indexData[]; };

layout(location = 0) out vec3 outWorldPosition;
layout(location = 1) out vec3 outWorldNormal;
layout(location = 2) out vec4 outColor;
layout(location = 3) out vec2 outTexCoord;
layout(location = 4) out vec3 outFrontFactor;
layout(location = 5) out vec3 outFrontRest;
layout(location = 6) out vec3 outBackFactor;
layout(location = 7) out vec3 outBackRest;
layout(location = 8) flat out uint outDrawIndex;
layout(location = 9) flat out float outPointSize;  // mesh.frag's input; lines have none

// GpuVertex (shared.h): position 3 floats, the two packed normals, RGBA16 colour, texCoord 2 floats.

vec3 positionOf(uint v) {
  uint at = v * GPU_VERTEX_UINTS;
  return uintBitsToFloat(uvec3(vertexData[at], vertexData[at + 1], vertexData[at + 2]));
}

void main() {
  outDrawIndex = instanceDraws[gl_InstanceIndex];
  outPointSize = 0.0;
  GpuDraw draw = draws[outDrawIndex];
  uint segment = uint(gl_VertexIndex) / 6u;
  uint corner = uint(gl_VertexIndex) % 6u;
  // Corners 0 1 2 / 3 4 5 of the two triangles: (end, side) pairs.
  const uint kEnd[6] = uint[6](0u, 1u, 1u, 0u, 1u, 0u);
  const float kSide[6] = float[6](-1.0, -1.0, 1.0, -1.0, 1.0, 1.0);
  uint first = draw.firstIndex + segment * 2u;
  uint v0 = uint(int(indexData[first]) + draw.vertexOffset);
  uint v1 = uint(int(indexData[first + 1u]) + draw.vertexOffset);
  uint v = kEnd[corner] == 0u ? v0 : v1;

  vec4 world0 = draw.worldFromLocal * vec4(positionOf(v0), 1.0);
  vec4 world1 = draw.worldFromLocal * vec4(positionOf(v1), 1.0);
  vec4 clip0 = frame.clipFromWorld * world0;
  vec4 clip1 = frame.clipFromWorld * world1;
  vec2 halfViewport = 0.5 * vec2(frame.viewportWidth, frame.viewportHeight);
  vec2 delta = (clip1.xy / clip1.w - clip0.xy / clip0.w) * halfViewport;
  // Half a pixel to each side along the minor axis, or half the width perpendicular to the
  // segment, in clip units at this end.
  float width = draw.physical.x;
  vec2 offsetPixels = abs(delta.x) >= abs(delta.y) ? vec2(0.0, 0.5) : vec2(0.5, 0.0);
  if (width > 1.0 && dot(delta, delta) > 0.0) offsetPixels = normalize(vec2(-delta.y, delta.x)) * (0.5 * width);
  vec4 clip = kEnd[corner] == 0u ? clip0 : clip1;
  clip.xy += kSide[corner] * offsetPixels / halfViewport * clip.w;

  uint at = v * GPU_VERTEX_UINTS;
  outWorldPosition = (kEnd[corner] == 0u ? world0 : world1).xyz;
  outWorldNormal = vec3(0.0, 0.0, 1.0);
  outColor = vec4(unpackUnorm2x16(vertexData[at + 5]), unpackUnorm2x16(vertexData[at + 6]));
  outTexCoord = uintBitsToFloat(uvec2(vertexData[at + 7], vertexData[at + 8]));
  outFrontFactor = outFrontRest = outBackFactor = outBackRest = vec3(0.0);
  gl_Position = clip;
}
