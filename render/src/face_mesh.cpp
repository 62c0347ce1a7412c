#include <assimp/cimport.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <glm/geometric.hpp>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "render/face_model.h"

namespace speechface::render {

void FaceModel::compute_fapu() {
  auto at = [&](const char* fp) {
    const auto it = fdp.find(fp);
    if (it == fdp.end())
      throw std::runtime_error(std::string("face: feature point ") + fp +
                               " is missing; FAP units need it");
    return it->second;
  };
  // ISO/IEC 14496-2 Annex C, each divided by 1024.
  fapu.es = glm::distance(at("3.5"), at("3.6")) / 1024.0;
  fapu.irisd = glm::distance(at("3.1"), at("3.3")) / 1024.0;
  fapu.ens = std::abs(0.5 * (at("3.5").y + at("3.6").y) - at("9.15").y) / 1024.0;
  fapu.mns = std::abs(at("9.15").y - at("2.2").y) / 1024.0;
  fapu.mw = glm::distance(at("8.3"), at("8.4")) / 1024.0;
  if (fapu.mns <= 0 || fapu.mw <= 0 || fapu.es <= 0)
    throw std::runtime_error("face: degenerate feature points");
}

namespace {

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string f;
  while (std::getline(s, f, sep)) out.push_back(f);
  return out;
}

// Each data row of a feature-point map (CSV with a "fdp,..." header and `#`
// comments): its fields and "<file>:<line>: " for messages.
template <class F>
void for_each_map_row(const std::filesystem::path& path, const char* what, F row) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open the " + what);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#' || line.rfind("fdp,", 0) == 0) continue;
    row(split(line, ','), path.string() + ":" + std::to_string(n) + ": ");
  }
}

struct LoadedMesh {
  FaceModel model;
  std::vector<std::array<unsigned, 3>> faces;
};

LoadedMesh read_mesh(const std::filesystem::path& mesh, float scale) {
  if (!std::filesystem::exists(mesh))
    throw std::runtime_error(mesh.string() + ": no such mesh file");
  const aiScene* scene =
      aiImportFile(mesh.c_str(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mNumMeshes) {
    throw std::runtime_error(mesh.string() + ": cannot read the mesh (" + aiGetErrorString() +
                             "); use PLY or OBJ");
  }
  LoadedMesh out;
  FaceModel& m = out.model;
  m.name = mesh.filename().string();
  std::vector<std::array<unsigned, 3>>& faces = out.faces;
  for (unsigned k = 0; k < scene->mNumMeshes; ++k) {
    const aiMesh* a = scene->mMeshes[k];
    const auto base = static_cast<unsigned>(m.positions.size());
    for (unsigned i = 0; i < a->mNumVertices; ++i) {
      m.positions.push_back(glm::vec3(a->mVertices[i].x, a->mVertices[i].y, a->mVertices[i].z) *
                            scale);
      m.colours.push_back({0.85f, 0.66f, 0.56f});
      m.materials.push_back(Material::kSkin);
      m.regions.push_back(Region::kFace);
    }
    for (unsigned f = 0; f < a->mNumFaces; ++f) {
      if (a->mFaces[f].mNumIndices != 3) continue;
      faces.push_back({base + a->mFaces[f].mIndices[0], base + a->mFaces[f].mIndices[1],
                       base + a->mFaces[f].mIndices[2]});
      m.triangles.insert(m.triangles.end(), faces.back().begin(), faces.back().end());
    }
  }
  aiReleaseImport(scene);
  return out;
}

// Regions from the lips and the jaw: the face below the lip line moves with
// the jaw; near the mouth, above and below the line are the two lips.
void infer_regions(FaceModel& m, const std::filesystem::path& source);

}  // namespace

FaceModel load_face_mesh(const std::filesystem::path& mesh, const std::filesystem::path& fdp_map,
                         float scale) {
  LoadedMesh loaded = read_mesh(mesh, scale);
  FaceModel& m = loaded.model;
  const auto& faces = loaded.faces;
  // The feature-point map: fdp,vertex | fdp,face,b0,b1,b2.
  for_each_map_row(fdp_map, "feature-point map", [&](const auto& f, const std::string& where) {
    try {
      if (f.size() == 2) {
        const auto v = std::stoul(f[1]);
        if (v >= m.positions.size()) throw std::out_of_range("vertex");
        m.fdp[f[0]] = m.positions[v];
      } else if (f.size() == 5) {
        const auto t = std::stoul(f[1]);
        if (t >= faces.size()) throw std::out_of_range("face");
        const float b0 = std::stof(f[2]), b1 = std::stof(f[3]), b2 = std::stof(f[4]);
        m.fdp[f[0]] = b0 * m.positions[faces[t][0]] + b1 * m.positions[faces[t][1]] +
                      b2 * m.positions[faces[t][2]];
      } else {
        throw std::invalid_argument("fields");
      }
    } catch (const std::exception&) {
      throw std::runtime_error(
          where + "expected fdp,vertex or fdp,face,b0,b1,b2 with indices inside the mesh");
    }
  });
  infer_regions(m, fdp_map);
  return m;
}

FaceModel load_face_mesh_with_landmarks(const std::filesystem::path& mesh,
                                        const std::filesystem::path& embedding,
                                        const std::filesystem::path& landmark_map, float scale) {
  LoadedMesh loaded = read_mesh(mesh, scale);
  FaceModel& m = loaded.model;
  std::vector<glm::vec3> landmarks;
  {
    std::ifstream in(embedding);
    if (!in) throw std::runtime_error(embedding.string() + ": cannot open the landmark embedding");
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      if (line.empty() || line[0] == '#') continue;
      std::istringstream s(line);
      size_t index = 0, face = 0;
      float b[3];
      if (!(s >> index >> face >> b[0] >> b[1] >> b[2]) || face >= loaded.faces.size()) {
        throw std::runtime_error(embedding.string() + ":" + std::to_string(n) +
                                 ": expected 'landmark face b0 b1 b2' with a face inside the mesh");
      }
      if (landmarks.size() <= index) landmarks.resize(index + 1);
      const auto& f = loaded.faces[face];
      landmarks[index] =
          b[0] * m.positions[f[0]] + b[1] * m.positions[f[1]] + b[2] * m.positions[f[2]];
    }
  }
  for_each_map_row(landmark_map, "landmark map", [&](const auto& f, const std::string& where) {
    if (f.size() != 2) throw std::runtime_error(where + "expected fdp,landmarks");
    glm::vec3 sum(0);
    int count = 0;
    for (const auto& l : split(f[1], '+')) {
      const auto k = static_cast<size_t>(std::stoul(l));
      if (k >= landmarks.size())
        throw std::runtime_error(where + "landmark " + l + " is not in " + embedding.string());
      sum += landmarks[k];
      ++count;
    }
    m.fdp[f[0]] = sum / static_cast<float>(count);
  });
  infer_regions(m, landmark_map);
  return m;
}

namespace {

void infer_regions(FaceModel& m, const std::filesystem::path& source) {
  const std::filesystem::path& fdp_map = source;
  for (const char* fp : {"2.2", "2.3", "8.1", "8.2", "8.3", "8.4", "2.1", "9.15", "3.5", "3.6"}) {
    if (!m.fdp.count(fp))
      throw std::runtime_error(fdp_map.string() + ": feature point " + std::string(fp) +
                               " is missing");
  }
  const glm::vec3 lc = m.fdp["8.3"], rc = m.fdp["8.4"];
  const float mouth_y = 0.5f * (m.fdp["2.2"].y + m.fdp["2.3"].y);
  const float half_w = 0.5f * glm::distance(lc, rc);
  const float chin_y = m.fdp["2.1"].y;
  const float face_front = m.fdp["8.3"].z - 3 * half_w;
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const glm::vec3& p = m.positions[i];
    if (p.z < face_front || p.y < chin_y - 0.3f * half_w || p.y > m.fdp["9.15"].y) continue;
    const float dx = std::abs(p.x) / (half_w * 1.15f);
    const bool lips = dx < 1 && std::abs(p.y - mouth_y) < 0.5f * half_w * (1 - dx * dx) + 1e-3f;
    if (p.y < mouth_y)
      m.regions[i] =
          lips ? Region::kLowerLip : (std::abs(p.x) < 2.4f * half_w ? Region::kJaw : Region::kFace);
    else if (lips)
      m.regions[i] = Region::kUpperLip;
    if (lips) {
      m.colours[i] = {0.72f, 0.38f, 0.38f};
      m.materials[i] = Material::kLip;
    }
  }
  m.jaw_hinge = {0, mouth_y + 0.7f * (m.fdp["9.15"].y - mouth_y), m.fdp["8.3"].z - 2.5f * half_w};
  m.compute_fapu();
}

}  // namespace

}  // namespace speechface::render
