// Compiling and linking GLSL programs (GL thread only); errors carry the GL log.
#pragma once

#include <filesystem>
#include <string>

namespace speechface::render {

// The text of a shader file; throws naming it when it cannot be read.
std::string read_shader(const std::filesystem::path& path);

// A linked program from vertex and fragment sources; `name` labels errors.
unsigned link_program(const std::string& vertex, const std::string& fragment,
                      const std::string& name);

}  // namespace speechface::render
