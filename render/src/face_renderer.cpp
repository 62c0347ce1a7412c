#include "render/face_renderer.h"

#include <epoxy/gl.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl_program.h"

namespace speechface::render {

void compute_normals(const std::vector<glm::vec3>& p, const std::vector<unsigned>& t,
                     std::vector<glm::vec3>& n) {
  n.assign(p.size(), glm::vec3(0));
  for (size_t i = 0; i + 2 < t.size(); i += 3) {
    const glm::vec3 f = glm::cross(p[t[i + 1]] - p[t[i]], p[t[i + 2]] - p[t[i]]);
    n[t[i]] += f;
    n[t[i + 1]] += f;
    n[t[i + 2]] += f;
  }
  for (auto& v : n) {
    const float l = glm::length(v);
    v = l > 0 ? v / l : glm::vec3(0, 0, 1);
  }
}

struct FaceRenderer::Impl {
  FaceModel model;
  GLuint program = 0, vao = 0, vbo_pos = 0, vbo_normal = 0, vbo_colour = 0, vbo_material = 0,
         ebo = 0;
  std::vector<glm::vec3> normals;
  glm::vec3 eye_centre[2];
};

FaceRenderer::FaceRenderer(const FaceModel& model, const std::filesystem::path& shader_dir)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.model = model;
  s.program =
      link_program(read_shader(shader_dir / "face.vert"), read_shader(shader_dir / "face.frag"),
                   (shader_dir / "face.{vert,frag}").string());
  glGenVertexArrays(1, &s.vao);
  glBindVertexArray(s.vao);
  auto buffer = [&](GLuint& b, GLuint location, int size, const void* data, size_t bytes,
                    GLenum usage) {
    glGenBuffers(1, &b);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, usage);
    glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(location);
  };
  compute_normals(model.positions, model.triangles, s.normals);
  std::vector<float> materials;
  for (Material m : model.materials) materials.push_back(static_cast<float>(m));
  const size_t vbytes = model.positions.size() * sizeof(glm::vec3);
  buffer(s.vbo_pos, 0, 3, model.positions.data(), vbytes, GL_DYNAMIC_DRAW);
  buffer(s.vbo_normal, 1, 3, s.normals.data(), vbytes, GL_DYNAMIC_DRAW);
  buffer(s.vbo_colour, 2, 3, model.colours.data(), vbytes, GL_STATIC_DRAW);
  buffer(s.vbo_material, 3, 1, materials.data(), materials.size() * sizeof(float), GL_STATIC_DRAW);
  glGenBuffers(1, &s.ebo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(model.triangles.size() * sizeof(unsigned)),
               model.triangles.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  for (int e = 0; e < 2; ++e) {
    const auto it = model.fdp.find(e == 0 ? "3.5" : "3.6");
    s.eye_centre[e] = it != model.fdp.end() ? it->second - glm::vec3(0, 0, 12) : glm::vec3(0);
  }
}

FaceRenderer::~FaceRenderer() {
  Impl& s = *impl_;
  glDeleteBuffers(1, &s.vbo_pos);
  glDeleteBuffers(1, &s.vbo_normal);
  glDeleteBuffers(1, &s.vbo_colour);
  glDeleteBuffers(1, &s.vbo_material);
  glDeleteBuffers(1, &s.ebo);
  glDeleteVertexArrays(1, &s.vao);
  glDeleteProgram(s.program);
}

void FaceRenderer::update(const std::vector<glm::vec3>& positions) {
  Impl& s = *impl_;
  compute_normals(positions, s.model.triangles, s.normals);
  const auto bytes = static_cast<GLsizeiptr>(positions.size() * sizeof(glm::vec3));
  glBindBuffer(GL_ARRAY_BUFFER, s.vbo_pos);
  glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, positions.data());
  glBindBuffer(GL_ARRAY_BUFFER, s.vbo_normal);
  glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, s.normals.data());
}

void FaceRenderer::draw(const FaceView& v, const float background[3]) {
  Impl& s = *impl_;
  glViewport(v.x, v.y, v.width, v.height);
  glScissor(v.x, v.y, v.width, v.height);  // the clear stays inside the view
  glEnable(GL_SCISSOR_TEST);
  glClearColor(background[0], background[1], background[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);  // closed meshes; the mouth cavity faces inward
  const float yaw = glm::radians(v.yaw_deg), pitch = glm::radians(v.pitch_deg);
  const glm::vec3 eye =
      v.target + v.distance_mm * glm::vec3(std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                                           std::cos(yaw) * std::cos(pitch));
  const glm::mat4 proj =
      glm::perspective(glm::radians(30.0f),
                       static_cast<float>(v.width) / static_cast<float>(v.height), 20.0f, 4000.0f);
  const glm::mat4 view = glm::lookAt(eye, v.target, glm::vec3(0, 1, 0));
  const glm::mat4 vp = proj * view, model(1.0f);
  glUseProgram(s.program);
  glUniformMatrix4fv(glGetUniformLocation(s.program, "view_projection"), 1, GL_FALSE,
                     glm::value_ptr(vp));
  glUniformMatrix4fv(glGetUniformLocation(s.program, "model"), 1, GL_FALSE, glm::value_ptr(model));
  glUniform3fv(glGetUniformLocation(s.program, "eye_position"), 1, glm::value_ptr(eye));
  glUniform3fv(glGetUniformLocation(s.program, "eye_centre"), 2, glm::value_ptr(s.eye_centre[0]));
  const glm::vec3 forward[2] = {glm::vec3(0.05f, 0, 1), glm::vec3(-0.05f, 0, 1)};
  const glm::vec3 fwd[2] = {glm::normalize(forward[0]), glm::normalize(forward[1])};
  glUniform3fv(glGetUniformLocation(s.program, "eye_forward"), 2, glm::value_ptr(fwd[0]));
  glBindVertexArray(s.vao);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(s.model.triangles.size()), GL_UNSIGNED_INT,
                 nullptr);
  glBindVertexArray(0);
}

}  // namespace speechface::render
