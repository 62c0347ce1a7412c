#include "gl_program.h"

#include <epoxy/gl.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace speechface::render {
namespace {

GLuint compile(GLenum type, const std::string& source, const std::string& name) {
  const GLuint s = glCreateShader(type);
  const char* src = source.c_str();
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw std::runtime_error(name + ": shader does not compile:\n" + log);
  }
  return s;
}

}  // namespace

std::string read_shader(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error(path.string() +
                             ": cannot read the shader (is SPEECHFACE_ASSETS right?)");
  }
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

unsigned link_program(const std::string& vertex, const std::string& fragment,
                      const std::string& name) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex, name + " (vertex)");
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fragment, name + " (fragment)");
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    glDeleteProgram(program);
    throw std::runtime_error(name + ": shaders do not link:\n" + log);
  }
  return program;
}

}  // namespace speechface::render
