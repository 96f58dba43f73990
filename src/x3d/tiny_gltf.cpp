// tinygltf's implementation (Debian's libtinygltf-dev ships it as a header), compiled here
// rather than linked from Debian's libtinygltf.so so that the sanitizer builds and the fuzzer
// instrument the code that parses untrusted glTF too.
#define TINYGLTF_IMPLEMENTATION
#include "x3d/tiny_gltf.h"
