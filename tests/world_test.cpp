// scene::World: one loaded scene whose later flattens (frames, a viewer, a set field) keep the
// settings of the first.
#include <gtest/gtest.h>

#include "scene/world.h"

using namespace scene;

namespace {

// An LOD whose near level (a Sphere, hundreds of triangles) comes into range as its Transform
// moves towards the viewer: at t = 0 it is 30 away and shows a Box (12 triangles), from
// t = 0.87 on it is under 5 away and shows the Sphere.
const char* kApproaching = R"(<X3D><Scene>
<Transform DEF='Mover' translation='0 0 -20'>
  <LOD range='5'>
    <Shape><Appearance><Material/></Appearance><Sphere/></Shape>
    <Shape DEF='Far'><Appearance><Material DEF='Paint' diffuseColor='0 0 1'/></Appearance><Box/></Shape>
  </LOD>
</Transform>
<TimeSensor DEF='Clock' cycleInterval='1' loop='true'/>
<PositionInterpolator DEF='Path' key='0 1' keyValue='0 0 -20 0 0 9'/>
<ROUTE fromNode='Clock' fromField='fraction_changed' toNode='Path' toField='set_fraction'/>
<ROUTE fromNode='Path' fromField='value_changed' toNode='Mover' toField='set_translation'/>
</Scene></X3D>)";

size_t triangles(const DrawList& list) {
  size_t n = 0;
  for (const Draw& draw : list.draws) n += list.meshes[draw.mesh].primitiveCount();
  return n;
}

}  // namespace

TEST(World, LaterFramesKeepTheLimits) {
  auto world = World::loadString(kApproaching, "approaching.x3d", {.maxTriangles = 100});
  ASSERT_TRUE(world->ok());
  EXPECT_EQ(triangles(world->drawList()), 12u);
  EXPECT_FALSE(world->goTo(0.2).error) << "still far: the Box";
  WorldUpdate near = world->goTo(0.9);
  ASSERT_TRUE(near.error) << "the Sphere is past --max-triangles 100";
  EXPECT_NE(near.error->message.find("--max-triangles"), std::string::npos) << near.error->message;
  EXPECT_TRUE(world->drawList().draws.empty());

  // Without the limit the same frame draws the Sphere.
  auto unlimited = World::loadString(kApproaching, "approaching.x3d", {});
  WorldUpdate drawn = unlimited->goTo(0.9);
  EXPECT_FALSE(drawn.error);
  EXPECT_TRUE(drawn.changed);
  EXPECT_GT(triangles(unlimited->drawList()), 100u);
}

TEST(World, TheFirstFlattenIsAtTheSettingsTime) {
  auto world = World::loadString(kApproaching, "approaching.x3d", {.time = 0.9});
  ASSERT_TRUE(world->ok());
  EXPECT_GT(triangles(world->drawList()), 100u);
  auto limited = World::loadString(kApproaching, "approaching.x3d", {.maxTriangles = 100, .time = 0.9});
  EXPECT_FALSE(limited->ok());
}

TEST(World, AStillSceneDoesNotFlattenAgain) {
  auto world = World::loadString("<X3D><Scene><Shape><Box/></Shape></Scene></X3D>", "still.x3d", {});
  ASSERT_TRUE(world->ok());
  WorldUpdate update = world->goTo(5);
  EXPECT_FALSE(update.changed);
  EXPECT_FALSE(update.error);
}

TEST(World, SetFieldChangesTheNextDrawList) {
  auto world = World::loadString(kApproaching, "approaching.x3d", {});
  ASSERT_TRUE(world->ok());
  ASSERT_EQ(world->drawList().draws.size(), 1u);
  EXPECT_EQ(world->drawList().draws[0].material->diffuseColor, glm::vec3(0, 0, 1));
  WorldUpdate update = world->setField("Paint", "diffuseColor", "1 0.5 0");
  EXPECT_FALSE(update.error) << update.error->format();
  EXPECT_TRUE(update.changed);
  EXPECT_EQ(world->drawList().draws[0].material->diffuseColor, glm::vec3(1, 0.5f, 0));

  // Moving the LOD near brings the Sphere, whose mesh is new.
  update = world->setField("Mover", "translation", "0 0 8");
  EXPECT_FALSE(update.error);
  EXPECT_GT(triangles(world->drawList()), 100u);
  EXPECT_FALSE(update.rebuilt.empty());
}

TEST(World, SetFieldSaysWhatIsWrongAndChangesNothing) {
  auto world = World::loadString(kApproaching, "approaching.x3d", {});
  ASSERT_TRUE(world->ok());
  WorldUpdate unknown = world->setField("Nobody", "diffuseColor", "1 0 0");
  ASSERT_TRUE(unknown.error);
  EXPECT_NE(unknown.error->message.find("no node is named 'Nobody'"), std::string::npos);
  WorldUpdate noField = world->setField("Paint", "radius", "1");
  ASSERT_TRUE(noField.error);
  EXPECT_NE(noField.error->message.find("no field 'radius'"), std::string::npos) << noField.error->message;
  WorldUpdate bad = world->setField("Paint", "diffuseColor", "red");
  ASSERT_TRUE(bad.error);
  EXPECT_FALSE(bad.changed);
  EXPECT_EQ(world->drawList().draws[0].material->diffuseColor, glm::vec3(0, 0, 1));
}

TEST(World, AFileThatDoesNotParseIsNotOk) {
  auto world = World::loadString("<X3D><Scene><Shape>", "broken.x3d", {});
  EXPECT_FALSE(world->ok());
  EXPECT_TRUE(world->diagnostics().hasErrors());
  EXPECT_TRUE(world->drawList().draws.empty());
  EXPECT_FALSE(world->goTo(1).changed);
}

// The event runtime's step comes from the settings, and one outside 0.0001..1 s is an error.
TEST(World, TheStepComesFromTheSettings) {
  const char* latch = VKX3D_SOURCE_DIR "/scenes/event_latch.x3d";
  auto fine = World::loadFile(latch, {.time = 2.5});
  auto coarse = World::loadFile(latch, {.time = 2.5, .step = 1.0});
  ASSERT_TRUE(fine->ok() && coarse->ok());
  auto x = [](const World& w) { return std::get<glm::vec3>(w.getField("slider", "translation").value).x; };
  EXPECT_NEAR(x(*fine), 1.0f, 1e-4f);    // the clock stopped at 1.5 was seen at 1.5
  EXPECT_NEAR(x(*coarse), 0.0f, 1e-4f);  // and with 1 s steps at 2
  auto zero = World::loadFile(latch, {.step = 0.0});
  EXPECT_FALSE(zero->ok());
  ASSERT_FALSE(zero->diagnostics().items.empty());
  EXPECT_NE(zero->diagnostics().items[0].message.find("the event step must be from 0.0001 to 1 seconds"),
            std::string::npos);
}
