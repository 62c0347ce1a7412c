// FAPs to vertex positions, the way MPEG-4 players deform a face: each FAP
// moves its feature point by value × FAP unit along its axis, and the
// vertices in a region of influence around that point follow with a
// raised-cosine weight (1 at the point, 0 at the region's radius). Regions are
// masked by anatomy: upper-lip FAPs move the upper lip and the skin above the
// lip line only, lower-lip FAPs the lower lip and the skin below it, the jaw
// (open_jaw, thrust_jaw, shift_jaw) turns the jaw, lower lip, lower teeth and
// tongue about the jaw hinge. Eyeball FAPs turn the eyes, head FAPs the head.
// Displacements of several FAPs add. FAP 1 (viseme) and 2 (expression) are
// read and written but not rendered (they need a player's viseme tables).
// Immutable after construction; apply() is thread-safe.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "render/face_model.h"
#include "render/fap_file.h"

namespace speechface::render {

struct Influence {
  unsigned vertex;
  float weight;
};

class FapDeformer {
 public:
  explicit FapDeformer(const FaceModel& model);

  const FaceModel& model() const { return model_; }
  // The vertices FAP `number` moves (empty when the face lacks its feature point).
  const std::vector<Influence>& influence(int number) const;
  // Positions of every vertex under the frame's FAPs.
  void apply(const FapFrame& frame, std::vector<glm::vec3>& positions) const;
  // How far the lower lip (2.3) drops when the chin (2.1) drops 1 mm: the
  // jaw's geometry, for lips_to_faps().
  double lower_lip_per_jaw() const;

 private:
  float jaw_angle(float drop_mm) const;
  FaceModel model_;
  std::vector<std::vector<Influence>> influence_;  // index FAP−1
};

}  // namespace speechface::render
