#include "face_setup.h"

#include <stdexcept>

#include "assets.h"

namespace speechface::app {

render::FaceModel load_face(const FaceChoice& c) {
  if (c.mesh.empty()) return render::make_default_face();
  if (!c.landmarks.empty()) {
    return render::load_face_mesh_with_landmarks(c.mesh, c.landmarks,
                                                 asset_path("face/ibug68_to_mpeg4.csv"), c.scale);
  }
  if (c.fdp_map.empty()) {
    throw std::runtime_error(
        "an external mesh needs its feature points: --fdp-map FILE or --landmarks FILE");
  }
  return render::load_face_mesh(c.mesh, c.fdp_map, c.scale);
}

}  // namespace speechface::app
