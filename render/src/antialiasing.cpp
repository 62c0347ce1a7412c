#include "render/antialiasing.h"

#include <epoxy/gl.h>

#include <cstring>

namespace speechface::render {

bool software_renderer() {
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (!r) return false;
  return std::strstr(r, "llvmpipe") || std::strstr(r, "softpipe") || std::strstr(r, "swrast") ||
         std::strstr(r, "Software Rasterizer");
}

}  // namespace speechface::render
