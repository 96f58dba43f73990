// --root DIR (base::UrlResolver through scene::World): no file outside DIR is read for any kind
// of url a scene names (Inline, ExternProtoDeclare, ImageTexture, a FontStyle font file),
// whether it is named by an absolute path, a ../ escape or a symlink out of DIR; and the same
// urls are read when there is no root, so each refusal is the root's doing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "base/url_resolver.h"
#include "image/png.h"
#include "scene/world.h"
#include "test_support.h"

namespace fs = std::filesystem;

namespace {

const char* kDejaVu = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// jail/ holds the scenes; outside/ beside it the files they name; jail/link -> ../outside.
struct Layout {
  fs::path jail, outside;
};

const Layout& layout() {
  static const Layout made = [] {
    fs::path dir = testing_support::testTempDir("vkx3d_url_root_test");
    Layout l{dir / "jail", dir / "outside"};
    fs::remove_all(l.jail);
    fs::remove_all(l.outside);
    fs::create_directories(l.jail);
    fs::create_directories(l.outside);
    std::ofstream(l.outside / "box.x3d") << "<X3D><Scene><Shape><Box/></Shape></Scene></X3D>";
    std::ofstream(l.outside / "protos.x3d")
        << "<X3D><Scene><ProtoDeclare name='B'><ProtoBody><Shape><Box/></Shape></ProtoBody>"
           "</ProtoDeclare></Scene></X3D>";
    image::Image red{2, 2, std::vector<uint8_t>(2 * 2 * 3, 0)};
    for (size_t i = 0; i < red.rgb.size(); i += 3) red.rgb[i] = 255;
    EXPECT_TRUE(image::writePng((l.outside / "red.png").string(), red));
    std::error_code ec;
    fs::copy_file(kDejaVu, l.outside / "font.ttf", ec);
    fs::create_directory_symlink("../outside", l.jail / "link");
    return l;
  }();
  return made;
}

// The three ways out of the jail, for a file of outside/.
std::vector<std::string> escapes(const std::string& file) {
  return {(layout().outside / file).string(), "../outside/" + file, "link/" + file,
          "file://" + (layout().outside / file).string()};
}

std::string sceneXml(const std::string& body) { return "<X3D><Scene>" + body + "</Scene></X3D>"; }

struct Loaded {
  std::unique_ptr<scene::World> world;
  std::string messages;
};

Loaded load(const std::string& xml, bool rooted) {
  const std::string file = (layout().jail / "scene.x3d").string();
  std::ofstream(file) << xml;
  scene::WorldSettings settings;
  if (rooted) settings.urls = base::UrlResolver(layout().jail);
  Loaded out{scene::World::loadFile(file, settings), ""};
  for (const x3d::Diagnostic& d : out.world->diagnostics().items) out.messages += d.format() + "\n";
  return out;
}

}  // namespace

TEST(UrlRoot, InlineOutsideTheRootIsNotRead) {
  for (const std::string& url : escapes("box.x3d")) {
    const std::string xml = sceneXml("<Inline url='\"" + url + "\"'/>");
    Loaded free = load(xml, false);
    EXPECT_EQ(free.world->drawList().draws.size(), 1u) << url << "\n" << free.messages;
    Loaded jailed = load(xml, true);
    EXPECT_TRUE(jailed.world->ok());
    EXPECT_TRUE(jailed.world->drawList().draws.empty()) << url;
    EXPECT_NE(jailed.messages.find(url + " (outside --root " + layout().jail.string() + "; not read)"),
              std::string::npos)
        << jailed.messages;
  }
}

TEST(UrlRoot, ExternProtoOutsideTheRootIsNotRead) {
  for (const std::string& url : escapes("protos.x3d")) {
    const std::string xml =
        sceneXml("<ExternProtoDeclare name='B' url='\"" + url + "#B\"'/><ProtoInstance name='B'/>");
    Loaded free = load(xml, false);
    EXPECT_EQ(free.world->drawList().draws.size(), 1u) << url << "\n" << free.messages;
    Loaded jailed = load(xml, true);
    EXPECT_TRUE(jailed.world->drawList().draws.empty()) << url;
    EXPECT_NE(jailed.messages.find("url '" + url + "#B' is outside --root"), std::string::npos)
        << jailed.messages;
  }
}

TEST(UrlRoot, TextureOutsideTheRootIsNotRead) {
  for (const std::string& url : escapes("red.png")) {
    const std::string xml = sceneXml("<Shape><Appearance><ImageTexture url='\"" + url +
                                  "\"'/></Appearance><Box/></Shape>");
    Loaded free = load(xml, false);
    EXPECT_EQ(free.world->drawList().textures.size(), 1u) << url << "\n" << free.messages;
    Loaded jailed = load(xml, true);
    EXPECT_TRUE(jailed.world->drawList().textures.empty()) << url;
    EXPECT_EQ(jailed.world->drawList().draws.size(), 1u) << "the shape is drawn without it";
    EXPECT_NE(jailed.messages.find("'" + url + "': outside --root"), std::string::npos) << jailed.messages;
  }
}

TEST(UrlRoot, FontFileOutsideTheRootIsNotRead) {
  if (!fs::exists(kDejaVu)) GTEST_FAIL() << kDejaVu << " is missing (Debian: fonts-dejavu-core)";
  for (const std::string& file : {(layout().outside / "font.ttf").string(), std::string("../outside/font.ttf"),
                                  std::string("link/font.ttf")}) {
    const std::string xml = sceneXml("<Shape><Text string='\"A\"'><FontStyle family='\"" + file +
                                  "\"'/></Text></Shape>");
    Loaded free = load(xml, false);
    EXPECT_EQ(free.messages.find("font"), std::string::npos) << file << "\n" << free.messages;
    Loaded jailed = load(xml, true);
    EXPECT_NE(jailed.messages.find("FontStyle family '" + file + "': the font file"), std::string::npos)
        << jailed.messages;
    EXPECT_NE(jailed.messages.find("is outside --root"), std::string::npos) << jailed.messages;
  }
}

TEST(UrlRoot, FilesInsideTheRootAreRead) {
  fs::copy_file(layout().outside / "box.x3d", layout().jail / "inside.x3d", fs::copy_options::overwrite_existing);
  fs::create_directories(layout().jail / "sub");
  fs::copy_file(layout().outside / "red.png", layout().jail / "sub" / "red.png",
                fs::copy_options::overwrite_existing);
  Loaded jailed = load(sceneXml("<Inline url='\"inside.x3d\"'/><Inline url='\"sub/../inside.x3d\"'/>"
                             "<Shape><Appearance><ImageTexture url='\"sub/red.png\"'/></Appearance><Box/></Shape>"),
                       true);
  EXPECT_EQ(jailed.world->drawList().draws.size(), 3u) << jailed.messages;
  EXPECT_EQ(jailed.world->drawList().textures.size(), 1u) << jailed.messages;
  EXPECT_EQ(jailed.messages, "");
}

TEST(UrlResolver, ResolvesRelativeToTheNamingFileAndSkipsWebUrls) {
  base::UrlResolver free;
  EXPECT_EQ(free.resolve("http://example.org/a.png", "/s/scene.x3d").kind, base::ResolvedUrl::Kind::Web);
  EXPECT_EQ(free.resolve("data:image/png;base64,AAAA", "/s/scene.x3d").kind, base::ResolvedUrl::Kind::Web);
  EXPECT_EQ(free.resolve("urn:web3d:media:a.png", "/s/scene.x3d").kind, base::ResolvedUrl::Kind::Web);
  EXPECT_EQ(free.resolve("", "/s/scene.x3d").kind, base::ResolvedUrl::Kind::Empty);
  base::ResolvedUrl relative = free.resolve("textures/a.png", "/s/scene.x3d");
  EXPECT_TRUE(relative.ok());
  EXPECT_EQ(relative.path, "/s/textures/a.png");
  EXPECT_EQ(free.resolve("file:///s/a.png", "/t/scene.x3d").path, "/s/a.png");
  EXPECT_EQ(free.resolve("file:a.png", "/t/scene.x3d").path, "/t/a.png");
  // A one-letter scheme is a drive letter, read as a path.
  EXPECT_NE(free.resolve("C:/a.png", "/t/scene.x3d").kind, base::ResolvedUrl::Kind::Web);
}
