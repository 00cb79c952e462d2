// The single translation unit that compiles tinygltf and the stb image codecs
// it uses (the system's stb headers; libtinygltf.so is deliberately not linked
// so that Draco support and the stb versions are under our control).

#define TINYGLTF_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION

#include "tinygltf_config.h"
