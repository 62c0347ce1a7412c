// The face to animate, from the command line's choice: the built-in head, or
// an external mesh with its feature points (a map file, or FLAME-style
// landmarks with the iBUG-68 map from assets/).
#pragma once

#include <string>

#include "render/face_model.h"

namespace speechface::app {

struct FaceChoice {
  std::string mesh;       // PLY/OBJ; empty: the built-in head
  std::string fdp_map;    // fdp,vertex | fdp,face,b0,b1,b2
  std::string landmarks;  // landmark face b0 b1 b2 (e.g. flame_static_embedding_68.txt)
  float scale = 1.0f;     // mesh units to mm (1000 for metres)
};

render::FaceModel load_face(const FaceChoice& choice);

}  // namespace speechface::app
