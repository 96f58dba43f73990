// Batch mode end to end (README "Batch mode"): both forms, stdin, relative paths, a bad scene
// in the middle, exit codes, --stats, and pictures identical to single-scene renders.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "image/png.h"
#include "test_support.h"

using namespace testing_support;
namespace fs = std::filesystem;

namespace {

CommandResult cli(const std::string& args, const std::string& prefix = "") {
  return runCommand(prefix + " " + std::string(VKX3D_BINARY) + " " + args + " 2>&1");
}

fs::path tempDir() { return testTempDir("vkx3d_batch_test"); }

std::string writeFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path.string();
}

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Three scenes that render differently: a lit box, a red sphere, a green cone.
std::string shapeScene(const std::string& shape, const std::string& colour) {
  return "<X3D><Scene><Shape><Appearance><Material diffuseColor='" + colour +
         "'/></Appearance><" + shape + "/></Shape></Scene></X3D>\n";
}

const std::string kBroken = "<X3D>\n<Scene>\n<Shape>\n  <Box/>\n</Scene>\n</X3D>\n";
const std::string kDevice = "--device llvmpipe ";

}  // namespace

TEST(Batch, PairsOnTheCommandLineMatchSingleRenders) {
  REQUIRE_DEVICE(device);
  fs::path dir = tempDir();
  std::string a = writeFile(dir / "a.x3d", shapeScene("Box", "0.8 0.8 0.8"));
  std::string b = writeFile(dir / "b.x3d", shapeScene("Sphere", "1 0 0"));
  CommandResult batch = cli("--offscreen --validation " + kDevice + "--size 64x48 " + a + " " +
                              (dir / "a.png").string() + " " + b + " " + (dir / "b.png").string());
  ASSERT_EQ(batch.exitCode, 0) << batch.output;
  for (const char* name : {"a", "b"}) {
    fs::path single = dir / (std::string(name) + "-single.png");
    CommandResult one = cli("--offscreen --quiet " + kDevice + "--size 64x48 " +
                              (dir / (std::string(name) + ".x3d")).string() + " " + single.string());
    ASSERT_EQ(one.exitCode, 0) << one.output;
    EXPECT_EQ(readBytes(dir / (std::string(name) + ".png")), readBytes(single))
        << name << ": a batch must render what a single run does";
  }
  EXPECT_NE(readBytes(dir / "a.png"), readBytes(dir / "b.png"));
}

TEST(Batch, ListPathsAreRelativeToTheListAndLinesSetOptions) {
  REQUIRE_DEVICE(device);
  fs::path dir = tempDir();
  writeFile(dir / "scenes" / "a.x3d", shapeScene("Box", "0.8 0.8 0.8"));
  writeFile(dir / "scenes" / "b c.x3d", shapeScene("Cone", "0 1 0"));
  fs::create_directories(dir / "scenes" / "out");
  std::string list = writeFile(dir / "scenes" / "list.txt",
                               "# scene output options\n"
                               "\n"
                               "a.x3d out/a.png --size 40x30\n"
                               "   \"b c.x3d\" out/bc.png -w 20 -h 10 --shading flat  # a comment\n"
                               "a.x3d " + (dir / "abs.png").string() + "\n");
  // Run from elsewhere: the paths must not depend on the working directory.
  CommandResult r = cli("--offscreen --quiet " + kDevice + "--batch " + list, "cd / &&");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  auto a = image::readPng((dir / "scenes" / "out" / "a.png").string());
  auto bc = image::readPng((dir / "scenes" / "out" / "bc.png").string());
  auto abs = image::readPng((dir / "abs.png").string());
  ASSERT_TRUE(a && bc && abs);
  EXPECT_EQ(a->width, 40u);
  EXPECT_EQ(a->height, 30u);
  EXPECT_EQ(bc->width, 20u);
  EXPECT_EQ(bc->height, 10u);
  EXPECT_EQ(abs->width, 800u) << "a line without options takes the command line's (default) size";
}

TEST(Batch, StdinPathsAreRelativeToTheWorkingDirectory) {
  REQUIRE_DEVICE(device);
  fs::path dir = tempDir();
  writeFile(dir / "a.x3d", shapeScene("Box", "0.8 0.8 0.8"));
  CommandResult r = cli("--offscreen --quiet " + kDevice + "--size 16x16 --batch -",
                          "cd " + dir.string() + " && printf 'a.x3d a.png\\na.x3d b.png --size 8x8\\n' |");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  auto a = image::readPng((dir / "a.png").string());
  auto b = image::readPng((dir / "b.png").string());
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->width, 16u);
  EXPECT_EQ(b->width, 8u);
}

TEST(Batch, ABadSceneIsReportedAndSkippedAndTheRestRender) {
  REQUIRE_DEVICE(device);
  fs::path dir = tempDir();
  std::string good = writeFile(dir / "good.x3d", shapeScene("Box", "0.8 0.8 0.8"));
  std::string broken = writeFile(dir / "broken.x3d", kBroken);
  std::string list = writeFile(dir / "list.txt", "good.x3d 1.png\nbroken.x3d 2.png\nmissing.x3d 3.png\ngood.x3d 4.png\n");
  CommandResult r = cli("--offscreen " + kDevice + "--size 32x24 --batch " + list);
  EXPECT_EQ(r.exitCode, 2) << "a scene error: " << r.output;
  EXPECT_NE(r.output.find(broken + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(": error: malformed XML"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find((dir / "missing.x3d").string() + ":0: error: cannot open file"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("vkx3d: batch: 2 of 4 scenes failed"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "1.png"));
  EXPECT_FALSE(fs::exists(dir / "2.png"));
  EXPECT_FALSE(fs::exists(dir / "3.png"));
  EXPECT_TRUE(fs::exists(dir / "4.png")) << "the scenes after a bad one still render";
  EXPECT_EQ(readBytes(dir / "1.png"), readBytes(dir / "4.png"));
}

TEST(Batch, BadListLinesNameTheLineAndTheRestRender) {
  REQUIRE_DEVICE(device);
  fs::path dir = tempDir();
  writeFile(dir / "good.x3d", shapeScene("Box", "0.8 0.8 0.8"));
  std::string list = writeFile(dir / "list.txt",
                               "good.x3d 1.png --size 8x8\n"
                               "good.x3d 2.png --bogus\n"
                               "good.x3d 3.png --device llvmpipe\n"
                               "good.x3d\n"
                               "good.x3d 5.png --size 0x3\n"
                               "\"good.x3d 6.png\n"
                               "good.x3d 7.png --size 8x8\n");
  CommandResult r = cli("--offscreen " + kDevice + "--batch " + list);
  EXPECT_EQ(r.exitCode, 1) << "the first failure is a usage error: " << r.output;
  EXPECT_NE(r.output.find(list + ":2: error: unknown option '--bogus'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(list + ":3: error: option '--device' applies to the whole batch"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(list + ":4: error: expected SCENE OUT [options]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(list + ":5: error: --size must be WxH"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(list + ":6: error: unterminated \" quote"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "1.png"));
  EXPECT_TRUE(fs::exists(dir / "7.png"));
  for (const char* n : {"2.png", "3.png", "5.png", "6.png"}) EXPECT_FALSE(fs::exists(dir / n)) << n;
}

TEST(Batch, UsageErrors) {
  CommandResult odd = cli("--offscreen a.x3d a.png b.x3d");
  EXPECT_EQ(odd.exitCode, 1);
  EXPECT_NE(odd.output.find("pairs of SCENE.x3d OUT.png, got 3 paths"), std::string::npos) << odd.output;
  EXPECT_EQ(cli("--batch list.txt").exitCode, 1) << "--batch needs --offscreen";
  EXPECT_EQ(cli("--offscreen --batch list.txt a.x3d a.png").exitCode, 1);
  CommandResult missing = cli("--offscreen --batch /nonexistent/list.txt");
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.output.find("cannot read the batch list '/nonexistent/list.txt'"), std::string::npos)
      << missing.output;
  EXPECT_EQ(cli("--offscreen a.x3d - b.x3d b.png").exitCode, 1) << "stdout cannot carry a batch";
}

TEST(Batch, AnUnwritableOutputExitsWith4AndTheRestRender) {
  REQUIRE_DEVICE(device);
  fs::path dir = tempDir();
  std::string good = writeFile(dir / "good.x3d", shapeScene("Box", "0.8 0.8 0.8"));
  CommandResult r = cli("--offscreen --quiet " + kDevice + "--size 8x8 " + good +
                          " /nonexistent-dir/x.png " + good + " " + (dir / "ok.png").string());
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_NE(r.output.find("cannot write '/nonexistent-dir/x.png'"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "ok.png"));
}

TEST(Batch, DeviceApplies) {
  fs::path dir = tempDir();
  std::string good = writeFile(dir / "good.x3d", shapeScene("Box", "0.8 0.8 0.8"));
  CommandResult none = cli("--offscreen --device no-such-gpu " + good + " " + (dir / "a.png").string() +
                             " " + good + " " + (dir / "b.png").string());
  EXPECT_EQ(none.exitCode, 3) << none.output;
  EXPECT_NE(none.output.find("no-such-gpu"), std::string::npos) << none.output;
  EXPECT_FALSE(fs::exists(dir / "a.png"));
}

// The documented format: one line per phase and scope, milliseconds, then the wall time.
TEST(Batch, StatsPrintEveryPhasePerSceneAndInTotal) {
  REQUIRE_DEVICE(device);
  fs::path dir = tempDir();
  std::string a = writeFile(dir / "a.x3d", shapeScene("Box", "0.8 0.8 0.8"));
  CommandResult r = cli("--offscreen --quiet --stats " + kDevice + "--size 16x16 " + a + " " +
                          (dir / "1.png").string() + " " + a + " " + (dir / "2.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::regex line("vkx3d: stats: ([a-z-]+) ([0-9]+\\.[0-9]{3}) ms (.+)");
  std::map<std::string, std::map<std::string, double>> byScope;
  std::istringstream lines(r.output);
  for (std::string l; std::getline(lines, l);) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(l, m, line)) << "not a stats line: " << l;
    byScope[m[3]][m[1]] = std::stod(m[2]);
  }
  ASSERT_EQ(byScope.size(), 2u) << r.output;  // the scene (twice, same path) and total
  for (const char* phase : {"parse", "flatten", "device", "pipelines", "upload", "first-frame",
                            "later-frames", "readback", "png", "gpu-shadow-maps",
                            "gpu-environment-filter", "gpu-cube-captures",
                            "gpu-main-pass"}) {
    EXPECT_TRUE(byScope[a].count(phase)) << phase;
    EXPECT_TRUE(byScope["total"].count(phase)) << phase;
  }
  EXPECT_GT(byScope["total"]["device"], 0.0);
  EXPECT_GT(byScope["total"]["first-frame"], 0.0);
  EXPECT_GT(byScope["total"]["wall"], byScope["total"]["first-frame"]);
  // Timestamps: the main pass takes time on the GPU (lavapipe has them; a queue without
  // them reports 0).
  if (device->timestampBits > 0) {
    EXPECT_GT(byScope["total"]["gpu-main-pass"], 0.0) << r.output;
  }

  CommandResult single = cli("--offscreen --quiet --stats " + kDevice + "--size 16x16 " + a + " " +
                               (dir / "3.png").string());
  ASSERT_EQ(single.exitCode, 0) << single.output;
  EXPECT_NE(single.output.find("vkx3d: stats: device "), std::string::npos) << single.output;
  EXPECT_NE(single.output.find("vkx3d: stats: wall "), std::string::npos) << single.output;
}

// `make bench`'s driver, cheaply: one vkx3d run of one case, and its three markdown tables (the
// times, vkx3d's --stats phases, the targets) parse.
TEST(Bench, QuickRunPrintsATable) {
  REQUIRE_DEVICE(device);
  CommandResult r = runCommand(std::string(VKX3D_PYTHON) + " '" VKX3D_SOURCE_DIR "/bench/bench.py' --quick --vkx3d '" +
                               VKX3D_BINARY + "' 2>&1");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  // Tables of rows of cells; a line that is not a row ends a table (a blank line, a caption).
  std::vector<std::vector<std::vector<std::string>>> tables(1);
  std::istringstream lines(r.output);
  for (std::string l; std::getline(lines, l);) {
    if (l.size() < 2 || l.front() != '|' || l.back() != '|') {
      if (!tables.back().empty()) tables.emplace_back();
      continue;
    }
    std::vector<std::string> cells;
    std::istringstream cellStream(l.substr(1, l.size() - 2));
    for (std::string c; std::getline(cellStream, c, '|');) cells.push_back(c);
    tables.back().push_back(cells);
  }
  if (tables.back().empty()) tables.pop_back();
  ASSERT_EQ(tables.size(), 3u) << r.output;
  const auto& rows = tables[0];
  ASSERT_EQ(rows.size(), 3u) << r.output;  // header, rule, mineiro
  EXPECT_EQ(rows[0].size(), 8u);
  EXPECT_NE(rows[2][0].find("mineiro"), std::string::npos);
  EXPECT_NE(rows[2][1].find("vkx3d"), std::string::npos);
  double wall = std::stod(rows[2][2]), cpu = std::stod(rows[2][3]), rss = std::stod(rows[2][4]);
  EXPECT_GT(wall, 0.0);
  EXPECT_GT(cpu, 0.0);
  EXPECT_GT(rss, 10.0) << "peak RSS in MB";
  // The phases: parse+flatten is the sum of its two columns (one run), and inside the wall time.
  const auto& phases = tables[1];
  ASSERT_EQ(phases.size(), 3u) << r.output;
  ASSERT_EQ(phases[0].size(), phases[2].size());
  auto column = [&](const std::string& name) {
    for (size_t i = 0; i < phases[0].size(); ++i)
      if (phases[0][i] == " " + name + " ") return std::stod(phases[2][i]);
    ADD_FAILURE() << "no column " << name << " in " << r.output;
    return 0.0;
  };
  EXPECT_NEAR(column("parse+flatten"), column("parse") + column("flatten"), 0.11);
  EXPECT_GT(column("device"), 0.0);
  EXPECT_GT(column("wall"), column("first-frame"));
  EXPECT_LT(column("wall"), wall * 1000.0) << "main's time is inside the process's";
  // The targets: issue 25's eleven, each measured or "not measured" (--quick runs no floor and
  // no other case), never met without a figure.
  const auto& targets = tables[2];
  ASSERT_EQ(targets.size(), 13u) << r.output;
  for (size_t i = 2; i < targets.size(); ++i) {
    ASSERT_EQ(targets[i].size(), 4u) << r.output;
    const bool measured = targets[i][1] != " not measured ";
    EXPECT_TRUE(measured ? targets[i][3] == " yes " || targets[i][3] == " no " : targets[i][3] == " — ")
        << r.output;
  }
  EXPECT_NE(targets[4][0].find("mineiro"), std::string::npos) << r.output;
  EXPECT_EQ(targets[4][1], " not measured ") << r.output;
}

TEST(Batch, AListWithNoScenesRendersNothingAndSucceeds) {
  fs::path dir = tempDir();
  std::string list = writeFile(dir / "list.txt", "# only a comment\n\n   \n");
  CommandResult r = cli("--offscreen --device no-such-gpu --batch " + list);
  EXPECT_EQ(r.exitCode, 0) << "no scene needs no device: " << r.output;
  EXPECT_NE(r.output.find("no scenes"), std::string::npos) << r.output;
}

// Issue 25: a batch killed half way leaves only whole pictures (each PNG is written by a
// rename), and the same batch again with --skip-existing renders only the rest.
TEST(Batch, AKilledBatchLeavesWholePicturesAndSkipExistingRendersTheRest) {
  REQUIRE_DEVICE(device);
  fs::path dir = tempDir();
  fs::remove_all(dir);  // no pictures of an earlier run
  writeFile(dir / "sphere.x3d", shapeScene("Sphere", "1 0.5 0"));
  const int kScenes = 200;  // at 640x480, about 2 s here: long enough to be stopped part way
  std::string lines;
  for (int i = 0; i < kScenes; ++i) lines += "sphere.x3d out" + std::to_string(i) + ".png\n";
  std::string list = writeFile(dir / "list.txt", lines);
  CommandResult single = cli("--offscreen --quiet " + kDevice + "--size 640x480 " + (dir / "sphere.x3d").string() +
                             " " + (dir / "single.png").string());
  ASSERT_EQ(single.exitCode, 0) << single.output;
  const std::string whole = readBytes(dir / "single.png");

  auto outputs = [&] {
    int n = 0;
    for (int i = 0; i < kScenes; ++i) n += fs::exists(dir / ("out" + std::to_string(i) + ".png"));
    return n;
  };
  // Started in the background and killed (SIGKILL: no clean-up) once a few pictures are there.
  const std::string batch = std::string(VKX3D_BINARY) + " --offscreen --quiet " + kDevice +
                            "--size 640x480 --batch " + list;
  CommandResult killed = runCommand("cd " + dir.string() + " && (" + batch + " & pid=$!; " +
                                    "for t in $(seq 3000); do [ $(ls out*.png 2>/dev/null | wc -l) -ge 5 ] && break; "
                                    "sleep 0.01; done; kill -9 $pid; wait $pid; echo status=$?) 2>&1");
  EXPECT_NE(killed.output.find("status=137"), std::string::npos) << "killed by SIGKILL: " << killed.output;
  const int before = outputs();
  ASSERT_GE(before, 5) << killed.output;
  ASSERT_LT(before, kScenes) << "the batch ended before it was killed; nothing was tested";
  for (int i = 0; i < kScenes; ++i) {
    fs::path out = dir / ("out" + std::to_string(i) + ".png");
    if (fs::exists(out)) {
      EXPECT_EQ(readBytes(out), whole) << out << " is not the whole picture";
    }
  }
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos)
        << entry.path() << ": the picture being written when the batch was killed left a file behind";

  // A picture already there is not written again: mark one to see it.
  std::ofstream(dir / "out0.png", std::ios::trunc) << "left alone";
  CommandResult rest = cli("--offscreen " + kDevice + "--size 640x480 --skip-existing --batch " + list);
  ASSERT_EQ(rest.exitCode, 0) << rest.output;
  EXPECT_NE(rest.output.find("vkx3d: batch: " + std::to_string(before) + " scene(s) skipped"), std::string::npos)
      << rest.output;
  EXPECT_NE(rest.output.find("vkx3d: batch: " + std::to_string(kScenes - before) + " scenes in"), std::string::npos)
      << rest.output;
  EXPECT_EQ(readBytes(dir / "out0.png"), "left alone");
  for (int i = 1; i < kScenes; ++i)
    EXPECT_EQ(readBytes(dir / ("out" + std::to_string(i) + ".png")), whole) << i;

  // Everything there: nothing renders, not even the device starts.
  CommandResult none = cli("--offscreen --device no-such-gpu --skip-existing --batch " + list);
  EXPECT_EQ(none.exitCode, 0) << none.output;
  EXPECT_NE(none.output.find(std::to_string(kScenes) + " scene(s) skipped"), std::string::npos) << none.output;
}

TEST(Batch, SkipExistingOnOneSceneAndItsUsage) {
  fs::path dir = tempDir();
  fs::remove_all(dir);
  std::string scene = writeFile(dir / "a.x3d", shapeScene("Box", "0.8 0.8 0.8"));
  writeFile(dir / "a.png", "already here");
  CommandResult one = cli("--offscreen --device no-such-gpu --skip-existing " + scene + " " + (dir / "a.png").string());
  EXPECT_EQ(one.exitCode, 0) << one.output;
  EXPECT_NE(one.output.find("exists, not rendered (--skip-existing)"), std::string::npos) << one.output;
  EXPECT_EQ(readBytes(dir / "a.png"), "already here");
  // An empty file is not a picture: it renders (and here fails, with no such device).
  writeFile(dir / "empty.png", "");
  EXPECT_EQ(cli("--offscreen --device no-such-gpu --skip-existing " + scene + " " + (dir / "empty.png").string())
                .exitCode, 3);
  // A pattern is complete when its last frame is there.
  writeFile(dir / "f_0002.png", "last frame");
  EXPECT_EQ(cli("--offscreen --device no-such-gpu --skip-existing --frames 3 " + scene + " " +
                (dir / "f_%04d.png").string()).exitCode, 0);
  EXPECT_EQ(cli("--offscreen --device no-such-gpu --skip-existing --frames 4 " + scene + " " +
                (dir / "f_%04d.png").string()).exitCode, 3)
      << "frame 3 is missing";
  CommandResult window = cli("--skip-existing " + scene);
  EXPECT_EQ(window.exitCode, 1) << window.output;
  EXPECT_NE(window.output.find("--skip-existing needs --offscreen"), std::string::npos) << window.output;
  CommandResult line = cli("--offscreen --batch " + writeFile(dir / "l.txt", "a.x3d b.png --skip-existing\n"));
  EXPECT_EQ(line.exitCode, 1) << "process-wide, not per line: " << line.output;
  EXPECT_NE(line.output.find("l.txt:1: error:"), std::string::npos) << line.output;
  EXPECT_NE(line.output.find("--skip-existing"), std::string::npos) << line.output;
}
