// The X3D lighting equations (ISO/IEC 19775-1, 17.2.2); their C++ twin is src/scene/lighting.h.
// Each draw picks its model (GpuDraw::model): Material's below, UnlitMaterial's (the colour
// as is: baseColor() only), PhysicalMaterial's metallic-roughness BRDF (physicalColor()).
//
// Material:
//   I = OE + SUM_i on_i * atten_i * spot_i * IL_i * (ambient_i + diffuse_i + specular_i)
//   ambient_i = Iia * OD * Oa;  diffuse_i = Ii * OD * max(N.L, 0)
//   specular_i = Ii * OS * max(N.H, 0)^(shininess*128),  H = normalize(L + V)
// Lights that are off are never uploaded, so on_i is 1 here. The sum is kept as
// I = rest + diffuseFactor * OD, so that Gouraud can light per vertex and still take OD from a
// texture per fragment.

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

struct Lit {
  vec3 diffuseFactor;  // multiplies OD: SUM atten * spot * IL * (Iia * Oa + Ii * max(N.L, 0))
  vec3 rest;           // OE + SUM atten * spot * IL * specular
};

// How much of the light a shadow caster keeps from P: shadowIntensity times the share of
// X_ITE's 3x3 texels around P's place in the light's map (its PCF filtering) that hold a caster
// nearer to the light than P, less the bias. Outside the map nothing is shadowed.
// 1 where the map holds a caster (not the clear value 1) nearer than `depth`.
float shadowTap(GpuLight light, vec2 st, float depth) {
  float held = textureLod(shadowMaps, vec3(st, float(light.shadowMap)), 0.0).r;
  return held < 1.0 && held <= depth ? 1.0 : 0.0;
}

// X_ITE's compact cube layout of a PointLight's map (scene::pointShadowTexCoord): where the
// direction v from the light is, inset by two `texel` from each face's edge.
vec2 pointShadowTexCoord(vec3 v, float texel) {
  vec3 a = abs(v);
  float toCube = 1.0 / max(a.x, max(a.y, a.z));
  a *= toCube;
  v *= toCube * (1.0 - 2.0 * texel);
  vec2 planar = v.xy;
  float almostOne = 1.0 - 1.5 * texel;
  if (a.z >= almostOne) {
    if (v.z > 0.0) planar.x = 4.0 - v.x;
  } else if (a.x >= almostOne) {
    planar.x = v.z * sign(v.x) + 2.0 * sign(v.x);
  } else if (a.y >= almostOne) {
    planar.x = (v.x + 0.5 + sign(v.y)) * 2.0;
    planar.y = v.z * sign(v.y) - 2.0;
  }
  return vec2(0.125, 0.25) * planar + vec2(0.375, 0.75);
}

// A PointLight: the point's depth in the 90-degree view along the axis it is farthest along
// (near 0.125, far 10000), less the bias before the divide; 9 taps at X_ITE's offsets of the
// direction (42 of its half texels along each axis).
float pointShadowAmount(GpuLight light, vec3 P) {
  vec3 v = (light.shadowFromWorld * vec4(P, 1.0)).xyz;
  float d = max(abs(v.x), max(abs(v.y), abs(v.z)));
  const float n = 0.125, f = 10000.0;
  float clipZ = (f + n) / (f - n) * d - 2.0 * f * n / (f - n);
  float depth = (0.5 * clipZ + 0.5 * d - light.shadowBias) / d;
  const float texel = 1.0 / (2.0 * float(SHADOW_MAP_SIZE));
  const float o = 42.0 * texel;
  float blocked = 0.0;
  for (int z = -1; z <= 1; z += 2)
    for (int y = -1; y <= 1; y += 2)
      for (int x = -1; x <= 1; x += 2)
        blocked += shadowTap(light, pointShadowTexCoord(v + vec3(x, y, z) * o, texel), depth);
  blocked += shadowTap(light, pointShadowTexCoord(v, texel), depth);
  return light.shadowIntensity * blocked / 9.0;
}

float shadowAmount(GpuLight light, vec3 P) {
  if (!HAS_SHADOWS || light.shadowMap == NO_SHADOW_MAP) return 0.0;
  if (light.type == LIGHT_POINT) return pointShadowAmount(light, P);
  vec4 c = light.shadowFromWorld * vec4(P, 1.0);
  c.z -= light.shadowBias;  // before the divide, as X_ITE does it
  c.xyz /= c.w;
  if (any(greaterThan(abs(c.xy - 0.5), vec2(0.5)))) return 0.0;
  const float texel = 1.0 / float(SHADOW_MAP_SIZE);
  float blocked = 0.0;
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x) blocked += shadowTap(light, c.xy + vec2(x, y) * texel, c.z);
  return light.shadowIntensity * blocked / 9.0;
}

// V is only used (and only valid) when the draw has a specular colour: Material's default
// specularColor is black, and then the highlight term is exactly zero, so its halfway vector
// and power (most of a fragment's work with one light) are skipped.
void addLight(inout Lit lit, GpuDraw draw, GpuLight light, vec3 P, vec3 N, vec3 V,
              bool specular) {
  vec3 L = light.type == LIGHT_DIRECTIONAL ? -light.direction.xyz
                                           : normalize(light.location.xyz - P);
  float Ii = light.color.a;
  float Oa = clamp(draw.emissive.a, 0.0, 1.0);
  vec3 IL = attenuation(light, P) * spotFactor(light, L) * light.color.rgb;
  float NdotL = dot(N, L);
  // A shadow takes the light's diffuse and specular terms where it faces the light (X_ITE);
  // the ambient term stays.
  float lightLeft = NdotL > 0.0 ? 1.0 - shadowAmount(light, P) : 1.0;
  lit.diffuseFactor += IL * (light.params.x * Oa + Ii * max(NdotL, 0.0) * lightLeft);
  if (specular) {
    float shininess = clamp(draw.specular.a, 0.0, 1.0);
    lit.rest += IL * Ii * lightLeft * draw.specular.rgb * specularPower(dot(N, halfway(L, V)), shininess);
  }
}

// X3D 23.4.4: directional, intensity 1, colour 1 1 1, no ambient, along the view.
GpuLight headlightLight() {
  return GpuLight(vec4(1.0), vec4(0.0), vec4(frame.headlight.xyz, 0.0), vec4(1.0, 0.0, 0.0, 0.0),
                  vec4(0.0, 0.0, 0.0, 1.0), LIGHT_DIRECTIONAL, NO_SHADOW_MAP, 0.0, 0.0, mat4(1.0));
}

// P: world position, N: unit world normal, emissive: OE (the emissive texture applied).
Lit lightSurface(GpuDraw draw, vec3 P, vec3 N, vec3 emissive) {
  // A pipeline without FEATURE_POSITION draws nothing with a specular colour (shader_features):
  // the highlight's code is left out of it altogether.
  bool specular = HAS_POSITION && any(notEqual(draw.specular.rgb, vec3(0.0)));
  vec3 V = specular ? normalize(frame.eyeWorld.xyz - P) : vec3(0.0);
  Lit lit = Lit(vec3(0.0), emissive);
  if (HAS_LIGHTS)
    for (uint i = 0; i < draw.lightCount; ++i)
      addLight(lit, draw, lights[lightIndices[draw.firstLight + i]], P, N, V, specular);
  if (frame.headlight.w > 0.0) addLight(lit, draw, headlightLight(), P, N, V, specular);
  return lit;
}

// Clamped as the equation is (lighting.h); tone mapped, not: X_ITE maps the sum as it is,
// highlights past 1 included. (Gouraud's vertices clamp without tone mapping, so the full
// shader, which has the feature, asks whether this render maps.)
vec3 litColor(Lit lit, vec3 OD) {
  vec3 c = lit.rest + lit.diffuseFactor * OD;
  bool mapped = HAS_TONE_MAPPING && (frame.toneMapping != TONE_MAPPING_NONE || frame.eyeWorld.w != 1.0);
  return mapped ? c : clamp(c, 0.0, 1.0);
}

#ifndef VERTEX_STAGE
// The screen-space derivatives of the draw's texture coordinate, which sampleMapped() uses,
// and a cube map's direction (s t p) with its derivatives: set by mesh.frag's main() before
// anything samples, outside any branch on `draw`.
vec2 texCoordDx = vec2(0.0), texCoordDy = vec2(0.0);
// The same of the mesh's own coordinate, before any TextureCoordinateGenerator (MultiTexture
// stages without one read it).
vec2 meshTexCoordDx = vec2(0.0), meshTexCoordDy = vec2(0.0);
vec3 cubeDirection = vec3(0.0, 0.0, 1.0), cubeDx = vec3(0.0), cubeDy = vec3(0.0);

// A TextureCoordinateGenerator's coordinates (draw.texGen) at world point P with normal N (the
// interpolated one, turned towards a back face's viewer), as X_ITE's getTexCoord() makes them;
// scene/texture_generation.cpp is the CPU twin. A 2D texture reads the vector's x and y, a
// cube map all three.
vec3 generatedTexCoord(uint mode, GpuDraw draw, vec3 P, vec3 N) {
  mat3 viewRotation = mat3(view.viewFromWorld);
  vec3 viewN = viewRotation * N;
  vec3 viewP = (view.viewFromWorld * vec4(P, 1.0)).xyz;
  switch (mode) {
    case TEXGEN_SPHERE: return vec3(normalize(viewN).xy * 0.5 + 0.5, 0.0);
    case TEXGEN_CAMERASPACENORMAL: return viewN;
    case TEXGEN_CAMERASPACEPOSITION:
    case TEXGEN_COORD_EYE: return viewP;
    case TEXGEN_CAMERASPACEREFLECTIONVECTOR: return reflect(normalize(viewP), viewN);
    // The shape's own normal: N is normalFromLocal (the inverse transpose) times it.
    case TEXGEN_SPHERE_LOCAL:
      return vec3(normalize(transpose(mat3(draw.worldFromLocal)) * N).xy * 0.5 + 0.5, 0.0);
    case TEXGEN_COORD: return (inverse(draw.worldFromLocal) * vec4(P, 1.0)).xyz;
    case TEXGEN_WORLDSPACENORMAL: return N;
    case TEXGEN_WORLDSPACEREFLECTIONVECTOR: return reflect(normalize(P - frame.eyeWorld.xyz), N);
  }
  return vec3(0.0);
}
vec3 generatedTexCoord(GpuDraw draw, vec3 P, vec3 N) { return generatedTexCoord(draw.texGen, draw, P, N); }
#endif

// A texture of the draw's set at its TextureTransform-mapped coordinate.
vec4 sampleMapped(sampler2D tex, GpuDraw draw, vec2 texCoord) {
  // Gradients of the coordinate (texCoordDx, texCoordDy from main()), mapped by the
  // (per-draw constant) TextureTransform: in the 2x2 quads that straddle a triangle edge
  // llvmpipe's helper lanes do not see the storage- or uniform-buffer values, so derivatives
  // of anything computed from `draw` or `view` are wrong there (a grey seam of too coarse mip
  // levels along each triangle's edges).
  // Untextured draws sample the white texel and ignore it. The vertex stage (Gouraud without
  // a texture) never uses the sample.
  vec2 st = vec2(dot(draw.textureRow0.xyw, vec3(texCoord, 1.0)),
                 dot(draw.textureRow1.xyw, vec3(texCoord, 1.0)));
#ifdef VERTEX_STAGE
  return textureLod(tex, st, 0.0);
#else
  mat2 m = mat2(draw.textureRow0.x, draw.textureRow1.x, draw.textureRow0.y, draw.textureRow1.y);
  return textureGrad(tex, st, m * texCoordDx, m * texCoordDy);
#endif
}

#ifndef VERTEX_STAGE
// X3D 4 normalTexture without tangents: X_ITE's (the glTF sample viewer's) tangent frame from
// screen-space derivatives of the position and the mapped texture coordinate, including its
// rule that a coordinate changing by at most 0.01 per pixel counts as (1, 0) or (0, 1). The
// derivatives come from main(), outside any branch on `draw` (see sampleMapped()).
// N: the unit interpolated normal, not yet flipped for back faces.
vec3 mappedNormal(GpuDraw draw, vec3 N, bool front, vec3 dPdx, vec3 dPdy, vec2 dTdx, vec2 dTdy,
                  vec2 texCoord) {
  mat2 m = mat2(draw.textureRow0.x, draw.textureRow1.x, draw.textureRow0.y, draw.textureRow1.y);
  vec2 uvdx = m * dTdx, uvdy = m * dTdy;
  if (length(uvdx) <= 1e-2) uvdx = vec2(1.0, 0.0);
  if (length(uvdy) <= 1e-2) uvdy = vec2(0.0, 1.0);
  float det = uvdx.s * uvdy.t - uvdy.s * uvdx.t;
  vec3 t = (uvdy.t * dPdx - uvdx.t * dPdy) / (det != 0.0 ? det : 1.0);
  t = normalize(t - N * dot(N, t));
  vec3 b = cross(N, t);
  if (!front) {
    t = -t;
    b = -b;
    N = -N;
  }
  vec3 n = sampleMapped(normalTexture, draw, texCoord).rgb * 2.0 - 1.0;
  n = normalize(n * vec3(vec2(draw.physical.w), 1.0));
  return normalize(mat3(t, b, N) * n);
}
#endif

// X_ITE lights PhysicalMaterial in linear colour: its colour textures are decoded with
// gamma 2.2 (not the sRGB curve) and the result encoded with 1/2.2 (physicalOutput()).
// Colour fields and vertex colours are taken as linear already.
vec3 decodeGamma(vec3 c) { return pow(c, vec3(2.2)); }
vec3 physicalOutput(vec3 c) { return clamp(pow(max(c, vec3(0.0)), vec3(1.0 / 2.2)), 0.0, 1.0); }

// The colour before lighting, with its alpha: OD for Material (diffuseColor, the Color node, or
// the texture as X3D 4 combines them), baseColor (times Color and texture) for
// PhysicalMaterial, emissiveColor (or Color, times texture) for UnlitMaterial, and the colour
// itself without a material.
vec4 baseColor(GpuDraw draw, vec4 vertexColor, vec2 texCoord) {
  vec4 t = HAS_TEXTURE ? sampleMapped(surfaceTexture, draw, texCoord) : vec4(1.0);
#ifndef VERTEX_STAGE
  if (HAS_TEXTURE && (draw.flags & DRAW_CUBE_TEXTURE) != 0u)
    t = textureGrad(surfaceCube, cubeDirection, cubeDx, cubeDy);
#endif
  bool lit = HAS_LIT && (draw.flags & DRAW_LIT) != 0u;
  bool physical = HAS_PHYSICAL && lit && draw.model == MODEL_PHYSICAL;
  bool ownColor = lit || draw.model == MODEL_UNLIT;  // a material node gives the colour
  bool vertexColored = (draw.flags & DRAW_VERTEX_COLOR) != 0u;
  vec4 c = vec4(ownColor ? draw.diffuse.rgb : vec3(1.0), 1.0);
  // X_ITE: a Color node multiplies baseColor but replaces diffuseColor or emissiveColor.
  if (vertexColored) c = physical ? c * vertexColor : vertexColor;
  if ((draw.flags & DRAW_POINTS_LINES) != 0u) {  // X3D 4: lines and points are unlit
    if (physical) c.rgb += draw.emissive.rgb;    // X_ITE: emissive + base
    else if (lit && !vertexColored) c.rgb = draw.emissive.rgb;
  }
  if (ownColor) c.a *= draw.diffuse.a;  // 1 - transparency
  if (HAS_TEXTURE && (draw.flags & DRAW_TEXTURE) != 0u) {
    if (physical) t.rgb = decodeGamma(t.rgb);
    c.rgb = (draw.flags & DRAW_TEXTURE_MODULATE) != 0u ? c.rgb * t.rgb : t.rgb;
    c.a *= t.a;
  }
  return c;
}

#ifndef VERTEX_STAGE
// Stage i's texture of a MultiTexture (bindings.glsl).
vec4 stageTexel(uint i, vec2 st, vec2 dx, vec2 dy) {
  switch (i) {
    case 0u: return textureGrad(surfaceTexture, st, dx, dy);
    case 1u: return textureGrad(stageTexture1, st, dx, dy);
    case 2u: return textureGrad(stageTexture2, st, dx, dy);
  }
  return textureGrad(stageTexture3, st, dx, dy);
}

// The two arguments of a stage combined by `mode` (TEXTURE_MODE_*), as X_ITE's
// getTextureColor() combines them, lane by lane: the rgb lanes of one call are a stage's
// colour, the alpha lane of another (its alpha mode) its alpha. scene/multi_texture.cpp is the
// CPU twin.
vec4 stageCombined(uint mode, vec4 a1, vec4 a2, vec4 diffuse, vec4 factor, vec4 current) {
  vec4 alpha1 = vec4(a1.a), alpha2 = vec4(a2.a);
  switch (mode) {
    case TEXTURE_MODE_REPLACE: return a1;
    case TEXTURE_MODE_MODULATE: return a1 * a2;
    case TEXTURE_MODE_MODULATE2X: return a1 * a2 * 2.0;
    case TEXTURE_MODE_MODULATE4X: return a1 * a2 * 4.0;
    case TEXTURE_MODE_ADD: return a1 + a2;
    case TEXTURE_MODE_ADDSIGNED: return a1 + a2 - 0.5;
    case TEXTURE_MODE_ADDSIGNED2X: return (a1 + a2 - 0.5) * 2.0;
    case TEXTURE_MODE_ADDSMOOTH: return a1 + (1.0 - a1) * a2;
    case TEXTURE_MODE_SUBTRACT: return a1 - a2;
    case TEXTURE_MODE_BLENDDIFFUSEALPHA: return mix(a2, a1, diffuse.a);
    case TEXTURE_MODE_BLENDTEXTUREALPHA: return mix(a2, a1, alpha1);
    case TEXTURE_MODE_BLENDFACTORALPHA: return mix(a2, a1, factor.a);
    case TEXTURE_MODE_BLENDCURRENTALPHA: return mix(a2, a1, alpha2);
    case TEXTURE_MODE_MODULATEALPHA_ADDCOLOR: return a1 + alpha1 * a2;
    case TEXTURE_MODE_MODULATEINVALPHA_ADDCOLOR: return (1.0 - alpha1) * a2 + a1;
    case TEXTURE_MODE_MODULATEINVCOLOR_ADDALPHA: return (1.0 - a1) * a2 + alpha1;
    case TEXTURE_MODE_DOTPRODUCT3: return vec4(dot(a1.rgb * 2.0 - 1.0, a2.rgb * 2.0 - 1.0));
    case TEXTURE_MODE_SELECTARG1: return a1;
    case TEXTURE_MODE_SELECTARG2: return a2;
  }
  return current;  // OFF
}

// X3D 18.4.3 MultiTexture: `current` (the colour before lighting, or Gouraud's lit colour, as
// X_ITE applies it) through each stage in order. P, N: the fragment's world position and
// normal turned to the viewer; Px, Nx, Py, Ny: the same at the neighbouring pixels, for a
// generator stage's derivatives (see mesh.frag). specular: the SPECULAR source; texCoord: the
// mesh's interpolated coordinate.
vec4 multiTextureColor(GpuDraw draw, vec4 current, vec4 specular, vec2 texCoord, vec3 P, vec3 N,
                       vec3 Px, vec3 Nx, vec3 Py, vec3 Ny) {
  GpuMultiTexture mt = multiTextures[draw.multiTexture];
  bool physical = HAS_PHYSICAL && draw.model == MODEL_PHYSICAL && (draw.flags & DRAW_LIT) != 0u;
  vec4 diffuse = current;
  for (uint i = 0u; i < min(mt.stageCount, MAX_TEXTURE_STAGES); ++i) {
    vec3 uv = vec3(texCoord, 0.0), dx = vec3(meshTexCoordDx, 0.0), dy = vec3(meshTexCoordDy, 0.0);
    if (HAS_TEXTURE_GENERATION && mt.texGen[i] != TEXGEN_NONE) {
      uv = generatedTexCoord(mt.texGen[i], draw, P, N);
      dx = generatedTexCoord(mt.texGen[i], draw, Px, Nx) - uv;
      dy = generatedTexCoord(mt.texGen[i], draw, Py, Ny) - uv;
    }
    vec4 row0 = mt.textureRows[2u * i], row1 = mt.textureRows[2u * i + 1u];
    mat2 m = mat2(row0.x, row1.x, row0.y, row1.y);
    vec2 st = vec2(dot(row0.xyw, vec3(uv.xy, 1.0)), dot(row1.xyw, vec3(uv.xy, 1.0)));
    vec4 texel = stageTexel(i, st, m * dx.xy, m * dy.xy);
    if (physical) texel.rgb = decodeGamma(texel.rgb);
    uint stage = mt.stages[i];
    uint source = (stage >> 16) & 255u, function = stage >> 24;
    vec4 arg1 = source == TEXTURE_SOURCE_DIFFUSE    ? diffuse
                : source == TEXTURE_SOURCE_SPECULAR ? specular
                : source == TEXTURE_SOURCE_FACTOR   ? mt.factor
                                                    : texel;
    vec4 arg2 = current;
    if (function == TEXTURE_FUNCTION_COMPLEMENT) arg1 = 1.0 - arg1;
    else if (function == TEXTURE_FUNCTION_ALPHAREPLICATE) arg1.a = arg2.a;
    current = vec4(stageCombined(stage & 255u, arg1, arg2, diffuse, mt.factor, current).rgb,
                   stageCombined((stage >> 8) & 255u, arg1, arg2, diffuse, mt.factor, current).a);
  }
  return current;
}
#endif

// OE: emissiveColor, times the emissive texture (linear for PhysicalMaterial).
vec3 emissiveColor(GpuDraw draw, vec2 texCoord) {
  vec3 e = draw.emissive.rgb;
  if (HAS_EMISSIVE_TEXTURE && (draw.flags & DRAW_EMISSIVE_TEXTURE) != 0u) {
    vec3 t = sampleMapped(emissiveTexture, draw, texCoord).rgb;
    e *= draw.model == MODEL_PHYSICAL ? decodeGamma(t) : t;
  }
  return e;
}

// X3D 24.4.2: I' = f * I + (1 - f) * Cf, with f from the distance to the viewer.
vec3 applyFog(vec3 color, vec3 P) {
  if (!HAS_FOG || frame.fogType == FOG_NONE || frame.fog.a <= 0.0) return color;
  float d = length(frame.eyeWorld.xyz - P);
  float range = frame.fog.a;
  float f = d >= range ? 0.0
            : frame.fogType == FOG_LINEAR ? (range - d) / range
                                          : exp(-d / (range - d));
  return mix(frame.fog.rgb, color, clamp(f, 0.0, 1.0));
}
