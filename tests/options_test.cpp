// The command line's one option table (app/options.cpp): --help lists every option it parses,
// and a batch LIST line may set exactly those --help marks with '*'.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "app/options.h"

namespace {

struct Listed {
  std::string name;
  bool perScene;
};

// The options --help lists: "  * -w, --width N   ..." (per scene) or "    --device NAME ...".
std::vector<Listed> listedOptions() {
  std::vector<Listed> out;
  std::istringstream help(helpText());
  const std::regex row(R"(^  ([* ]) (-[-a-z]+)(, (--[-a-z]+))?\b.*)");
  for (std::string line; std::getline(help, line);) {
    std::smatch m;
    if (!std::regex_match(line, m, row)) continue;
    out.push_back({m[2], m[1] == "*"});
    if (m[4].matched) out.push_back({m[4], m[1] == "*"});
  }
  return out;
}

}  // namespace

TEST(Options, HelpListsEveryOptionAndABatchLineTakesTheMarkedOnes) {
  std::vector<Listed> listed = listedOptions();
  ASSERT_GE(listed.size(), 28u) << helpText();
  int perScene = 0;
  for (const Listed& option : listed) {
    SCOPED_TRACE(option.name);
    // The command line knows it: whatever is wrong with "x", it is not an unknown option.
    const char* argv[] = {"vkx3d", option.name.c_str(), "x", "a.x3d", "b.png"};
    EXPECT_EQ(parseOptions(5, argv).error.find("unknown option"), std::string::npos);
    ParsedOptions line = parseBatchLine(Options{.offscreen = true}, {"a.x3d", "b.png", option.name, "x"});
    const bool refused = line.error.find("applies to the whole batch") != std::string::npos;
    EXPECT_EQ(refused, !option.perScene) << line.error;
    perScene += option.perScene;
  }
  EXPECT_EQ(perScene, 20) << "-w --width -h --height --size --shading --msaa --view-all --headlight "
                             "--tone-mapping --background --oit --exposure --texture-filter --time --step --frames "
                             "--fps --max-triangles --max-instances";
  const char* unknown[] = {"vkx3d", "--bogus"};
  EXPECT_EQ(parseOptions(2, unknown).error, "unknown option '--bogus'");
}

TEST(Options, MissingAndEmptyValuesSayWhatIsNeeded) {
  auto error = [](std::vector<const char*> args) {
    args.insert(args.begin(), "vkx3d");
    return parseOptions(int(args.size()), args.data()).error;
  };
  EXPECT_EQ(error({"--size"}), "--size needs WxH");
  EXPECT_EQ(error({"--device", ""}), "--device needs a name");
  EXPECT_EQ(error({"--root"}), "--root needs a folder");
  EXPECT_EQ(error({"--width", ""}), "--width must be a whole number from 1 to 16384, got ''");
  EXPECT_EQ(error({"--frames"}), "--frames needs a value");
  EXPECT_EQ(error({"--shading=toon"}), "--shading must be flat, gouraud, phong or all, got 'toon'");
  EXPECT_EQ(error({"--step", "0"}), "--step must be from 0.0001 to 1 seconds, got '0'");
  EXPECT_EQ(error({"--step", "2"}), "--step must be from 0.0001 to 1 seconds, got '2'");
  const char* good[] = {"vkx3d", "--offscreen", "--step", "0.25", "a.x3d", "b.png"};
  ParsedOptions parsed = parseOptions(6, good);
  EXPECT_EQ(parsed.error, "");
  EXPECT_EQ(worldSettings(parsed.options).step, 0.25);
}
