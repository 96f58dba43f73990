// libFuzzer target: a scene file's bytes -> front end -> SceneBuilder -> animate -> flatten,
// everything before the GPU. Built by `make fuzz` (clang, -fsanitize=fuzzer,address,undefined)
// and run once per front end: XML seeded with scenes/ and tests/bad/; ClassicVRML with
// VKX3D_FUZZ_ENCODING=classic, every input behind a "#X3D V4.0 utf8" line so that no mutation
// leaves the classic reader, seeded with tests/encodings/classic and vrml97; JSON seeded with
// tests/encodings/json; glTF seeded with tests/bad/gltf_* and a few of ../shared/gltf's models
// (.gltf and .glb: the bytes pick the front end). A crash, a sanitizer report, a timeout or running out of memory is a
// finding: each one becomes a case in tests/bad/cases.txt.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "scene/animation.h"
#include "scene/flatten.h"
#include "x3d/parser.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool classic = [] {
    const char* e = std::getenv("VKX3D_FUZZ_ENCODING");
    return e && std::strcmp(e, "classic") == 0;
  }();
  std::string text = classic ? "#X3D V4.0 utf8\n" : "";
  text.append(reinterpret_cast<const char*>(data), size);
  // A file name in a folder that does not exist: relative texture urls fail fast.
  x3d::ParseResult parsed = x3d::parseString(text, "/nonexistent/fuzz.x3d");
  if (!parsed.ok()) return 0;
  scene::Animation animation = scene::prepareAnimation(parsed.scene, parsed.diagnostics);
  // A script may run at each of the 331 timestamps to 5.5 s: lower limits than the command
  // line's, so that an input takes a few seconds at most.
  if (animation.scripts) animation.scripts->limits = {.instructions = 256 * 1024, .seconds = 1, .bytes = size_t(64) << 20};
  scene::FlattenCache cache;
  // Lower limits than the command line's: an input may take a few seconds at most.
  scene::FlattenOptions options{.cache = &cache, .maxTriangles = 2'000'000, .maxInstances = 200'000};
  for (double t : {0.0, 0.37, 5.5}) {
    scene::AnimateResult changes = scene::animate(animation, t);
    options.changed = t > 0.0 ? &changes.changed : nullptr;
    x3d::Diagnostics diagnostics;
    scene::DrawList drawList = scene::flatten(parsed.scene, options, diagnostics);
    for (const x3d::Diagnostic& d : diagnostics.items) (void)d.format();
  }
  return 0;
}
