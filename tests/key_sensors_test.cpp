// KeySensor and StringSensor (ISO/IEC 19775-1, 21.4) driven through World::key, as the window
// drives them: what each key sends, Backspace and Enter, a disabled sensor, and the keys
// replayed when the world is stepped again from 0. No device needed.
#include <gtest/gtest.h>

#include "scene/world.h"
#include "test_support.h"

using namespace scene;

namespace {

const char* kKeys = R"(<X3D version='4.0'><Scene>
<KeySensor DEF='keys'/><StringSensor DEF='text'/><StringSensor DEF='strict' deletionAllowed='false'/>
<BooleanToggle DEF='flip'/><BooleanToggle DEF='typing'/>
<ROUTE fromNode='keys' fromField='isActive' toNode='flip' toField='set_boolean'/>
<ROUTE fromNode='text' fromField='isActive' toNode='typing' toField='set_boolean'/>
</Scene></X3D>)";

template <class T>
T& named(World& w, const std::string& name) {
  return static_cast<T&>(*w.scene().defs.at(name));
}

struct Typing {
  std::unique_ptr<World> world;
  double time = 0;
  Typing() {
    world = World::loadString(kKeys, "keys.x3d", WorldSettings{});
    EXPECT_TRUE(world->ok() && world->diagnostics().items.empty())
        << testing_support::allDiagnostics(world->diagnostics());
  }
  // A key down or up, then a step so that the runtime delivers it.
  void key(KeyInput k) {
    world->key(std::move(k));
    world->goTo(time += 0.05);
  }
  void type(const std::string& text) {
    key({.pressed = true, .text = text});
    key({.pressed = false, .text = text});
  }
};

}  // namespace

TEST(KeySensor, SendsEachKeyAndIsActiveWhileAnyIsDown) {
  Typing t;
  auto& keys = named<x3d::KeySensor>(*t.world, "keys");
  t.key({.pressed = true, .modifier = KeyInput::Modifier::Shift});
  EXPECT_TRUE(keys.isActive);
  EXPECT_TRUE(keys.shiftKey);
  t.key({.pressed = true, .text = "A"});
  EXPECT_EQ(keys.keyPress, "A");
  EXPECT_EQ(keys.keyRelease, "");
  t.key({.pressed = false, .text = "A"});
  EXPECT_EQ(keys.keyRelease, "A");
  EXPECT_TRUE(keys.isActive) << "Shift is still down";
  t.key({.pressed = false, .modifier = KeyInput::Modifier::Shift});
  EXPECT_FALSE(keys.shiftKey);
  EXPECT_FALSE(keys.isActive);
  t.key({.pressed = true, .actionKey = kPageDown});
  EXPECT_EQ(keys.actionKeyPress, 16);
  t.key({.pressed = false, .actionKey = kPageDown});
  EXPECT_EQ(keys.actionKeyRelease, 16);
  t.key({.pressed = true, .modifier = KeyInput::Modifier::Control});
  t.key({.pressed = true, .modifier = KeyInput::Modifier::Alt});
  EXPECT_TRUE(keys.controlKey);
  EXPECT_TRUE(keys.altKey);
}

TEST(KeySensor, ARoutedIsActiveCountsThePresses) {
  Typing t;
  auto& flip = named<x3d::BooleanToggle>(*t.world, "flip");
  EXPECT_FALSE(flip.toggle);
  t.type("x");  // TRUE then FALSE: a BooleanToggle flips on TRUE only
  EXPECT_TRUE(flip.toggle);
  t.type("y");
  EXPECT_FALSE(flip.toggle);
  // Back to 0.05 (after the first press) and forward: the keys are replayed.
  t.world->goTo(0.05);
  EXPECT_TRUE(flip.toggle);
  t.world->goTo(t.time);
  EXPECT_FALSE(flip.toggle);
}

TEST(StringSensor, CollectsTheCharactersUntilEnterWithBackspace) {
  Typing t;
  auto& text = named<x3d::StringSensor>(*t.world, "text");
  auto& strict = named<x3d::StringSensor>(*t.world, "strict");
  EXPECT_FALSE(text.isActive);
  t.type("h");
  EXPECT_TRUE(text.isActive);
  for (const char* c : {"e", "l", "x", "\b", "l", "\xC3\xB6", "\b", "o"}) t.type(c);
  EXPECT_EQ(text.enteredText, "hello") << "Backspace takes the last character, a two-byte one included";
  EXPECT_EQ(strict.enteredText, "helxl\xC3\xB6o") << "deletionAllowed FALSE ignores Backspace";
  EXPECT_TRUE(named<x3d::BooleanToggle>(*t.world, "typing").toggle) << "isActive TRUE was sent";
  t.type("\n");
  EXPECT_EQ(text.finalText, "hello");
  EXPECT_FALSE(text.isActive);
  t.type("w");
  EXPECT_EQ(text.enteredText, "w") << "a new string";
  EXPECT_EQ(text.finalText, "hello");
  text.enabled = false;
  t.type("z");
  EXPECT_EQ(text.enteredText, "w");
  EXPECT_EQ(strict.enteredText, "wz");
}

TEST(KeySensor, ASceneWithoutKeySensorsTakesNoKeys) {
  auto world = World::loadString("<X3D><Scene><Shape><Box/></Shape></Scene></X3D>", "box.x3d", WorldSettings{});
  EXPECT_FALSE(world->key({.pressed = true, .text = "h"})) << "the window keeps its shortcuts";
  Typing t;
  EXPECT_TRUE(t.world->key({.pressed = true, .text = "h"}));
}
