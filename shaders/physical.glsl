// PhysicalMaterial (X3D 4 17.2.2.4, glTF 2.0 appendix B) as X_ITE 15 draws it (its PBR2.glsl,
// BRDF2.glsl, Punctual2.glsl and IBL2.glsl): per light
//   f_diffuse  = I * N.L * baseColor / pi
//   f_specular = I * N.L * V_GGX(N.L, N.V, a) * D_GGX(N.H, a),        a = roughness^2
//   dielectric = mix(f_diffuse, f_specular, F_Schlick(0.04, 1, V.H))
//   metal      = F_Schlick(baseColor, 1, V.H) * f_specular
//   colour     = mix(dielectric, metal, metallic)
// summed with emissiveColor, in linear colour (lighting.glsl's physicalOutput encodes it).
// The light intensity I follows X_ITE too: the X3D attenuation times glTF's range falloff
// (1 / d^2, windowed to 0 at radius), and glTF's smooth spot cone; ambientIntensity is
// unused. An EnvironmentLight adds image-based light (environmentLight()), which the occlusion
// texture darkens (and only it, as in X_ITE).
// Its C++ twin is src/scene/lighting.h's shadePhysical().

const float PI = 3.14159265358979;

vec3 physicalIntensity(GpuLight light, vec3 P, vec3 L) {
  vec3 I = light.color.a * light.color.rgb;
  if (light.type == LIGHT_DIRECTIONAL) return I;
  float d = max(length(light.location.xyz - P) * light.params.w, 1e-4);
  float radius = light.attenuation.w;
  if (d > radius) return vec3(0.0);
  vec3 a = light.attenuation.xyz;
  float atten = 1.0 / max(a.x + a.y * d + a.z * d * d, 1.0);
  float range = clamp(1.0 - pow(d / radius, 4.0), 0.0, 1.0) / (d * d);
  I *= atten * range;
  if (light.type == LIGHT_SPOT) {
    float outer = cos(light.params.z), inner = cos(light.params.y);
    float actual = dot(light.direction.xyz, -L);
    float s = (actual - outer) / (inner - outer);
    I *= actual <= outer ? 0.0 : actual >= inner ? 1.0 : s * s;
  }
  return I;
}

vec3 fresnelSchlick(vec3 f0, float VdotH) {
  float x = clamp(1.0 - VdotH, 0.0, 1.0);
  float x2 = x * x;
  return f0 + (vec3(1.0) - f0) * (x * x2 * x2);
}

// Smith height-correlated visibility (glTF's V_GGX).
float visibilityGGX(float NdotL, float NdotV, float a) {
  float a2 = a * a;
  float ggxv = NdotL * sqrt(NdotV * NdotV * (1.0 - a2) + a2);
  float ggxl = NdotV * sqrt(NdotL * NdotL * (1.0 - a2) + a2);
  float ggx = ggxv + ggxl;
  return ggx > 0.0 ? 0.5 / ggx : 0.0;
}

// Trowbridge-Reitz; roughness 0 is a delta (0 everywhere a light can be sampled).
float distributionGGX(float NdotH, float a) {
  float a2 = a * a;
  float f = NdotH * NdotH * (a2 - 1.0) + 1.0;
  return f > 0.0 ? a2 / (PI * f * f) : 0.0;
}

vec3 physicalLight(GpuLight light, vec3 base, float metallic, float a, vec3 P, vec3 N, vec3 V) {
  vec3 L = light.type == LIGHT_DIRECTIONAL ? -light.direction.xyz
                                           : normalize(light.location.xyz - P);
  vec3 H = halfway(L, V);
  float NdotL = clamp(dot(N, L), 0.0, 1.0);
  float NdotV = clamp(dot(N, V), 0.0, 1.0);
  float NdotH = clamp(dot(N, H), 0.0, 1.0);
  float VdotH = clamp(dot(V, H), 0.0, 1.0);
  vec3 I = physicalIntensity(light, P, L);
  vec3 diffuse = I * NdotL * base / PI;
  vec3 specular = I * NdotL * visibilityGGX(NdotL, NdotV, a) * distributionGGX(NdotH, a);
  vec3 dielectric = mix(diffuse, specular, fresnelSchlick(vec3(0.04), VdotH));
  vec3 metal = fresnelSchlick(base, VdotH) * specular;
  return mix(dielectric, metal, metallic) * (1.0 - shadowAmount(light, P));  // X_ITE: all of it
}

// X_ITE's getIBLGGXFresnel: the split-sum scale and bias of F0 (brdfTable) with the
// multiple-scattering energy term (Fdez-Aguera 2019), specular weight 1.
vec3 environmentFresnel(float NdotV, float roughness, vec3 f0) {
  vec2 ab = texture(brdfTable, clamp(vec2(NdotV, roughness), 0.0, 1.0)).rg;
  vec3 kS = f0 + (max(vec3(1.0 - roughness), f0) - f0) * pow(1.0 - NdotV, 5.0);
  vec3 singleScatter = kS * ab.x + ab.y;
  float multiScatter = 1.0 - (ab.x + ab.y);
  vec3 average = f0 + (1.0 - f0) / 21.0;
  return singleScatter + multiScatter * singleScatter * average / (1.0 - average * multiScatter);
}

// The EnvironmentLight (gpu/environment_maps.h) as X_ITE's IBL2.glsl and PBR2.glsl add it:
// the diffuse cube along N times the base colour, the specular cube along the reflection at
// the level of the roughness, mixed by the split-sum Fresnel as the punctual lights are.
vec3 environmentLight(vec3 base, float metallic, float roughness, vec3 N, vec3 V) {
  mat3 cubeFromWorld = mat3(view.cubeFromWorld);
  vec3 light = view.environment.rgb;
  float NdotV = clamp(dot(N, V), 0.0, 1.0);
  vec3 diffuse = texture(environmentDiffuse, cubeFromWorld * N).rgb * light * base;
  vec3 reflection = normalize(reflect(-V, N));
  vec3 specular = textureLod(environmentSpecular, cubeFromWorld * reflection,
                             roughness * view.environment.a).rgb * light;
  vec3 metal = environmentFresnel(NdotV, roughness, base) * specular;
  vec3 dielectric = mix(diffuse, specular, environmentFresnel(NdotV, roughness, vec3(0.04)));
  return mix(dielectric, metal, metallic);
}

// Linear colour at P (world) with unit normal N: emissive plus every light's contribution.
vec3 physicalColor(GpuDraw draw, vec3 base, vec3 emissive, vec3 P, vec3 N, vec2 texCoord) {
  float metallic = draw.physical.x, roughness = draw.physical.y;
  if (HAS_METALLIC_ROUGHNESS_TEXTURE && (draw.flags & DRAW_METALLIC_ROUGHNESS_TEXTURE) != 0u) {
    vec4 mr = sampleMapped(metallicRoughnessTexture, draw, texCoord);
    metallic *= mr.b;
    roughness *= mr.g;
  }
  metallic = clamp(metallic, 0.0, 1.0);
  roughness = clamp(roughness, 0.0, 1.0);
  float a = roughness * roughness;
  vec3 V = normalize(frame.eyeWorld.xyz - P);
  vec3 color = emissive;
  if (HAS_ENVIRONMENT_LIGHT && (draw.flags & DRAW_ENVIRONMENT_LIGHT) != 0u) {
    vec3 environment = environmentLight(base, metallic, roughness, N, V);
    // X_ITE: the occlusion texture's R darkens this light only, by occlusionStrength.
    if ((draw.flags & DRAW_OCCLUSION_TEXTURE) != 0u)
      environment *= 1.0 + draw.occlusionStrength * (sampleMapped(occlusionTexture, draw, texCoord).r - 1.0);
    color += environment;
  }
  if (HAS_LIGHTS)
    for (uint i = 0; i < draw.lightCount; ++i)
      color += physicalLight(lights[lightIndices[draw.firstLight + i]], base, metallic, a, P, N, V);
  if (frame.headlight.w > 0.0) color += physicalLight(headlightLight(), base, metallic, a, P, N, V);
  return color;
}
