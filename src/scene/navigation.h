// The window's navigation (X3D 23.4.4 NavigationInfo type): EXAMINE turns the camera about the
// centre of the scene, moves towards it and slides across the view; WALK and FLY turn it where
// it stands and move it forward at the NavigationInfo's speed; LOOKAT moves it to frame what
// is clicked. Pure camera math on scene::Camera, no window system, so it is tested without a
// display; the window maps mouse input onto it.
#pragma once
#include <algorithm>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "scene/drawlist.h"

namespace scene {

// The world-space box around every draw (each mesh's local box through its worldFromLocal).
Bounds worldBounds(const DrawList& drawList);
// The same around one draw.
Bounds drawBounds(const DrawList& drawList, size_t draw);

// What the examine camera turns about, and how far a step of the wheel goes.
struct ExamineTarget {
  glm::vec3 center{0.0f};
  float size = 1.0f;  // the diagonal of the scene's bounds (1 for an empty scene)
};
ExamineTarget examineTarget(const DrawList& drawList);

// Turns the camera about `target.center`: `yaw` radians about the view's up axis, then `pitch`
// about its right axis (positive yaw swings the camera to the right, so the scene appears to
// turn left; positive pitch swings it up). The camera keeps looking the way it looked relative
// to the centre, so a Viewpoint that does not aim at the centre still turns rigidly.
void examineRotate(Camera& camera, const ExamineTarget& target, float yaw, float pitch);

// Moves the camera along its view direction by a share of its distance to the centre: `steps`
// wheel clicks forward (negative: back). Each click covers 10% of the distance, and at least
// 1% of the scene's size so that the camera can pass through the centre.
void examineZoom(Camera& camera, const ExamineTarget& target, float steps);

// Slides the camera across the view so that a point at the centre's depth follows the cursor:
// `dx`, `dy` in pixels (y down, as window systems give it) on a viewport of `height` pixels
// whose vertical field of view is `verticalFov`. The centre of rotation stays where it is.
void examinePan(Camera& camera, const ExamineTarget& target, float dx, float dy,
                float verticalFov, float height);

// The first type of a NavigationInfo's list that vkx3d has ("ANY": EXAMINE); none: EXAMINE.
NavigationType navigationType(const std::vector<std::string>& types);

// WALK and FLY: the camera turns `turn` radians to the right about the up axis (WALK: the
// world's +Y, gravity's; FLY: the view's own), tilts `pitch` radians up about its right axis,
// then moves `forward` metres (negative: back) where it looks (WALK: level, along the ground).
// WALK keeps the head upright: the pitch stops short of straight up or down.
void walk(Camera& camera, bool fly, float turn, float pitch, float forward);
// The metres a left drag of one pixel moves at NavigationInfo `speed` (100 pixels: 5 speeds),
// and a wheel click (10 pixels' worth).
inline float walkMetresPerPixel(float speed) { return 0.05f * speed; }

// LOOKAT: the camera turns towards the middle of `box` (the world bounds of what was clicked)
// and moves along that line until the box's bounding sphere fills the vertical field of view;
// it keeps its up as near to before as it can.
void lookAt(Camera& camera, const Bounds& box, float verticalFov);

// The mouse drag in pixels that turns the camera by `radians` (a drag across the window
// height turns it by pi), for the window and for scripted rotations given in degrees.
inline float examineRadiansPerPixel(float height) { return 3.14159265f / std::max(height, 1.0f); }

}  // namespace scene
