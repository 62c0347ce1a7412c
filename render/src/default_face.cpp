#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

#include "render/face_model.h"

namespace speechface::render {
namespace {

constexpr float kPi = glm::pi<float>();

// Head proportions (mm). The origin is the head's centre; the face looks +z.
constexpr float kA = 76, kB = 104, kC = 96;  // ellipsoid semi-axes x, y, z
constexpr float kYoff = 10;                  // ellipsoid centre height
constexpr float kMouthY = -60;               // the lip line
constexpr float kCornerX = 25;               // half the mouth width
constexpr float kEyeY = 12, kEyeX = 31;

float gauss(float x, float y, float cx, float cy, float sx, float sy) {
  const float dx = (x - cx) / sx, dy = (y - cy) / sy;
  return std::exp(-0.5f * (dx * dx + dy * dy));
}

float smoothstep(float a, float b, float x) {
  const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}

// Forward relief of the face at (x, y), added to the ellipsoid's depth.
float relief(float x, float y) {
  float h = 0;
  // Nose: a ridge from the bridge to the tip, then the columella and nostrils.
  if (y > -44 && y < 18) {
    const float t = std::clamp((14 - y) / 44.0f, 0.0f, 1.0f);
    const float height =
        3 + 13 * std::pow(t, 1.8f) * (y < -30 ? std::max(0.0f, 1 - (-30 - y) / 9) : 1.0f);
    const float width = 4.0f + 4.0f * t;
    h += height * std::exp(-0.5f * (x * x) / (width * width));
  }
  h += 4 * gauss(std::abs(x), y, 11, -33, 4.5f, 4);      // alae
  h -= 10 * gauss(std::abs(x), y, kEyeX, kEyeY, 13, 8);  // eye sockets
  h += 4 * gauss(std::abs(x), y, 29, 26, 17, 4.5f);      // brow ridges
  h += 5 * gauss(std::abs(x), y, 44, -8, 13, 10);        // cheekbones
  h += 6.5f * gauss(x, y, 0, kMouthY + 5, 17, 4.5f);     // upper lip
  h += 6.5f * gauss(x, y, 0, kMouthY - 7, 15, 4.5f);     // lower lip
  h -= 2 * gauss(x, y, 0, kMouthY - 17, 14, 4);          // mentolabial groove
  h += 20 * gauss(x, y, 0, -86, 24, 14);                 // the mandible brings the chin forward
  h += 5 * gauss(x, y, 0, -84, 12, 7);                   // chin
  h -= 1.5f * gauss(x, y, 0, kMouthY + 12, 3, 5);        // philtrum
  return h;
}

// How much of a point is lip (the vermilion around the lip line): 1 inside
// the outline, fading over a millimetre or two so the edge stays smooth
// whatever the mesh density.
float lip_amount(float x, float y) {
  const float u = std::min(1.0f, std::abs(x) / (kCornerX + 1));
  const float half = std::sqrt(std::max(0.0f, 1 - u * u));
  const float top = kMouthY + 9.5f * half * (1 - 0.25f * gauss(x, 0, 0, 0, 4, 1));
  const float bottom = kMouthY - 10.5f * half;
  const float inside = std::min(top - y, y - bottom);  // mm inside the outline (negative outside)
  return smoothstep(-1.2f, 1.2f, inside) * (1 - smoothstep(kCornerX, kCornerX + 2.5f, std::abs(x)));
}

bool in_lips(float x, float y) {
  return lip_amount(x, y) > 0.5f;
}

constexpr glm::vec3 kHairColour(0.23f, 0.15f, 0.10f);

// How much of a point is hair: 1 above the hairline and at the back, blended over a few mm.
float hair_amount(float x, float y, float z) {
  const float front = smoothstep(58, 64, y + 10 * std::abs(x) / kA);
  const float back = smoothstep(-10, -30, z) * smoothstep(-30, -10, y);
  return std::max(front, back);
}

glm::vec3 skin_colour(float x, float y, float z) {
  glm::vec3 c(0.86f, 0.66f, 0.55f);
  c += glm::vec3(0.05f, -0.02f, -0.02f) *
       gauss(std::abs(x), y, 40, -20, 14, 12);  // cheeks a little warmer
  return glm::mix(c, kHairColour, hair_amount(x, y, z));
}

struct Builder {
  FaceModel& m;
  unsigned add(glm::vec3 p, glm::vec3 c, Material mat, Region r) {
    m.positions.push_back(p);
    m.colours.push_back(c);
    m.materials.push_back(mat);
    m.regions.push_back(r);
    return static_cast<unsigned>(m.positions.size() - 1);
  }
  void tri(unsigned a, unsigned b, unsigned c) { m.triangles.insert(m.triangles.end(), {a, b, c}); }
  // A closed ellipsoid, normals out (or in, for the cavity).
  void ellipsoid(glm::vec3 centre, glm::vec3 radii, int slices, int stacks, glm::vec3 colour,
                 Material mat, Region r, bool inward = false) {
    const unsigned base = static_cast<unsigned>(m.positions.size());
    for (int j = 0; j <= stacks; ++j) {
      const float phi = -kPi / 2 + kPi * static_cast<float>(j) / stacks;
      for (int i = 0; i <= slices; ++i) {
        const float th = 2 * kPi * static_cast<float>(i) / slices;
        add(centre + radii * glm::vec3(std::cos(phi) * std::sin(th), std::sin(phi),
                                       std::cos(phi) * std::cos(th)),
            colour, mat, r);
      }
    }
    for (int j = 0; j < stacks; ++j) {
      for (int i = 0; i < slices; ++i) {
        const unsigned a = base + static_cast<unsigned>(j * (slices + 1) + i), b = a + 1;
        const unsigned c = a + static_cast<unsigned>(slices + 1), d = c + 1;
        if (inward) {
          tri(a, c, b);
          tri(b, c, d);
        } else {
          tri(a, b, c);
          tri(b, d, c);
        }
      }
    }
  }
  // A row of teeth along the dental arch: a curved slab with a front, a back and
  // a biting edge; every other tooth a shade darker so the row reads as teeth.
  void teeth(float y_edge, float height, float z_front, Region r) {
    const float sign =
        r == Region::kUpperTeeth ? 1.0f : -1.0f;  // the root is above (upper) or below (lower)
    const int n = 28;
    const unsigned base = static_cast<unsigned>(m.positions.size());
    for (int i = 0; i <= n; ++i) {
      const float a = -1.15f + 2.3f * static_cast<float>(i) / n;  // radians across the arch
      const float shade = (i / 2) % 2 ? 0.88f : 0.97f;
      const glm::vec3 white = glm::vec3(0.93f, 0.91f, 0.84f) * shade;
      const float x = 22 * std::sin(a), z = z_front - 16 * (1 - std::cos(a));
      const float root = y_edge + sign * height;
      add({x, y_edge, z}, white, Material::kTeeth, r);                    // 0 front edge
      add({x, root, z}, white, Material::kTeeth, r);                      // 1 front root
      add({x * 0.9f, y_edge, z - 5}, white * 0.8f, Material::kTeeth, r);  // 2 back edge
      add({x * 0.9f, root, z - 5}, white * 0.8f, Material::kTeeth, r);    // 3 back root
    }
    for (int i = 0; i < n; ++i) {
      const unsigned a = base + static_cast<unsigned>(4 * i), c = a + 4;
      tri(a, c, a + 1), tri(c, c + 1, a + 1);              // front
      tri(a + 2, a + 3, c + 2), tri(c + 2, a + 3, c + 3);  // back
      tri(a, a + 2, c), tri(c, a + 2, c + 2);              // biting edge
    }
  }
};

}  // namespace

FaceModel make_default_face(float detail) {
  FaceModel m;
  m.name = "speechface default head";
  Builder b{m};
  // The head: a (slices × stacks) lat-long grid; azimuth 0 faces +z. The row
  // that meets the lip line is doubled inside the mouth: the upper lip's edge
  // and the lower lip's edge.
  // Azimuths dense over the face (±80°), sparse behind; elevations uniform.
  detail = std::clamp(detail, 0.3f, 3.0f);
  const int front_slices = static_cast<int>(104 * detail),
            back_slices = static_cast<int>(32 * detail), stacks = static_cast<int>(110 * detail);
  const int slices = front_slices + back_slices;
  std::vector<float> thetas;
  const float front_half = glm::radians(80.0f);
  for (int i = 0; i < front_slices; ++i)
    thetas.push_back(-front_half + 2 * front_half * static_cast<float>(i) / front_slices);
  for (int i = 0; i < back_slices; ++i) {
    thetas.push_back(front_half + (2 * kPi - 2 * front_half) * static_cast<float>(i) / back_slices);
  }
  const float phi_mouth = std::asin((kMouthY - kYoff) / kB);
  std::vector<float> phis;
  for (int j = 0; j <= stacks; ++j) phis.push_back(-kPi / 2 + kPi * static_cast<float>(j) / stacks);
  // Put a row exactly on the lip line.
  size_t mouth_row = 0;
  for (size_t j = 1; j < phis.size(); ++j) {
    if (std::abs(phis[j] - phi_mouth) < std::abs(phis[mouth_row] - phi_mouth)) mouth_row = j;
  }
  phis[mouth_row] = phi_mouth;
  auto surface = [&](float th, float phi) {
    const float x0 = kA * std::cos(phi) * std::sin(th);
    const float y = kB * std::sin(phi) + kYoff;
    const float jaw_narrow = 1 - 0.16f * smoothstep(-45, -110, y);
    const float x = x0 * jaw_narrow;
    float z = kC * std::cos(phi) * std::cos(th);
    const float front =
        smoothstep(0.15f, 0.55f, std::cos(th)) * smoothstep(-0.3f, 0.2f, std::cos(phi));
    z = z * (1 - 0.12f * front * (1 - smoothstep(40, 80, std::abs(x)))) +
        front * relief(x, y);  // a flatter front
    return glm::vec3(x, y, z);
  };
  const unsigned cols = static_cast<unsigned>(slices);
  std::vector<unsigned> grid(phis.size() * cols), lower_edge(cols, 0);
  for (size_t j = 0; j < phis.size(); ++j) {
    for (unsigned i = 0; i < cols; ++i) {
      const float th = thetas[i];
      const glm::vec3 p = surface(th, phis[j]);
      const bool lip = p.z > 40 && in_lips(p.x, p.y);
      Region r = Region::kFace;
      if (p.y < kMouthY - 0.01f && p.z > -30 && std::abs(p.x) < 70)
        r = lip ? Region::kLowerLip : Region::kJaw;
      else if (lip)
        r = Region::kUpperLip;
      if (p.y > 20 || p.z < -30) r = Region::kRigid;
      glm::vec3 c = skin_colour(p.x, p.y, p.z);
      Material mat = hair_amount(p.x, p.y, p.z) > 0.5f ? Material::kHair : Material::kSkin;
      if (p.z > 40) {
        c = glm::mix(c, glm::vec3(0.72f, 0.36f, 0.36f), lip_amount(p.x, p.y));
        if (lip) mat = Material::kLip;
        const float brow = smoothstep(0.3f, 0.6f, gauss(std::abs(p.x), p.y, 29, 25, 10, 2.2f));
        c = glm::mix(c, glm::vec3(0.25f, 0.17f, 0.12f), brow);  // eyebrows
        if (brow > 0.5f) mat = Material::kBrow;
      }
      grid[j * cols + i] = b.add(p, c, mat, r);
      if (j == mouth_row && p.z > 40 && std::abs(p.x) < kCornerX) {
        // The lower lip's own edge, at the same place when the mouth is closed.
        lower_edge[i] = b.add(p, c, mat, Region::kLowerLip);
        m.regions[grid[j * cols + i]] = Region::kUpperLip;
      }
    }
  }
  for (size_t j = 0; j + 1 < phis.size(); ++j) {
    for (unsigned i = 0; i < cols; ++i) {
      const unsigned i1 = (i + 1) % cols;
      // Rows j (lower) and j+1 (upper). Below the lip line, use the lower lip's edge.
      auto at = [&](size_t row, unsigned col) {
        if (row == mouth_row && j + 1 == mouth_row && lower_edge[col]) return lower_edge[col];
        return grid[row * cols + col];
      };
      const unsigned a = at(j, i), bb = at(j, i1), c = at(j + 1, i), d = at(j + 1, i1);
      b.tri(a, bb, c);
      b.tri(bb, d, c);
    }
  }
  // Feature points on the surface (computed, so they sit on the mesh).
  auto on_face = [&](float x, float y) {
    // Find the surface point with this x, y in front (Newton-free: scan the grid).
    float best = 1e9f;
    glm::vec3 out(0);
    for (size_t k = 0; k < m.positions.size(); ++k) {
      const glm::vec3& p = m.positions[k];
      if (p.z < 20) continue;
      const float d = (p.x - x) * (p.x - x) + (p.y - y) * (p.y - y);
      if (d < best) {
        best = d;
        out = p;
      }
    }
    return glm::vec3(x, y, out.z);
  };
  const float lip_z = on_face(0, kMouthY).z;
  m.fdp["2.2"] = {0, kMouthY, lip_z};
  m.fdp["2.3"] = {0, kMouthY, lip_z};
  m.fdp["2.4"] = on_face(kCornerX, kMouthY);
  m.fdp["2.5"] = on_face(-kCornerX, kMouthY);
  m.fdp["2.6"] = on_face(kCornerX / 2, kMouthY + 0.01f);
  m.fdp["2.7"] = on_face(-kCornerX / 2, kMouthY + 0.01f);
  m.fdp["2.8"] = on_face(kCornerX / 2, kMouthY - 0.01f);
  m.fdp["2.9"] = on_face(-kCornerX / 2, kMouthY - 0.01f);
  m.fdp["8.1"] = on_face(0, kMouthY + 8);
  m.fdp["8.2"] = on_face(0, kMouthY - 9);
  m.fdp["8.3"] = on_face(kCornerX + 1, kMouthY);
  m.fdp["8.4"] = on_face(-kCornerX - 1, kMouthY);
  m.fdp["8.5"] = on_face(kCornerX / 2, kMouthY + 7);
  m.fdp["8.6"] = on_face(-kCornerX / 2, kMouthY + 7);
  m.fdp["8.7"] = on_face(kCornerX / 2, kMouthY - 8);
  m.fdp["8.8"] = on_face(-kCornerX / 2, kMouthY - 8);
  m.fdp["2.10"] = on_face(0, -82);
  m.fdp["2.1"] = on_face(0, -91);
  m.fdp["2.11"] = on_face(18, -84);
  m.fdp["2.12"] = on_face(-18, -84);
  m.fdp["2.13"] = on_face(52, -70);
  m.fdp["2.14"] = on_face(-52, -70);
  m.fdp["9.3"] = on_face(0, -30);
  m.fdp["9.15"] = on_face(0, -42);
  m.fdp["9.1"] = on_face(13, -37);
  m.fdp["9.2"] = on_face(-13, -37);
  m.fdp["9.12"] = on_face(0, 8);
  for (const auto& [fp, x, y] :
       std::initializer_list<std::tuple<const char*, float, float>>{{"4.1", 14, 24},
                                                                    {"4.2", -14, 24},
                                                                    {"4.3", 29, 27},
                                                                    {"4.4", -29, 27},
                                                                    {"4.5", 43, 24},
                                                                    {"4.6", -43, 24},
                                                                    {"5.1", 44, -8},
                                                                    {"5.2", -44, -8},
                                                                    {"5.3", 37, -48},
                                                                    {"5.4", -37, -48},
                                                                    {"11.1", 0, 62},
                                                                    {"11.2", 30, 58},
                                                                    {"11.3", -30, 58},
                                                                    {"3.1", kEyeX, kEyeY + 6},
                                                                    {"3.2", -kEyeX, kEyeY + 6},
                                                                    {"3.3", kEyeX, kEyeY - 6},
                                                                    {"3.4", -kEyeX, kEyeY - 6},
                                                                    {"10.1", 74, 10},
                                                                    {"10.2", -74, 10},
                                                                    {"10.3", 74, -5},
                                                                    {"10.4", -74, -5}}) {
    m.fdp[fp] = on_face(x, y);
  }
  m.fdp["10.1"].z = m.fdp["10.2"].z = m.fdp["10.3"].z = m.fdp["10.4"].z = 0;
  // Eyes: white spheres in the sockets; the shader draws iris and pupil on +z.
  const float eye_z = on_face(kEyeX, kEyeY).z - 7.5f;
  for (float side : {1.0f, -1.0f}) {
    const glm::vec3 centre(side * kEyeX, kEyeY, eye_z);
    b.ellipsoid(centre, glm::vec3(12), 24, 16, {0.95f, 0.94f, 0.92f}, Material::kEye,
                side > 0 ? Region::kLeftEye : Region::kRightEye);
    m.fdp[side > 0 ? "3.5" : "3.6"] = centre + glm::vec3(0, 0, 12);
  }
  // Inside the mouth: a dark cavity, teeth (lower ones move with the jaw) and the tongue.
  b.ellipsoid({0, kMouthY - 2, lip_z - 34}, {27, 16, 24}, 24, 16, {0.18f, 0.05f, 0.06f},
              Material::kCavity, Region::kRigid, true);
  for (size_t k = m.positions.size() - 25 * 17; k < m.positions.size(); ++k) {
    if (m.positions[k].y < kMouthY)
      m.regions[k] = Region::kJaw;  // the cavity's floor moves with the jaw
  }
  // Upper incisors reach a little below the lip line, lower ones a little under it:
  // hidden by the closed lips, shown as the mouth opens.
  b.teeth(kMouthY - 2.0f, 8, lip_z - 7.0f, Region::kUpperTeeth);
  b.teeth(kMouthY - 3.0f, 6, lip_z - 9.5f, Region::kLowerTeeth);
  b.ellipsoid({0, kMouthY - 9, lip_z - 24}, {15, 5, 17}, 20, 12, {0.78f, 0.38f, 0.42f},
              Material::kTongue, Region::kTongue);
  m.fdp["6.1"] = {0, kMouthY - 7, lip_z - 8};
  m.fdp["6.2"] = {0, kMouthY - 5, lip_z - 22};
  // Ears and a neck, so the head reads as one from the side.
  for (float side : {1.0f, -1.0f}) {
    b.ellipsoid({side * 73, 2, -8}, {7, 28, 16}, 16, 12, {0.84f, 0.62f, 0.52f}, Material::kSkin,
                Region::kRigid);
  }
  b.ellipsoid({0, -128, -26}, {37, 58, 38}, 32, 16, {0.84f, 0.64f, 0.53f}, Material::kSkin,
              Region::kRigid);
  m.jaw_hinge = {0, kMouthY + 25, -10};  // the temporomandibular joint, before the ear
  m.compute_fapu();
  return m;
}

}  // namespace speechface::render
