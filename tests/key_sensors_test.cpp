// KeySensor and StringSensor (ISO/IEC 19775-1, 21.4) driven through World::key, as the window
// drives them: what each key sends, Backspace and Enter, a disabled sensor, and the keys
// replayed when the world is stepped again from 0. No device needed.
#include <gtest/gtest.h>

#include "scene/world.h"
#include "test_support.h"

using namespace scene;

namespace {

// One sensor of each kind: only one key device sensor is enabled at a time (21.2), so each
// test's scene has the ones it drives, last.
const char* kKeys = R"(<X3D version='4.0'><Scene>
<KeySensor DEF='keys'/><BooleanToggle DEF='flip'/>
<ROUTE fromNode='keys' fromField='isActive' toNode='flip' toField='set_boolean'/>
</Scene></X3D>)";
const char* kText = R"(<X3D version='4.0'><Scene>
<StringSensor DEF='text'/><BooleanToggle DEF='typing'/>
<ROUTE fromNode='text' fromField='isActive' toNode='typing' toField='set_boolean'/>
</Scene></X3D>)";
const char* kThree = R"(<X3D version='4.0'><Scene>
<KeySensor DEF='keys'/><StringSensor DEF='text'/><StringSensor DEF='strict' deletionAllowed='false'/>
<BooleanFilter DEF='not'/><BooleanToggle DEF='off'/>
<ROUTE fromNode='strict' fromField='enabled_changed' toNode='not' toField='set_boolean'/>
<ROUTE fromNode='not' fromField='inputNegate' toNode='off' toField='set_boolean'/>
</Scene></X3D>)";

using testing_support::named;

struct Typing {
  std::unique_ptr<World> world;
  double time = 0;
  explicit Typing(const char* scene = kKeys) {
    world = World::loadString(scene, "keys.x3d", WorldSettings{});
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
  Typing t(kText);
  auto& text = named<x3d::StringSensor>(*t.world, "text");
  EXPECT_FALSE(text.isActive);
  t.type("h");
  EXPECT_TRUE(text.isActive);
  for (const char* c : {"e", "l", "x", "\b", "l", "\xC3\xB6", "\b", "o"}) t.type(c);
  EXPECT_EQ(text.enteredText, "hello") << "Backspace takes the last character, a two-byte one included";
  EXPECT_TRUE(named<x3d::BooleanToggle>(*t.world, "typing").toggle) << "isActive TRUE was sent";
  t.type("\n");
  EXPECT_EQ(text.finalText, "hello");
  EXPECT_FALSE(text.isActive);
  t.type("w");
  EXPECT_EQ(text.enteredText, "w") << "a new string";
  EXPECT_EQ(text.finalText, "hello");
  text.enabled = false;
  t.type("z");
  EXPECT_EQ(text.enteredText, "w") << "a disabled sensor takes no keys";
}

// 21.2: enabling a key device sensor sends enabled FALSE to any other that is enabled. Of the
// file's three, the last is the one; one enabled later (as a ROUTE or script would) takes over
// at the next key; stepping back to 0 gives the file's state again.
TEST(StringSensor, OnlyOneKeyDeviceSensorIsEnabledAndOneEnabledLaterTakesOver) {
  Typing t(kThree);
  auto& keys = named<x3d::KeySensor>(*t.world, "keys");
  auto& text = named<x3d::StringSensor>(*t.world, "text");
  auto& strict = named<x3d::StringSensor>(*t.world, "strict");
  EXPECT_FALSE(keys.enabled);
  EXPECT_FALSE(text.enabled);
  EXPECT_TRUE(strict.enabled);
  for (const char* c : {"a", "x", "\b"}) t.type(c);
  EXPECT_EQ(strict.enteredText, "ax") << "deletionAllowed FALSE ignores Backspace";
  EXPECT_EQ(text.enteredText, "");
  EXPECT_EQ(keys.keyPress, "");
  text.enabled = true;
  t.type("b");
  EXPECT_EQ(text.enteredText, "b");
  EXPECT_FALSE(strict.enabled);
  EXPECT_FALSE(strict.isActive) << "the sensor that was typed into is no longer active";
  EXPECT_EQ(strict.enteredText, "ax");
  EXPECT_TRUE(named<x3d::BooleanToggle>(*t.world, "off").toggle) << "enabled_changed FALSE was sent";
  t.world->goTo(0.0);
  EXPECT_TRUE(strict.enabled);
  EXPECT_FALSE(text.enabled);
}

TEST(KeySensor, ASceneWithoutKeySensorsTakesNoKeys) {
  auto world = World::loadString("<X3D><Scene><Shape><Box/></Shape></Scene></X3D>", "box.x3d", WorldSettings{});
  EXPECT_FALSE(world->key({.pressed = true, .text = "h"})) << "the window keeps its shortcuts";
  Typing t;
  EXPECT_TRUE(t.world->key({.pressed = true, .text = "h"}));
}
