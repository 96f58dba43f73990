// tinygltf as vkx3d builds it: every file that includes it must see the same settings, since
// they change what its classes hold. Images are not decoded by tinygltf (gltf_front_end.cpp
// hands their bytes to ImageTexture), so its stb_image parts are left out.
#pragma once
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>
