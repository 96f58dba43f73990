// The probe's results as text (--probe) and as JSON (--probe-json): formatText, formatJson.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "scene/probe.h"

namespace probe {
namespace {

const char* modeName(vkx3d::Shading s) {
  return s == vkx3d::Shading::Flat ? "flat" : s == vkx3d::Shading::Gouraud ? "gouraud" : "phong";
}

const char* lightName(scene::LightType t) {
  return t == scene::LightType::Directional ? "DirectionalLight"
         : t == scene::LightType::Point     ? "PointLight"
                                            : "SpotLight";
}

std::string vec(glm::vec3 v, int precision = 3) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.*f, %.*f, %.*f)", precision, v.x, precision, v.y,
                precision, v.z);
  return buffer;
}

std::string levels(glm::ivec3 v) {
  return std::to_string(v.x) + " " + std::to_string(v.y) + " " + std::to_string(v.z);
}

// JSON has no NaN or Infinity: a value that is not finite is written as null, and the result
// names it in "not_finite" with what it was, so a script can tell a null from a missing value.
struct JsonNumbers {
  std::vector<std::pair<std::string, std::string>> notFinite;  // field path, "NaN"/"Infinity"

  std::string number(const std::string& path, double v) {
    if (!std::isfinite(v)) {
      notFinite.emplace_back(path, std::isnan(v) ? "NaN" : v > 0 ? "Infinity" : "-Infinity");
      return "null";
    }
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
  }
  std::string vec(const std::string& path, glm::vec3 v) {
    return "[" + number(path + "[0]", v.x) + ", " + number(path + "[1]", v.y) + ", " +
           number(path + "[2]", v.z) + "]";
  }
};

std::string jsonLevels(glm::ivec3 v) {
  return "[" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + "]";
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    } else out += c;
  }
  return out + "\"";
}

// "      shadow ..." for a light with shadows: what blocks it, or that nothing does.
std::string shadowLine(const LightTerm& t, const std::string& sceneFile) {
  if (!t.castsShadows) return "";
  std::ostringstream out;
  out << "      shadow: ";
  if (!t.blocker) {
    out << "none (shadows TRUE; nothing lies between the point and the light)";
  } else {
    const scene::DrawOrigin& o = *t.blocker;
    out << "blocked by " << (o.def.empty() ? "a Shape" : "Shape DEF '" + o.def + "'") << " ("
        << o.nodeType << ") at " << (o.loc.file.empty() ? sceneFile : o.loc.file) << ":" << o.loc.line
        << ", " << t.blockerDistance << " from the point"
        << (t.shadowed ? "" : ", but within shadowBias of it in the light's map");
  }
  if (t.coverage > 0.0f) {
    char share[160];
    std::snprintf(share, sizeof share,
                  "; %d of the 9 map texels around it shadow it: shadowIntensity %.3g takes %.0f%% "
                  "of diffuse and specular",
                  int(std::lround(t.coverage * 9)), t.shadowIntensity, t.shadowIntensity * t.coverage * 100.0f);
    out << share;
  } else if (t.blocker) {
    out << ": lit";
  }
  return out.str() + "\n";
}

std::string lightLabel(const LightTerm& t) {
  return t.index < 0 ? std::string("headlight") : "#" + std::to_string(t.index) + " " + lightName(t.type);
}

}  // namespace

std::string formatText(const Result& r, const std::string& sceneFile) {
  std::ostringstream out;
  out << "probe (" << r.x << "," << r.y << "): ";
  if (!r.hit) {
    out << "hits nothing (background); rendered " << levels(r.rendered) << "\n";
    if (r.linesOrPoints) out << "  (lines and points are not probed)\n";
    return out.str();
  }
  const scene::DrawOrigin& o = r.origin;
  out << (o.def.empty() ? "a Shape" : "Shape DEF '" + o.def + "'") << " (" << o.nodeType << ") at "
      << (o.loc.file.empty() ? sceneFile : o.loc.file) << ":" << o.loc.line << "\n";
  if (r.layer) out << "  layer     " << *r.layer << " of the LayerSet" << (*r.layer == 0 ? " (the root nodes)" : "") << "\n";
  out << "  position  " << vec(r.hit->position) << (r.hit->backFace ? "  (back face)" : "") << "\n";
  if (r.clipped) {
    const scene::DrawOrigin& c = r.clipped->surface;
    const x3d::FileLoc& at = r.clipped->plane.loc;
    out << "  clipped   in front of it, " << (c.def.empty() ? "a Shape" : "Shape DEF '" + c.def + "'") << " ("
        << c.nodeType << ") at " << (c.loc.file.empty() ? sceneFile : c.loc.file) << ":" << c.loc.line
        << " is cut away here by the ClipPlane at " << (at.file.empty() ? sceneFile : at.file) << ":" << at.line
        << " (world plane " << vec(glm::vec3(r.clipped->plane.plane)) << " " << r.clipped->plane.plane.w << ")\n";
  }
  out << "  normal    flat " << vec(r.mode(vkx3d::Shading::Flat).normals[0]) << "  phong "
      << vec(r.mode(vkx3d::Shading::Phong).normals[0]) << "\n";
  const ModeResult& g = r.mode(vkx3d::Shading::Gouraud);
  if (g.normals.size() == 3)
    out << "            gouraud at the vertices " << vec(g.normals[0]) << " " << vec(g.normals[1])
        << " " << vec(g.normals[2]) << "\n";
  if (r.material && r.material->model == scene::MaterialModel::Unlit) {
    out << "  material  UnlitMaterial emissive " << vec(r.material->emissiveColor)
        << " transparency " << r.material->transparency << ": not lit\n  colour    "
        << vec(r.diffuseColor) << "\n";
  } else if (r.material && r.material->model == scene::MaterialModel::Physical) {
    const scene::MaterialParams& m = *r.material;
    out << "  material  PhysicalMaterial base " << vec(m.diffuseColor) << " metallic " << m.metallic
        << " roughness " << m.roughness << " emissive " << vec(m.emissiveColor)
        << " transparency " << m.transparency << "\n  base      " << vec(r.diffuseColor)
        << " (linear; lit in linear colour, shown with gamma 1/2.2 as X_ITE does)\n";
  } else if (!r.material) {
    out << "  material  none: unlit, "
        << (r.textured ? "the texture" : r.vertexColor ? "the vertex colour" : "white") << "\n";
  } else {
    const scene::MaterialParams& m = *r.material;
    out << "  material  diffuse " << vec(m.diffuseColor) << " specular " << vec(m.specularColor)
        << " emissive " << vec(m.emissiveColor) << "\n            shininess " << m.shininess
        << " ambientIntensity " << m.ambientIntensity << " transparency " << m.transparency << "\n";
    if (r.vertexColor || r.textured)
      out << "  OD        " << vec(r.diffuseColor) << " (" << (r.textured ? "with the texture" : "the vertex colour")
          << ")\n";
  }
  if (r.textured)
    out << "  texture   at st " << r.texCoord.x << " " << r.texCoord.y << ": texel "
        << vec(glm::vec3(r.texel)) << " alpha " << r.texel.a << " ("
        << (r.textureModulates ? "modulates" : "replaces") << " the colour; sampled bilinearly "
        << "at level 0, the GPU uses mipmaps)\n"
        << (r.texelOnGpu ? "            a GeneratedCubeMapTexture's, drawn on the GPU: its texels are not known "
                           "here, the texel above is white in their place\n"
                         : "")
        << (r.texGen != scene::TextureGeneration::None
                ? "            st made by a TextureCoordinateGenerator from this point's "
                  "position or normal\n"
                : "");
  if (!r.stageTexels.empty()) {
    out << "  MultiTexture " << r.stageTexels.size() << " stages, texels";
    for (const glm::vec4& t : r.stageTexels) out << " " << vec(glm::vec3(t)) << " alpha " << t.a << ";";
    out << " (bilinear at level 0, the GPU uses mipmaps) combined into OD (in Gouraud into the lit colour)\n";
  }
  if (r.fog) out << "  fog       applied to the equation's colours\n";
  const ModeResult& shown = r.mode(r.renderedMode);
  if (r.lit && r.material->model == scene::MaterialModel::Physical) {
    out << "  lights (linear; atten is the whole falloff: X3D attenuation, 1/d^2 range, spot):\n";
    if (shown.lights.empty() && !shown.environment) out << "    none reach it\n";
    for (const LightTerm& t : shown.lights)
      out << "    " << lightLabel(t) << ": N.L " << t.NdotL << " N.H " << t.NdotH << " atten "
          << t.attenuation << "\n      diffuse " << vec(t.diffuse) << " specular "
          << vec(t.specular) << "\n" << shadowLine(t, sceneFile);
    if (shown.environment)
      out << "    EnvironmentLight (its cube filtered as the GPU filters it)"
          << (shown.environment->occlusion != 1.0f
                  ? ", times " + std::to_string(shown.environment->occlusion) + " of the occlusion texture"
                  : std::string())
          << "\n      diffuse " << vec(shown.environment->diffuse) << " specular "
          << vec(shown.environment->specular) << "\n";
    out << "  emissive  " << vec(r.emissive) << "\n";
  } else if (r.lit && r.material->model == scene::MaterialModel::Phong) {
    out << "  lights (" << modeName(r.renderedMode)
        << (r.renderedMode == vkx3d::Shading::Gouraud
                ? ", interpolated from the vertices; N.L, N.H and factors at the nearest"
                : "")
        << "; terms include atten x spot x colour):\n";
    if (shown.lights.empty()) out << "    none reach it\n";
    for (const LightTerm& t : shown.lights)
      out << "    " << lightLabel(t)
          << (t.type == scene::LightType::Directional ? " direction " + vec(t.direction)
                                                      : " at " + vec(t.location))
          << ": N.L " << t.NdotL << " N.H " << t.NdotH << " atten " << t.attenuation << " spot " << t.spot
          << "\n      ambient " << vec(t.ambient) << " diffuse " << vec(t.diffuse) << " specular "
          << vec(t.specular) << "\n" << shadowLine(t, sceneFile);
    out << "  emissive  " << vec(r.emissive) << "\n";
  }
  out << "  equation  ";
  for (const ModeResult& m : r.modes)
    out << modeName(m.mode) << " " << levels(toLevels(m.color)) << (&m == &r.modes.back() ? "" : "   ");
  glm::ivec3 gap = glm::abs(r.rendered - toLevels(shown.color));
  out << "\n  rendered  " << levels(r.rendered) << " (" << modeName(r.renderedMode) << "; "
      << std::max({gap.x, gap.y, gap.z}) << " levels from the equation)\n";
  if (r.linesOrPoints) out << "  (lines and points in the scene are not probed)\n";
  return out.str();
}

std::string formatJson(const std::vector<Result>& results) {
  std::ostringstream out;
  out << "[";
  for (size_t i = 0; i < results.size(); ++i) {
    const Result& r = results[i];
    JsonNumbers n;
    out << (i ? ",\n " : "\n ") << "{\"x\": " << r.x << ", \"y\": " << r.y
        << ", \"hit\": " << (r.hit ? "true" : "false") << ", \"rendered\": " << jsonLevels(r.rendered)
        << ", \"rendered_mode\": \"" << modeName(r.renderedMode) << "\"";
    if (r.hit) {
      out << ", \"def\": " << jsonString(r.origin.def) << ", \"node\": " << jsonString(r.origin.nodeType)
          << ", \"file\": " << jsonString(r.origin.loc.file) << ", \"line\": " << r.origin.loc.line
          << ", \"position\": " << n.vec("position", r.hit->position)
          << ", \"back_face\": " << (r.hit->backFace ? "true" : "false");
      if (r.layer) out << ", \"layer\": " << *r.layer;
      if (r.clipped)
        out << ", \"clipped\": {\"def\": " << jsonString(r.clipped->surface.def)
            << ", \"node\": " << jsonString(r.clipped->surface.nodeType)
            << ", \"file\": " << jsonString(r.clipped->surface.loc.file)
            << ", \"line\": " << r.clipped->surface.loc.line
            << ", \"clip_plane_file\": " << jsonString(r.clipped->plane.loc.file)
            << ", \"clip_plane_line\": " << r.clipped->plane.loc.line << "}";
      out
          << ", \"textured\": " << (r.textured ? "true" : "false")
          << ", \"vertex_color\": " << (r.vertexColor ? "true" : "false")
          << ", \"fog\": " << (r.fog ? "true" : "false")
          << ", \"diffuse_used\": " << n.vec("diffuse_used", r.diffuseColor);
      if (r.textured)
        out << ", \"texture\": {\"st\": [" << n.number("texture.st[0]", r.texCoord.x) << ", "
            << n.number("texture.st[1]", r.texCoord.y)
            << "], \"texel\": " << n.vec("texture.texel", glm::vec3(r.texel))
            << ", \"alpha\": " << n.number("texture.alpha", r.texel.a)
            << ", \"modulates\": " << (r.textureModulates ? "true" : "false")
            << ", \"texel_on_gpu\": " << (r.texelOnGpu ? "true" : "false") << "}";
      if (!r.stageTexels.empty()) {
        out << ", \"texture_stages\": [";
        for (size_t i = 0; i < r.stageTexels.size(); ++i)
          out << (i ? ", " : "") << "{\"texel\": "
              << n.vec("texture_stages.texel", glm::vec3(r.stageTexels[i]))
              << ", \"alpha\": " << n.number("texture_stages.alpha", r.stageTexels[i].a) << "}";
        out << "]";
      }
      if (r.material) {
        const scene::MaterialParams& m = *r.material;
        const char* model = m.model == scene::MaterialModel::Unlit      ? "unlit"
                            : m.model == scene::MaterialModel::Physical ? "physical"
                                                                        : "phong";
        out << ", \"material\": {\"model\": \"" << model
            << "\", \"diffuse\": " << n.vec("material.diffuse", m.diffuseColor)
            << ", \"specular\": " << n.vec("material.specular", m.specularColor)
            << ", \"emissive\": " << n.vec("material.emissive", m.emissiveColor)
            << ", \"shininess\": " << n.number("material.shininess", m.shininess)
            << ", \"ambient_intensity\": " << n.number("material.ambient_intensity", m.ambientIntensity)
            << ", \"transparency\": " << n.number("material.transparency", m.transparency)
            << ", \"metallic\": " << n.number("material.metallic", m.metallic)
            << ", \"roughness\": " << n.number("material.roughness", m.roughness) << "}";
      } else {
        out << ", \"material\": null";
      }
      out << ", \"emissive\": " << n.vec("emissive", r.emissive) << ", \"modes\": {";
      for (size_t k = 0; k < r.modes.size(); ++k) {
        const ModeResult& m = r.modes[k];
        const std::string at = std::string("modes.") + modeName(m.mode);
        out << (k ? ", " : "") << "\"" << modeName(m.mode) << "\": {\"normals\": [";
        for (size_t i = 0; i < m.normals.size(); ++i)
          out << (i ? ", " : "") << n.vec(at + ".normals[" + std::to_string(i) + "]", m.normals[i]);
        out << "], \"color\": " << n.vec(at + ".color", m.color)
            << ", \"levels\": " << jsonLevels(toLevels(m.color)) << ", \"lights\": [";
        for (size_t l = 0; l < m.lights.size(); ++l) {
          const LightTerm& t = m.lights[l];
          const std::string light = at + ".lights[" + std::to_string(l) + "].";
          out << (l ? ", " : "") << "{\"light\": " << jsonString(lightLabel(t))
              << ", \"index\": " << t.index << ", \"location\": " << n.vec(light + "location", t.location)
              << ", \"direction\": " << n.vec(light + "direction", t.direction)
              << ", \"n_dot_l\": " << n.number(light + "n_dot_l", t.NdotL)
              << ", \"n_dot_h\": " << n.number(light + "n_dot_h", t.NdotH)
              << ", \"attenuation\": " << n.number(light + "attenuation", t.attenuation)
              << ", \"spot\": " << n.number(light + "spot", t.spot)
              << ", \"ambient\": " << n.vec(light + "ambient", t.ambient)
              << ", \"diffuse\": " << n.vec(light + "diffuse", t.diffuse)
              << ", \"specular\": " << n.vec(light + "specular", t.specular);
          if (t.castsShadows) {
            out << ", \"shadow\": {\"intensity\": " << n.number(light + "shadow.intensity", t.shadowIntensity)
                << ", \"blocked_by\": ";
            if (t.blocker)
              out << "{\"def\": " << jsonString(t.blocker->def) << ", \"node\": " << jsonString(t.blocker->nodeType)
                  << ", \"file\": " << jsonString(t.blocker->loc.file) << ", \"line\": " << t.blocker->loc.line
                  << ", \"distance\": " << n.number(light + "shadow.blocked_by.distance", t.blockerDistance) << "}";
            else
              out << "null";
            out << ", \"shadowed\": " << (t.shadowed ? "true" : "false")
                << ", \"coverage\": " << n.number(light + "shadow.coverage", t.coverage) << "}";
          }
          out << "}";
        }
        out << "]";
        if (m.environment)
          out << ", \"environment\": {\"diffuse\": " << n.vec(at + ".environment.diffuse", m.environment->diffuse)
              << ", \"specular\": " << n.vec(at + ".environment.specular", m.environment->specular)
              << ", \"occlusion\": " << n.number(at + ".environment.occlusion", m.environment->occlusion) << "}";
        out << "}";
      }
      out << "}";
    }
    out << ", \"not_finite\": [";
    for (size_t k = 0; k < n.notFinite.size(); ++k)
      out << (k ? ", " : "") << "{\"field\": " << jsonString(n.notFinite[k].first)
          << ", \"value\": \"" << n.notFinite[k].second << "\"}";
    out << "]}";
  }
  out << "\n]\n";
  return out.str();
}

}  // namespace probe
