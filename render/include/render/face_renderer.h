// Draws a face with OpenGL 3.3 core. Needs a current GL context on the
// calling thread (offscreen_context.h, or the panel's window): all GL calls
// stay on that thread. update() uploads new vertex positions and recomputes
// the normals; draw() renders into the bound framebuffer.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "render/face_model.h"

namespace speechface::render {

struct FaceView {
  float yaw_deg = 0;        // orbit about the head's vertical axis
  float pitch_deg = 0;      // orbit up and down
  float distance_mm = 560;  // zoom
  int width = 1280;
  int height = 720;
  int x = 0, y = 0;  // where it goes in the framebuffer: pixels from the bottom left
  glm::vec3 target{0, -20, 0};
};

class FaceRenderer {
 public:
  // Compiles the shaders in `shader_dir` (face.vert, face.frag); throws with the GL log.
  FaceRenderer(const FaceModel& model, const std::filesystem::path& shader_dir);
  ~FaceRenderer();
  FaceRenderer(const FaceRenderer&) = delete;
  FaceRenderer& operator=(const FaceRenderer&) = delete;

  void update(const std::vector<glm::vec3>& positions);
  // Clears the view's rectangle (only) and draws the face into the bound framebuffer.
  void draw(const FaceView& view, const float background[3]);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Vertex normals (area-weighted) of a triangle mesh.
void compute_normals(const std::vector<glm::vec3>& positions,
                     const std::vector<unsigned>& triangles, std::vector<glm::vec3>& normals);

}  // namespace speechface::render
