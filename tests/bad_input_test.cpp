// The hostile-input corpus (tests/bad/cases.txt): every input runs through the vkx3d binary,
// as a user would run it, and must end with its expected exit code and message within 10 s
// (30 s in the AddressSanitizer build, which runs the largest valid cases 4-5x slower),
// leaving no image behind when it fails. The large cases are generated here, not committed.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <zlib.h>

extern char** environ;

namespace {

namespace fs = std::filesystem;
const fs::path kBad = fs::path(VKX3D_SOURCE_DIR) / "tests" / "bad";
// A guard against hangs and runaway work, not a benchmark.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kTimeoutSeconds = 30.0;
#else
constexpr double kTimeoutSeconds = 10.0;
#endif

struct Case {
  std::string input;    // a file in tests/bad, "gen:NAME" (generated), or "missing:NAME"
  int exitCode = 0;
  std::string message;  // a substring of stderr ("" checks nothing)
  // Extra options; "OUT=path" replaces the output path, "ENV:NAME=value" sets a variable,
  // and a leading {bad} stands for the tests/bad folder.
  std::vector<std::string> args;
  int line = 0;
};

// gtest prints a failing parameter with this instead of its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << "cases.txt:" << c.line << " " << c.input; }

std::string trim(std::string s) {
  s.erase(0, s.find_first_not_of(" \t"));
  s.erase(s.find_last_not_of(" \t\r") + 1);
  return s;
}

// cases.txt: "input | exit code | message substring | options", '#' starts a comment line.
std::vector<Case> readCases() {
  std::ifstream in(kBad / "cases.txt");
  std::vector<Case> cases;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    if (trim(text).empty() || trim(text)[0] == '#') continue;
    std::vector<std::string> columns;
    std::stringstream row(text);
    for (std::string column; std::getline(row, column, '|');) columns.push_back(trim(column));
    Case c{.input = columns.at(0), .exitCode = std::stoi(columns.at(1)), .line = line};
    if (columns.size() > 2) c.message = columns[2];
    if (columns.size() > 3) {
      std::stringstream words(columns[3]);
      for (std::string w; words >> w;) c.args.push_back(w);
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

const char* kHead = "<?xml version=\"1.0\"?>\n<X3D><Scene>\n";
const char* kTail = "</Scene></X3D>\n";

// Writes the large input `wanted` into `dir` (ctest runs each case in its own process, so
// each makes only its own).
// `parts` gzip-compressed (RFC 1952), each part repeated `times[i]` times, streamed so that a
// bomb of a GiB of spaces is never in memory.
std::string gzipped(const std::vector<std::pair<std::string, size_t>>& parts) {
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 9, Z_DEFAULT_STRATEGY), Z_OK);
  std::string out;
  char chunk[1 << 16];
  auto pump = [&](const std::string& data, int flush) {
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
    z.avail_in = uInt(data.size());
    do {
      z.next_out = reinterpret_cast<Bytef*>(chunk);
      z.avail_out = sizeof chunk;
      deflate(&z, flush);
      out.append(chunk, sizeof chunk - z.avail_out);
    } while (z.avail_out == 0);
  };
  for (const auto& [text, times] : parts)
    for (size_t i = 0; i < times; ++i) pump(text, Z_NO_FLUSH);
  pump("", Z_FINISH);
  deflateEnd(&z);
  return out;
}

void generate(const fs::path& dir, const std::string& wanted) {
  auto write = [&](const std::string& name, const std::string& text) {
    if (name == wanted) std::ofstream(dir / name) << text;
  };
  auto want = [&](std::string_view prefix) { return wanted.starts_with(prefix); };
  if (want("gzip_")) {  // gzip is found by its bytes, whatever the name; inflated within limits
    const std::string scene = std::string(kHead) + "<Shape><Box/></Shape>\n" + kTail;
    const std::string packed = gzipped({{scene, 1}});
    write("gzip_scene.x3d", packed);
    write("gzip_truncated.x3dz", packed.substr(0, packed.size() / 2));
    std::string corrupt = packed;
    corrupt[corrupt.size() / 2] ^= 0x55;
    write("gzip_corrupt.x3d.gz", corrupt);
    write("gzip_classic.x3dvz", gzipped({{"#X3D V3.3 utf8\nShape { geometry Box {} }\n", 1}}));
    const std::string classic = gzipped({{"#X3D V3.3 utf8\nTransform { children [ Shape { geometry Box {} } ] }\n", 1}});
    write("gzip_classic_truncated.x3dvz", classic.substr(0, classic.size() / 2));
    // Two members, the scene split between them, as `cat a.gz b.gz` makes.
    write("gzip_two_members.x3d", gzipped({{scene.substr(0, 20), 1}}) + gzipped({{scene.substr(20), 1}}));
    // 1 GiB and 1 MiB of spaces inside the scene, past the 1 GiB a file may be: one member of
    // 1 MiB compressed once and repeated (concatenated members are one gzip file), ~1 MB.
    if (wanted == "gzip_bomb.x3d") {
      std::string bomb = gzipped({{kHead, 1}});
      const std::string mebibyte = gzipped({{std::string(size_t(1) << 20, ' '), 1}});
      for (int i = 0; i < 1025; ++i) bomb += mebibyte;
      write("gzip_bomb.x3d", bomb + gzipped({{kTail, 1}}));
    }
  }
  if (want("use_chain_20k")) {  // 20k groups, each USEing the previous one: XML 3 deep, graph 20k.
    std::string s = kHead;
    s += "<Group DEF='g0'><Shape><Box/></Shape></Group>\n";
    for (int i = 1; i < 20000; ++i)
      s += "<Group DEF='g" + std::to_string(i) + "'><Group USE='g" + std::to_string(i - 1) +
           "'/></Group>\n";
    write("use_chain_20k.x3d", s + kTail);
  }
  if (want("use_chain_500")) {  // A shorter chain that stays within the depth limit and renders.
    std::string s = kHead;
    s += "<Group DEF='g0'><Shape><Box/></Shape></Group>\n";
    for (int i = 1; i < 500; ++i)
      s += "<Group DEF='g" + std::to_string(i) + "'><Group USE='g" + std::to_string(i - 1) +
           "'/></Group>\n";
    write("use_chain_500.x3d", s + kTail);
  }
  if (want("use_fanout")) {  // 30 levels of two USEs: 2^30 boxes from 4 KB.
    std::string s = kHead;
    s += "<Group DEF='l0'><Shape><Box/></Shape></Group>\n";
    for (int i = 1; i <= 30; ++i) {
      std::string prev = "l" + std::to_string(i - 1);
      s += "<Group DEF='l" + std::to_string(i) + "'><Group USE='" + prev + "'/><Group USE='" +
           prev + "'/></Group>\n";
    }
    write("use_fanout_2pow30.x3d", s + kTail);
  }
  if (want("nesting")) {  // 100k nested elements, and 90 (legal, under the XML reader's limit of 100).
    auto nested = [](int depth) {
      std::string s = kHead;
      for (int i = 0; i < depth; ++i) s += "<Group>";
      s += "<Shape><Box/></Shape>";
      for (int i = 0; i < depth; ++i) s += "</Group>";
      return s + kTail;
    };
    write("nesting_100k.x3d", nested(100000));
    write("nesting_90.x3d", nested(90));
    write("nesting_150.x3d", nested(150));
  }
  if (want("classic_nesting")) {  // the classic front end's own limit: 250 levels
    auto nested = [](int depth) {
      std::string s = "#X3D V3.3 utf8\n";
      for (int i = 0; i < depth; ++i) s += "Group { children ";
      s += "Shape { geometry Box {} }";
      for (int i = 0; i < depth; ++i) s += "}";
      return s + "\n";
    };
    write("classic_nesting_100k.x3dv", nested(100000));
    write("classic_nesting_240.x3dv", nested(240));
  }
  if (want("json_nesting")) {  // nlohmann parses it; the JSON front end stops at 250 levels
    std::string s = "{\"X3D\": {\"Scene\": {\"-children\": [";
    for (int i = 0; i < 100000; ++i) s += "{\"Group\": {\"-children\": [";
    for (int i = 0; i < 100000; ++i) s += "]}}";
    write("json_nesting_100k.x3dj", s + "]}}}\n");
  }
  if (want("gltf_scenes")) {  // 20,000 scenes that all hold one tree of 50,000 nodes
    std::string s = R"({"asset": {"version": "2.0"}, "scenes": [)";
    for (int i = 0; i < 20000; ++i) s += std::string(i ? "," : "") + R"({"nodes": [0]})";
    s += R"(], "nodes": [{"children": [)";
    for (int i = 1; i < 50000; ++i) s += std::string(i > 1 ? "," : "") + std::to_string(i);
    s += "]}";
    for (int i = 1; i < 50000; ++i) s += ",{}";
    write("gltf_scenes_20k.gltf", s + "]}\n");
  }
  if (want("concave") || want("self_intersecting")) {
    // One concave face of 50k points (a star) and a self-intersecting one of 5000: ear
    // clipping is quadratic, and worse without ears.
    std::ostringstream star, random, index;
    uint32_t seed = 12345;
    auto next = [&] { return (seed = seed * 1664525u + 1013904223u) / 4294967296.0; };
    for (int i = 0; i < 50000; ++i) {
      double a = 2 * 3.14159265358979 * i / 50000, r = i % 2 ? 0.5 : 1.0;
      star << r * std::cos(a) << ' ' << r * std::sin(a) << " 0 ";
      index << i << ' ';
      if (i < 5000) random << next() << ' ' << next() << " 0 ";
    }
    std::string all = index.str(), first = all.substr(0, all.find(" 5000 "));
    auto face = [](const std::string& idx, const std::string& pts) {
      return std::string(kHead) + "<Shape><IndexedFaceSet convex='false' coordIndex='" + idx +
             "'><Coordinate point='" + pts + "'/></IndexedFaceSet></Shape>\n" + kTail;
    };
    write("concave_star_50k.x3d", face(all, star.str()));
    write("self_intersecting_5000.x3d", face(first, random.str()));
  }
  // Extrusion: spine times crossSection points. 2000 x 2000 (4M points, 8M triangles from
  // 60 KB) is refused; 1000 x 1000, the most that is built, must still be quick.
  for (int n : {2000, 1000}) {
    std::string name = "extrusion_" + std::to_string(n) + "x" + std::to_string(n);
    if (!want(name)) continue;
    std::ostringstream spine, section;
    for (int i = 0; i < n; ++i) {
      double a = 2 * 3.14159265358979 * i / n;
      spine << "0 " << i * 0.01 << " 0 ";
      section << std::cos(a) << ' ' << -std::sin(a) << ' ';
    }
    write(name + ".x3d", std::string(kHead) + "<Shape><Appearance><Material/></Appearance>" +
                             "<Extrusion creaseAngle='1' spine='" + spine.str() +
                             "' crossSection='" + section.str() + "'/></Shape>\n" + kTail);
  }
  // The largest ElevationGrid that is built (1025 x 1025 points, all heights missing), generated
  // rather than kept in tests/bad, which also seeds the fuzzer: a valid scene this big is a
  // load test there, slower than its 10 s per input under ASan and -O1.
  write("elevation_grid_largest.x3d",
        std::string(kHead) + "<Shape><Appearance><Material/></Appearance><ElevationGrid "
                             "xDimension='1025' zDimension='1025' creaseAngle='1'/></Shape>\n" +
            kTail);
  if (want("text_1m_chars")) {  // one Text string of a million glyphs with holes
    std::string line(1000000, 'B');
    write("text_1m_chars.x3d", std::string(kHead) + "<Shape><Text string='\"" + line +
                                   "\"'/></Shape>\n" + kTail);
  }
  // 200k triangles around one shared point, smoothed: flat (a disc) and a cone, whose faces
  // all have different normals.
  for (bool cone : {false, true}) {
    if (!want(cone ? "fan_200k_cone" : "fan_200k_disc")) continue;
    const int n = 200000;
    std::ostringstream points, index;
    points << "0 0 " << (cone ? 1 : 0);
    for (int i = 0; i < n; ++i) {
      double a = 2 * 3.14159265358979 * i / n;
      points << ' ' << std::cos(a) << ' ' << std::sin(a) << " 0";
      index << "0 " << 1 + i << ' ' << 1 + (i + 1) % n << " -1 ";
    }
    write(cone ? "fan_200k_cone.x3d" : "fan_200k_disc.x3d",
          std::string(kHead) + "<Shape><Appearance><Material/></Appearance>" +
              "<IndexedFaceSet creaseAngle='3.14' coordIndex='" + index.str() +
              "'><Coordinate point='" + points.str() + "'/></IndexedFaceSet></Shape>\n" + kTail);
  }
}

struct Outcome {
  int exitCode = -1;
  bool timedOut = false;
  std::string err;
  double seconds = 0;
  long maxRssKb = 0;
};

Outcome runVkx3d(const std::vector<std::string>& args, const std::vector<std::string>& env,
                 const fs::path& errFile) {
  std::vector<std::string> envStrings(env);
  for (char** e = environ; *e; ++e) envStrings.push_back(*e);  // the first of a name wins
  std::vector<char*> envp;
  for (std::string& e : envStrings) envp.push_back(e.data());
  envp.push_back(nullptr);
  std::vector<char*> argv;
  std::vector<std::string> all = {VKX3D_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  Outcome run;
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return run;
  int status = 0;
  rusage usage{};
  for (;;) {
    pid_t done = wait4(pid, &status, WNOHANG, &usage);
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (done == pid) break;
    if (run.seconds > kTimeoutSeconds && !run.timedOut) {
      run.timedOut = true;
      kill(pid, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.maxRssKb = usage.ru_maxrss;
  std::ifstream in(errFile);
  run.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return run;
}

class BadInput : public ::testing::TestWithParam<Case> {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("vkx3d_bad_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;
};
fs::path BadInput::dir_;

TEST_P(BadInput, ExitsWithItsCodeAndMessage) {
  const Case& c = GetParam();
  fs::path input;
  if (c.input.rfind("gen:", 0) == 0) {
    input = dir_ / c.input.substr(4);
    if (!fs::exists(input)) generate(dir_, c.input.substr(4));
  }
  else if (c.input.rfind("missing:", 0) == 0) input = dir_ / c.input.substr(8);
  else input = kBad / c.input;
  const std::string name = input.stem().string() + "_" + std::to_string(c.line);
  fs::path out = dir_ / (name + ".png");
  std::vector<std::string> args = {"--offscreen", "--width", "64", "--height", "48"};
  std::vector<std::string> env;
  for (const std::string& a : c.args) {
    if (a.rfind("OUT=", 0) == 0) out = a.substr(4);
    else if (a.rfind("ENV:", 0) == 0) env.push_back(a.substr(4));
    else if (a.rfind("{bad}", 0) == 0) args.push_back(kBad.string() + a.substr(5));
    else args.push_back(a);
  }
  args.push_back(input.string());
  args.push_back(out.string());
  Outcome run = runVkx3d(args, env, dir_ / (name + ".err"));
  std::printf("[ case ] %-28s exit %d  %.2f s  %ld MB peak\n", c.input.c_str(), run.exitCode,
              run.seconds, run.maxRssKb / 1024);
  SCOPED_TRACE("cases.txt:" + std::to_string(c.line) + " " + c.input + "\nstderr:\n" +
               run.err.substr(0, 4000));
  ASSERT_FALSE(run.timedOut) << "over " << kTimeoutSeconds << " s";
  EXPECT_EQ(run.exitCode, c.exitCode);
  if (!c.message.empty()) {
    EXPECT_NE(run.err.find(c.message), std::string::npos) << c.message;
  }
  // Never a crash report, never an abort.
  EXPECT_EQ(run.err.find("internal error"), std::string::npos);
  if (c.exitCode == 0) {
    EXPECT_TRUE(fs::exists(out));
  } else {
    EXPECT_FALSE(fs::exists(out)) << "a failed run left " << out;
  }
  // The atomic write leaves no temporary file, whatever happened.
  if (fs::exists(out.parent_path())) {
    for (const auto& entry : fs::directory_iterator(out.parent_path()))
      EXPECT_EQ(entry.path().string().find(".png.tmp"), std::string::npos) << entry.path();
  }
  fs::remove(out);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(readCases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           std::string n = "line" + std::to_string(info.param.line) + "_";
                           for (char ch : info.param.input)
                             n += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                           return n;
                         });

TEST(BadInputCorpus, HasAtLeastFortyCases) { EXPECT_GE(readCases().size(), 40u); }

}  // namespace
