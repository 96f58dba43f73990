// Tone mapping and exposure (--tone-mapping, --exposure) as X_ITE 15 applies them (its
// ToneMapping2.glsl): per fragment, after fog, to the colour in the space it is lit in (sRGB
// for Material and UnlitMaterial, linear for PhysicalMaterial before the 1/2.2 encoding), and
// to the background's colours (X_ITE draws its background as a shape). The operators'
// constants are the published ones:
// Narkowicz's ACES fit, Stephen Hill's ACES fit (and X_ITE's boost of it by 1 / 0.6), and
// Khronos' PBR Neutral.

vec3 toneMapAcesNarkowicz(vec3 c) {
  return clamp((c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14), 0.0, 1.0);
}

vec3 toneMapAcesHill(vec3 c) {
  // sRGB => XYZ => D65_2_D60 => AP1 => RRT_SAT, and back (column-major, as GLSL reads it).
  const mat3 acesInput = mat3(0.59719, 0.07600, 0.02840, 0.35458, 0.90834, 0.13383, 0.04823, 0.01566, 0.83777);
  const mat3 acesOutput = mat3(1.60475, -0.10208, -0.00327, -0.53108, 1.10813, -0.07276, -0.07367, -0.00605, 1.07602);
  c = acesInput * c;
  c = (c * (c + 0.0245786) - 0.000090537) / (c * (0.983729 * c + 0.4329510) + 0.238081);
  return clamp(acesOutput * c, 0.0, 1.0);
}

vec3 toneMapKhrPbrNeutral(vec3 c) {
  const float startCompression = 0.8 - 0.04;
  const float desaturation = 0.15;
  float x = min(c.r, min(c.g, c.b));
  float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
  c -= offset;
  float peak = max(c.r, max(c.g, c.b));
  if (peak < startCompression) return c;
  const float d = 1.0 - startCompression;
  float newPeak = 1.0 - d * d / (peak + d - startCompression);
  c *= newPeak / peak;
  float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
  return mix(c, vec3(newPeak), g);
}

// `op` is a TONE_MAPPING_* operator.
vec3 toneMapped(vec3 c, uint op, float exposure) {
  c *= exposure;
  switch (op) {
    case TONE_MAPPING_ACES_NARKOWICZ: return toneMapAcesNarkowicz(c);
    case TONE_MAPPING_ACES_HILL: return toneMapAcesHill(c);
    case TONE_MAPPING_ACES_HILL_EXPOSURE_BOOST: return toneMapAcesHill(c / 0.6);
    case TONE_MAPPING_KHR_PBR_NEUTRAL: return toneMapKhrPbrNeutral(c);
    default: return c;
  }
}
