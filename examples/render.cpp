// Renders SCENE at TIME seconds into OUT.png with the installed libvkx3d, and prints what
// vkx3d said about the scene. Build: examples/CMakeLists.txt, or
//   g++ render.cpp $(pkg-config --cflags --libs vkx3d) -o render
#include <vkx3d/vkx3d.h>

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: render SCENE.x3d TIME OUT.png\n";
    return 1;
  }
  auto world = vkx3d::World::loadFile(argv[1], {.time = std::atof(argv[2])});
  for (const vkx3d::Diagnostic& d : world->diagnostics()) std::cout << d.format() << "\n";
  if (!world->ok()) return 2;
  try {
    vkx3d::Renderer renderer;
    vkx3d::Image image = renderer.render(*world, {.width = 320, .height = 240});
    if (!vkx3d::writePng(argv[3], image)) {
      std::cerr << "cannot write " << argv[3] << "\n";
      return 4;
    }
    std::cout << "rendered " << argv[1] << " at t = " << argv[2] << " s on " << renderer.deviceName()
              << " (libvkx3d " << vkx3d::version() << ")\n";
  } catch (const vkx3d::Error& e) {
    std::cerr << "vkx3d: " << e.what() << "\n";
    return 3;
  }
}
