#pragma once
// The OpenGL 3.3 core API for freecut_render's sources (never a public header).
// No loader: Mesa's libGL (glvnd) exports every core entry point, so the
// prototypes from <GL/glcorearb.h> link directly against OpenGL::GL.

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
