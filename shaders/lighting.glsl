// The X3D lighting equation (ISO/IEC 19775-1, 17.2.2); its C++ twin is src/scene/lighting.h.
//   I = OE + SUM_i on_i * atten_i * spot_i * IL_i * (ambient_i + diffuse_i + specular_i)
//   ambient_i = Iia * OD * Oa;  diffuse_i = Ii * OD * max(N.L, 0)
//   specular_i = Ii * OS * max(N.H, 0)^(shininess*128),  H = normalize(L + V)
// Lights that are off are never uploaded, so on_i is 1 here.

float attenuation(GpuLight light, vec3 P) {
  if (light.type == LIGHT_DIRECTIONAL) return 1.0;
  float d = length(light.location.xyz - P) * light.params.w;
  if (d > light.attenuation.w) return 0.0;
  vec3 a = light.attenuation.xyz;
  return 1.0 / max(a.x + a.y * d + a.z * d * d, 1.0);
}

float spotFactor(GpuLight light, vec3 L) {
  if (light.type != LIGHT_SPOT) return 1.0;
  float angle = acos(clamp(dot(-L, light.direction.xyz), -1.0, 1.0));
  float cutOff = light.params.z;
  float beam = min(light.params.y, cutOff);
  if (angle >= cutOff) return 0.0;
  if (angle <= beam) return 1.0;
  return (angle - cutOff) / (beam - cutOff);
}

// pow(0, 0) is undefined in GLSL; X3D's x^0 is 1.
float specularPower(float NdotH, float shininess) {
  return shininess > 0.0 ? pow(max(NdotH, 0.0), shininess * 128.0) : 1.0;
}

// H = normalize(L + V), or 0 when L = -V (a light straight behind the surface: no highlight).
vec3 halfway(vec3 L, vec3 V) {
  vec3 h = L + V;
  float len = length(h);
  return len > 0.0 ? h / len : vec3(0.0);
}

// P: world position, N: unit world normal, OD: diffuse colour (Material or vertex colour).
vec3 shade(GpuDraw draw, vec3 OD, vec3 P, vec3 N) {
  vec3 V = normalize(frame.eyeWorld.xyz - P);
  vec3 OS = draw.specular.rgb;
  float shininess = clamp(draw.specular.a, 0.0, 1.0);
  float Oa = clamp(draw.emissive.a, 0.0, 1.0);
  vec3 I = draw.emissive.rgb;
  for (uint i = 0; i < draw.lightCount; ++i) {
    GpuLight light = lights[lightIndices[draw.firstLight + i]];
    vec3 L = light.type == LIGHT_DIRECTIONAL ? -light.direction.xyz
                                             : normalize(light.location.xyz - P);
    vec3 H = halfway(L, V);
    float Ii = light.color.a;
    vec3 ambient = light.params.x * OD * Oa;
    vec3 diffuse = Ii * OD * max(dot(N, L), 0.0);
    vec3 specular = Ii * OS * specularPower(dot(N, H), shininess);
    I += attenuation(light, P) * spotFactor(light, L) * light.color.rgb *
         (ambient + diffuse + specular);
  }
  return clamp(I, 0.0, 1.0);
}

// The colour of a surface point: lit when the draw has a Material, else its own colour.
vec3 surfaceColor(GpuDraw draw, vec4 vertexColor, vec3 P, vec3 N) {
  bool useVertexColor = (draw.flags & DRAW_VERTEX_COLOR) != 0u;
  if ((draw.flags & DRAW_LIT) == 0u) return useVertexColor ? vertexColor.rgb : vec3(1.0);
  return shade(draw, useVertexColor ? vertexColor.rgb : draw.diffuse.rgb, P, N);
}
