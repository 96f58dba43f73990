// The tools as a user meets them, through the real binary: `vkx3d diff`, --probe, --shading
// all, and the command-line conventions (format by extension, "-" for stdout, --msaa, --size).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <filesystem>
#include <fstream>

#include "image/compare.h"
#include "image/png.h"
#include "test_support.h"

using namespace testing_support;

namespace {

CommandResult run(const std::string& args, bool separateStderr = false) {
  // stdout, and stderr unless `separateStderr`
  return runCommand(std::string(VKX3D_BINARY) + " " + args +
                    (separateStderr ? " 2>/dev/null" : " 2>&1"));
}

std::filesystem::path tempDir() { return testTempDir("vkx3d_tools_test"); }

std::string q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

image::Image flat(uint32_t w, uint32_t h, uint8_t level) {
  return {w, h, std::vector<uint8_t>(size_t(w) * h * 3, level)};
}

const std::string kScene = std::string(VKX3D_SOURCE_DIR) + "/scenes/lighting_showcase.x3d";

}  // namespace

TEST(Diff, PrintsTheMetricsAndWritesAHeatMap) {
  auto dir = tempDir();
  image::Image a = flat(40, 30, 100), b = flat(40, 30, 100);
  for (uint32_t x = 0; x < 40; ++x) b.rgb[(10 * 40 + x) * 3] = 150;  // one row off by 50 in red
  image::writePng((dir / "a.png").string(), a);
  image::writePng((dir / "b.png").string(), b);
  CommandResult r = run("diff " + q(dir / "a.png") + " " + q(dir / "b.png") + " --out " + q(dir / "heat.png"));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("largest    50 levels"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("share >16  3.333%"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("PSNR"), std::string::npos) << r.output;
  auto heat = image::readPng((dir / "heat.png").string());
  ASSERT_TRUE(heat);
  EXPECT_EQ(heat->width, 40u);
  EXPECT_GT(heat->pixel(5, 10)[0], 200);  // off by 50: orange to yellow
  EXPECT_LT(heat->pixel(5, 5)[0], 40);    // equal: dark grey
}

TEST(Diff, ExitsWith1BeyondTheLimitsAnd0Within) {
  auto dir = tempDir();
  image::writePng((dir / "a.png").string(), flat(20, 20, 100));
  image::writePng((dir / "b.png").string(), flat(20, 20, 104));
  std::string both = "diff " + q(dir / "a.png") + " " + q(dir / "b.png");
  EXPECT_EQ(run(both + " --max-mae 5").exitCode, 0);
  CommandResult over = run(both + " --max-mae 3");
  EXPECT_EQ(over.exitCode, 1);
  EXPECT_NE(over.output.find("beyond the limits: MAE 4.000 > 3"), std::string::npos) << over.output;
  EXPECT_EQ(run(both + " --max-share 0").exitCode, 0);  // 4 levels is under the threshold 16
  EXPECT_EQ(run(both + " --threshold 3 --max-share 50%").exitCode, 1);
  EXPECT_EQ(run(both + " --max-bias 3.5").exitCode, 1);  // a - b = -4 everywhere inside
  EXPECT_EQ(run(both + " --max-bias 4").exitCode, 0);
}

TEST(Diff, DifferentSizesAndBadArgumentsExitWith2) {
  auto dir = tempDir();
  image::writePng((dir / "a.png").string(), flat(20, 20, 100));
  image::writePng((dir / "b.png").string(), flat(20, 21, 100));
  CommandResult r = run("diff " + q(dir / "a.png") + " " + q(dir / "b.png"));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("differ in size"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("20x21"), std::string::npos) << r.output;
  EXPECT_EQ(run("diff " + q(dir / "a.png")).exitCode, 2);
  EXPECT_EQ(run("diff " + q(dir / "a.png") + " " + q(dir / "missing.png")).exitCode, 2);
  EXPECT_EQ(run("diff " + q(dir / "a.png") + " " + q(dir / "a.png") + " --max-mae x").exitCode, 2);
  EXPECT_EQ(run("diff --help").exitCode, 0);
}

TEST(Conventions, OutputFormatFollowsTheExtension) {
  auto dir = tempDir();
  CommandResult jpg = run("--offscreen --quiet --size 120x80 " + q(kScene) + " " + q(dir / "out.jpg"));
  ASSERT_EQ(jpg.exitCode, 0) << jpg.output;
  std::ifstream in(dir / "out.jpg", std::ios::binary);
  char magic[3] = {};
  in.read(magic, 3);
  EXPECT_EQ(std::string(magic, 3), "\xFF\xD8\xFF");  // a JPEG, not a PNG
  auto decoded = image::readPng((dir / "out.jpg").string());
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded->width, 120u);
  EXPECT_EQ(decoded->height, 80u);
  CommandResult bmp = run("--offscreen " + q(kScene) + " " + q(dir / "out.bmp"));
  EXPECT_EQ(bmp.exitCode, 1);
  EXPECT_NE(bmp.output.find(".png, .jpg or .jpeg"), std::string::npos) << bmp.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.bmp"));
}

TEST(Conventions, DashWritesThePngToStdout) {
  auto dir = tempDir();
  CommandResult r = run("--offscreen --quiet -w 64 -h 48 " + q(kScene) + " -", true);
  ASSERT_EQ(r.exitCode, 0);
  ASSERT_GT(r.output.size(), 8u);
  EXPECT_EQ(r.output.substr(0, 8), "\x89PNG\r\n\x1a\n");
  std::ofstream(dir / "piped.png", std::ios::binary) << r.output;
  auto img = image::readPng((dir / "piped.png").string());
  ASSERT_TRUE(img);
  EXPECT_EQ(img->width, 64u);
  EXPECT_FALSE(std::filesystem::exists("-"));
}

TEST(Conventions, MsaaIsLoweredWithOneWarning) {
  auto dir = tempDir();
  CommandResult r = run("--offscreen --msaa 8 --size 64x48 " + q(kScene) + " " + q(dir / "o.png"));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  size_t first = r.output.find("MSAA");
  // lavapipe offers 1 and 4: 8 becomes 4 with a warning; a device with 8 says nothing.
  if (first != std::string::npos) {
    EXPECT_EQ(r.output.find("MSAA", first + 1), std::string::npos) << r.output;
  }
  EXPECT_EQ(run("--offscreen --msaa 2 --size 64x48 " + q(kScene) + " " + q(dir / "o.png")).exitCode, 0);
  EXPECT_EQ(run("--offscreen --msaa 3 " + q(kScene) + " " + q(dir / "o.png")).exitCode, 1);
  EXPECT_EQ(run("--offscreen --size 64by48 " + q(kScene) + " " + q(dir / "o.png")).exitCode, 1);
}

TEST(Tools, ShadingAllWritesThreeLabelledPanels) {
  auto dir = tempDir();
  CommandResult r = run("--offscreen --quiet --shading all --size 100x80 " + q(kScene) + " " + q(dir / "s.png"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  auto img = image::readPng((dir / "s.png").string());
  ASSERT_TRUE(img);
  EXPECT_EQ(img->width, 300u);
  EXPECT_EQ(img->height, 80u);
  EXPECT_EQ(run("--shading all " + q(kScene)).exitCode, 1);  // the window shows one mode
}

TEST(Tools, ProbePrintsTextAndJson) {
  REQUIRE_SCENE("mineiro.x3d");  // the course's scene: a TriangleSet under the headlight
  auto dir = tempDir();
  const std::string mineiro = sceneFile("mineiro.x3d");
  std::string base = "--offscreen --quiet --size 300x200 --probe 150,100 --probe 0,0 " + q(mineiro) + " " +
                     q(dir / "p.png");
  CommandResult text = run(base);
  ASSERT_EQ(text.exitCode, 0) << text.output;
  EXPECT_NE(text.output.find("probe (150,100): a Shape (TriangleSet) at"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("headlight"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("probe (0,0): hits nothing"), std::string::npos) << text.output;
  CommandResult json = run(base + " --probe-json");
  ASSERT_EQ(json.exitCode, 0);
  auto objects = json.output.find("\"x\": 150");
  EXPECT_NE(objects, std::string::npos) << json.output;
  EXPECT_NE(json.output.find("\"hit\": false"), std::string::npos);
  EXPECT_EQ(run("--offscreen --size 300x200 --probe 300,10 " + q(kScene) + " " + q(dir / "p.png")).exitCode, 1);
}

namespace {

// Every src="..." and href="..." in the page (no anchors), as written.
std::vector<std::string> linksIn(const std::string& html) {
  std::vector<std::string> links;
  for (const char* attribute : {"src=\"", "href=\""})
    for (size_t at = html.find(attribute); at != std::string::npos; at = html.find(attribute, at + 1)) {
      size_t begin = at + std::strlen(attribute), end = html.find('"', begin);
      std::string link = html.substr(begin, end - begin);
      if (!link.empty() && link[0] != '#') links.push_back(link);
    }
  return links;
}

std::string readAll(const std::filesystem::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The page names every case that left results in `dir`, and every image it links exists.
void expectCompleteReport(const std::filesystem::path& dir) {
  std::string page = readAll(dir / "index.html");
  ASSERT_FALSE(page.empty()) << dir / "index.html";
  EXPECT_EQ(page.find("<script"), std::string::npos);
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".tsv") continue;
    ++cases;
    std::string name = entry.path().stem().string();
    EXPECT_NE(page.find("<tr id=\"" + name + "\""), std::string::npos) << name << " is not in the page";
  }
  EXPECT_GT(cases, 0);
  std::vector<std::string> links = linksIn(page);
  EXPECT_GE(links.size(), size_t(cases) * 3);
  for (const std::string& link : links) EXPECT_TRUE(std::filesystem::exists(dir / link)) << link;
}

}  // namespace

TEST(Report, NamesEveryCaseAndEveryImageItLinksExists) {
  auto dir = tempDir() / "report";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const char* names[] = {"alpha-phong", "beta-flat", "gamma-gouraud-castle"};
  const char* verdicts[] = {"PASS", "FAIL", "PENDING"};
  for (int i = 0; i < 3; ++i) {
    std::string n = names[i];
    for (const char* kind : {"-vkx3d.png", "-reference.png", "-diff.png"})
      image::writePng((dir / (n + kind)).string(), flat(8, 8, 50));
    std::ofstream(dir / (n + ".tsv")) << n << "\tscene\tphong\txite/" << n << ".png\t" << verdicts[i]
                                      << "\t0.5\t1.0\t0.2\t1\t2\t1\t40\t" << (i == 2 ? "why" : "") << "\n";
  }
  std::string command = std::string(VKX3D_PYTHON) + " '" VKX3D_SOURCE_DIR "/tests/make_report.py' '" +
                        dir.string() + "' > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);
  expectCompleteReport(dir);
  std::string page = readAll(dir / "index.html");
  EXPECT_LT(page.find("beta-flat"), page.find("alpha-phong")) << "failures come first";

  // The real report, when `--target report` has made one in this build.
  std::filesystem::path built = std::filesystem::path(VKX3D_BUILD_DIR) / "report";
  if (std::filesystem::exists(built / "index.html")) expectCompleteReport(built);
}

TEST(Conventions, SequencesFollowTheSameRules) {
  auto dir = tempDir();
  const std::string onda = q(std::string(VKX3D_SOURCE_DIR) + "/scenes/lighting_showcase.x3d");
  CommandResult jpgs = run("--offscreen --quiet --frames 2 --size 60x40 --shading all " + onda + " " +
                           q(dir / "f_%02d.jpg"));
  ASSERT_EQ(jpgs.exitCode, 0) << jpgs.output;
  for (const char* name : {"f_00.jpg", "f_01.jpg"}) {
    auto frame = image::readPng((dir / name).string());
    ASSERT_TRUE(frame) << name;
    EXPECT_EQ(frame->width, 180u);  // three panels
  }
  CommandResult piped = run("--offscreen --quiet --frames 2 --size 40x30 " + onda + " -", true);
  ASSERT_EQ(piped.exitCode, 0);
  const std::string signature = "\x89PNG\r\n\x1a\n";
  size_t second = piped.output.find(signature, 1);
  EXPECT_EQ(piped.output.rfind(signature, 0), 0u);
  EXPECT_NE(second, std::string::npos) << "two PNGs one after the other";
  EXPECT_EQ(run("--offscreen --frames 2 " + onda + " " + q(dir / "f_%02d.tga")).exitCode, 1);
}
