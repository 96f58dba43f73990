#version 450
#extension GL_EXT_samplerless_texture_functions : require

// --oit's last step (gpu/oit.h), X_ITE's OITCompose: the weighted average colour of the
// transparent fragments, over what is drawn behind them by their total coverage (the blend
// state: ONE, ONE_MINUS_SRC_ALPHA).
layout(set = 0, binding = 0) uniform texture2D accumulated;  // rgb: sum of c a w; a: prod (1 - a)
layout(set = 0, binding = 1) uniform texture2D weights;      // r: sum of a w
layout(location = 0) out vec4 outColor;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 accum = texelFetch(accumulated, pixel, 0);
  if (accum.a >= 1.0) discard;  // no transparent fragment here
  float weight = texelFetch(weights, pixel, 0).r;
  float coverage = 1.0 - accum.a;
  outColor = vec4(coverage * accum.rgb / clamp(weight, 0.001, 50000.0), coverage);
}
