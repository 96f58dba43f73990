#include "scene/multi_texture.h"

#include <algorithm>
#include <array>
#include <string>
#include <utility>

#include "scene/textures.h"
#include "x3d/diagnostics.h"
#include "x3d/nodes.h"

namespace scene {
namespace {

constexpr std::array<std::pair<std::string_view, TextureMode>, 20> kModes{{
    {"REPLACE", TextureMode::Replace},
    {"MODULATE", TextureMode::Modulate},
    {"MODULATE2X", TextureMode::Modulate2X},
    {"MODULATE4X", TextureMode::Modulate4X},
    {"ADD", TextureMode::Add},
    {"ADDSIGNED", TextureMode::AddSigned},
    {"ADDSIGNED2X", TextureMode::AddSigned2X},
    {"ADDSMOOTH", TextureMode::AddSmooth},
    {"SUBTRACT", TextureMode::Subtract},
    {"BLENDDIFFUSEALPHA", TextureMode::BlendDiffuseAlpha},
    {"BLENDTEXTUREALPHA", TextureMode::BlendTextureAlpha},
    {"BLENDFACTORALPHA", TextureMode::BlendFactorAlpha},
    {"BLENDCURRENTALPHA", TextureMode::BlendCurrentAlpha},
    {"MODULATEALPHA_ADDCOLOR", TextureMode::ModulateAlphaAddColor},
    {"MODULATEINVALPHA_ADDCOLOR", TextureMode::ModulateInvAlphaAddColor},
    {"MODULATEINVCOLOR_ADDALPHA", TextureMode::ModulateInvColorAddAlpha},
    {"DOTPRODUCT3", TextureMode::DotProduct3},
    {"SELECTARG1", TextureMode::SelectArg1},
    {"SELECTARG2", TextureMode::SelectArg2},
    {"OFF", TextureMode::Off},
}};

std::string_view trimmed(std::string_view s) {
  constexpr std::string_view kSpace = " \t\r\n";
  const size_t begin = s.find_first_not_of(kSpace);
  if (begin == s.npos) return {};
  return s.substr(begin, s.find_last_not_of(kSpace) - begin + 1);
}

std::optional<TextureMode> modeNamed(std::string_view name) {
  for (const auto& [text, mode] : kModes)
    if (text == name) return mode;
  return std::nullopt;
}

// One mode string: "MODE" for RGB and alpha, or "RGBMODE,ALPHAMODE" (X_ITE splits at commas).
// A name it does not know is MODULATE; `unknown` collects it. Castle Game Engine's
// "RGBMODE / ALPHAMODE" is such a name, as X_ITE reads it: Castle's sources choose the second
// argument where X_ITE's replace the first, so reading its pairs would draw what neither does.
std::pair<TextureMode, TextureMode> modesOf(std::string_view text, std::string& unknown) {
  const size_t comma = text.find(',');
  const std::string_view rgb = trimmed(text.substr(0, comma));
  const std::string_view alpha = comma == text.npos ? rgb : trimmed(text.substr(comma + 1));
  auto read = [&](std::string_view name) {
    std::optional<TextureMode> mode = modeNamed(name);
    if (!mode && unknown.empty()) unknown = std::string(name);
    return mode.value_or(TextureMode::Modulate);
  };
  const TextureMode rgbMode = read(rgb);
  return {rgbMode, read(alpha)};
}

// The TextureCoordinateGenerator's mode, None for a TextureCoordinate or a mode vkx3d does not
// make (flatten.cpp warns of those where it reads the geometry's own generator).
TextureGeneration generationOf(const x3d::Node* node) {
  if (!node || node->kind != x3d::NodeKind::TextureCoordinateGenerator) return TextureGeneration::None;
  const auto& generator = static_cast<const x3d::TextureCoordinateGenerator&>(*node);
  return textureGenerationNamed(generator.mode).value_or(TextureGeneration::None);
}

const x3d::TextureCoordinateGenerator* generatorOf(const x3d::Node& geometry) {
  if (x3d::isComposedGeometry(geometry.kind))
    return static_cast<const x3d::ComposedGeometryNode&>(geometry).texCoordGenerator.get();
  if (geometry.kind == x3d::NodeKind::ElevationGrid)
    return static_cast<const x3d::ElevationGrid&>(geometry).texCoordGenerator.get();
  return nullptr;
}

// A stage's two arguments combined by `mode`, as X_ITE's getTextureColor(): T is the colour
// (glm::vec3, each argument's own alpha beside it) or the alpha (float, the alphas again).
// One formula serves both: X_ITE's alpha of each mode is its colour formula on the alphas.
template <class T>
T combined(TextureMode mode, T x, T y, float xAlpha, float yAlpha, float diffuseAlpha,
           float factorAlpha, T dot3, T current) {
  switch (mode) {
    case TextureMode::Replace: return x;
    case TextureMode::Modulate: return x * y;
    case TextureMode::Modulate2X: return x * y * 2.0f;
    case TextureMode::Modulate4X: return x * y * 4.0f;
    case TextureMode::Add: return x + y;
    case TextureMode::AddSigned: return x + y - 0.5f;
    case TextureMode::AddSigned2X: return (x + y - 0.5f) * 2.0f;
    case TextureMode::AddSmooth: return x + (1.0f - x) * y;
    case TextureMode::Subtract: return x - y;
    case TextureMode::BlendDiffuseAlpha: return x * diffuseAlpha + y * (1.0f - diffuseAlpha);
    case TextureMode::BlendTextureAlpha: return x * xAlpha + y * (1.0f - xAlpha);
    case TextureMode::BlendFactorAlpha: return x * factorAlpha + y * (1.0f - factorAlpha);
    case TextureMode::BlendCurrentAlpha: return x * yAlpha + y * (1.0f - yAlpha);
    case TextureMode::ModulateAlphaAddColor: return x + xAlpha * y;
    case TextureMode::ModulateInvAlphaAddColor: return (1.0f - xAlpha) * y + x;
    case TextureMode::ModulateInvColorAddAlpha: return (1.0f - x) * y + xAlpha;
    case TextureMode::DotProduct3: return dot3;
    case TextureMode::SelectArg1: return x;
    case TextureMode::SelectArg2: return y;
    case TextureMode::Off: break;
  }
  return current;
}

}  // namespace

MultiTextureParams multiTextureParams(const x3d::MultiTexture& node,
                                      const std::function<int32_t(const x3d::Texture2DNode&)>& textureFor,
                                      x3d::Diagnostics& diag) {
  MultiTextureParams params{.factor = glm::vec4(node.color, node.alpha)};
  const size_t count = std::min(node.texture.size(), kMaxTextureStages);
  if (node.texture.size() > kMaxTextureStages)
    diag.warning(node.loc, "<MultiTexture> has " + std::to_string(node.texture.size()) +
                               " textures; the first " + std::to_string(kMaxTextureStages) +
                               " are drawn (X_ITE's limit too)");
  std::string unknownMode, unknownSource, unknownFunction;
  for (size_t i = 0; i < count; ++i) {
    TextureStage stage;
    if (node.texture[i]) stage.texture = textureFor(*node.texture[i]);
    if (i < node.mode.size()) std::tie(stage.mode, stage.alphaMode) = modesOf(node.mode[i], unknownMode);
    if (i < node.source.size()) {
      const std::string_view s = trimmed(node.source[i]);
      if (s == "DIFFUSE") stage.source = TextureSource::Diffuse;
      else if (s == "SPECULAR") stage.source = TextureSource::Specular;
      else if (s == "FACTOR") stage.source = TextureSource::Factor;
      else if (!s.empty() && unknownSource.empty()) unknownSource = std::string(s);
    }
    if (i < node.function.size()) {
      const std::string_view f = trimmed(node.function[i]);
      if (f == "COMPLEMENT") stage.function = TextureFunction::Complement;
      else if (f == "ALPHAREPLICATE") stage.function = TextureFunction::AlphaReplicate;
      else if (!f.empty() && unknownFunction.empty()) unknownFunction = std::string(f);
    }
    params.stages.push_back(stage);
  }
  if (!unknownMode.empty())
    diag.warning(node.loc, "<MultiTexture> mode '" + unknownMode +
                               "' is not a texture mode (REPLACE, MODULATE, ADD, SUBTRACT, "
                               "SELECTARG1... with 'RGBMODE,ALPHAMODE' for two); using MODULATE");
  if (!unknownSource.empty())
    diag.warning(node.loc, "<MultiTexture> source '" + unknownSource +
                               "' is not DIFFUSE, SPECULAR or FACTOR; using the texture");
  if (!unknownFunction.empty())
    diag.warning(node.loc, "<MultiTexture> function '" + unknownFunction +
                               "' is not COMPLEMENT or ALPHAREPLICATE; using none");
  return params;
}

void setStageTransforms(MultiTextureParams& params, const x3d::Appearance& appearance) {
  std::vector<const x3d::TextureTransform*> transforms;
  if (appearance.textureTransform) transforms.push_back(appearance.textureTransform.get());
  if (appearance.multiTextureTransform)
    for (const auto& t : appearance.multiTextureTransform->textureTransform) transforms.push_back(t.get());
  if (transforms.empty()) return;
  for (size_t i = 0; i < params.stages.size(); ++i) {
    const x3d::TextureTransform* t = transforms[std::min(i, transforms.size() - 1)];
    params.stages[i].textureFromTexCoord = t ? textureMatrix(*t) : glm::mat4(1.0f);
  }
}

bool setStageCoordinates(MultiTextureParams& params, const x3d::Node& geometry) {
  if (const x3d::TextureCoordinateGenerator* generator = generatorOf(geometry)) {
    for (TextureStage& stage : params.stages) stage.texGen = generationOf(generator);
    return false;
  }
  const x3d::MultiTextureCoordinate* multi = multiTexCoordOf(geometry);
  if (!multi || multi->texCoord.empty()) return false;
  const x3d::Node* explicitSet = explicitTexCoord(geometry);
  bool another = false;
  for (size_t i = 0; i < params.stages.size(); ++i) {
    const x3d::Node* entry = multi->texCoord[std::min(i, multi->texCoord.size() - 1)].get();
    params.stages[i].texGen = generationOf(entry);
    another |= entry && entry->kind == x3d::NodeKind::TextureCoordinate && entry != explicitSet;
  }
  return another;
}

glm::vec4 combineStages(const MultiTextureParams& params, std::span<const glm::vec4> texels,
                        glm::vec4 current, glm::vec4 specular) {
  const glm::vec4 diffuse = current;
  for (size_t i = 0; i < params.stages.size() && i < texels.size(); ++i) {
    const TextureStage& stage = params.stages[i];
    glm::vec4 arg1 = texels[i], arg2 = current;
    if (stage.source == TextureSource::Diffuse) arg1 = diffuse;
    else if (stage.source == TextureSource::Specular) arg1 = specular;
    else if (stage.source == TextureSource::Factor) arg1 = params.factor;
    if (stage.function == TextureFunction::Complement) arg1 = 1.0f - arg1;
    else if (stage.function == TextureFunction::AlphaReplicate) arg1.a = arg2.a;
    const float dot3 = glm::dot(glm::vec3(arg1) * 2.0f - 1.0f, glm::vec3(arg2) * 2.0f - 1.0f);
    current = glm::vec4(combined(stage.mode, glm::vec3(arg1), glm::vec3(arg2), arg1.a, arg2.a, diffuse.a,
                                 params.factor.a, glm::vec3(dot3), glm::vec3(current)),
                        combined(stage.alphaMode, arg1.a, arg2.a, arg1.a, arg2.a, diffuse.a,
                                 params.factor.a, dot3, current.a));
  }
  return current;
}

const x3d::MultiTextureCoordinate* multiTexCoordOf(const x3d::Node& geometry) {
  if (x3d::isComposedGeometry(geometry.kind))
    return static_cast<const x3d::ComposedGeometryNode&>(geometry).multiTexCoord.get();
  if (geometry.kind == x3d::NodeKind::ElevationGrid)
    return static_cast<const x3d::ElevationGrid&>(geometry).multiTexCoord.get();
  return nullptr;
}

const x3d::TextureCoordinate* explicitTexCoord(const x3d::Node& geometry) {
  const x3d::TextureCoordinate* single = nullptr;
  if (x3d::isComposedGeometry(geometry.kind))
    single = static_cast<const x3d::ComposedGeometryNode&>(geometry).texCoord.get();
  else if (geometry.kind == x3d::NodeKind::ElevationGrid)
    single = static_cast<const x3d::ElevationGrid&>(geometry).texCoord.get();
  if (single) return single;
  if (const x3d::MultiTextureCoordinate* multi = multiTexCoordOf(geometry))
    for (const x3d::NodePtr& entry : multi->texCoord)
      if (entry && entry->kind == x3d::NodeKind::TextureCoordinate)
        return static_cast<const x3d::TextureCoordinate*>(entry.get());
  return nullptr;
}

}  // namespace scene
