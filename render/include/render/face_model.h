// A face to animate: a triangle mesh with per-vertex colour, material and
// animation region, and its MPEG-4 feature points (FDP) and FAP units.
//
// make_default_face() builds this project's own head by code: an ellipsoid
// sculpted with smooth bumps (nose, eye sockets, brows, cheekbones, lips,
// chin), a lip slit along the mouth line (the upper and lower lip edges are
// separate vertices that meet at the corners, so the mouth opens), eyeballs
// with iris and pupil, upper and lower teeth, a tongue and a dark mouth cavity.
// load_face_mesh() reads an external PLY or OBJ (Assimp) with a feature-point
// map file. Coordinates in mm, x to the face's left, y up, z out of the face.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "render/mpeg4.h"

namespace speechface::render {

enum class Material : int {
  kSkin = 0,
  kLip = 1,
  kEye = 2,
  kTeeth = 3,
  kTongue = 4,
  kCavity = 5,
  kHair = 6,
  kBrow = 7
};

// Which FAPs may move a vertex (so that, for example, the lower lip's FAPs
// never pull the upper lip across the slit).
enum class Region : int {
  kFace = 0,
  kUpperLip = 1,
  kLowerLip = 2,
  kJaw = 3,
  kLeftEye = 4,
  kRightEye = 5,
  kUpperTeeth = 6,
  kLowerTeeth = 7,
  kTongue = 8,
  kRigid = 9
};

struct FaceModel {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> colours;
  std::vector<Material> materials;
  std::vector<Region> regions;
  std::vector<unsigned> triangles;       // 3 indices each
  std::map<std::string, glm::vec3> fdp;  // feature point → neutral position
  FapUnits fapu;
  glm::vec3 jaw_hinge{0.0f};  // the jaw rotates about the x axis here
  std::string name;

  size_t vertex_count() const { return positions.size(); }
  // FAP units from the feature points (14496-2 Annex C); throws naming a missing point.
  void compute_fapu();
};

// `detail` scales the mesh density (1: ~18 k vertices for offline rendering;
// the live panel uses less on software OpenGL).
FaceModel make_default_face(float detail = 1.0f);

// An external mesh and a map file: CSV `fdp,vertex` (a vertex index) or
// `fdp,face,b0,b1,b2` (a point on a triangle by barycentric weights). Regions
// are inferred from the lip and jaw feature points. Throws on bad files.
FaceModel load_face_mesh(const std::filesystem::path& mesh, const std::filesystem::path& fdp_map,
                         float scale_to_mm = 1.0f);

// The same with facial landmarks instead of a map: an embedding file (rows
// `landmark face b0 b1 b2`, as FLAME's flame_static_embedding_68) and a
// landmark → feature point map (assets/face/ibug68_to_mpeg4.csv: fdp,landmarks
// with "a+b" averaging).
FaceModel load_face_mesh_with_landmarks(const std::filesystem::path& mesh,
                                        const std::filesystem::path& embedding,
                                        const std::filesystem::path& landmark_map,
                                        float scale_to_mm = 1.0f);

}  // namespace speechface::render
