#include "render/fap_deformer.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/rotate_vector.hpp>

#include <algorithm>
#include <cmath>

namespace speechface::render {
namespace {

float raised_cosine(float d, float radius) {
  return d >= radius ? 0.0f : 0.5f * (1.0f + std::cos(glm::pi<float>() * d / radius));
}

float smoothstep(float a, float b, float x) {
  const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}

enum class Group {
  kNone,
  kJaw,
  kUpperLip,
  kLowerLip,
  kCorner,
  kEyelid,
  kBrow,
  kCheek,
  kTongue,
  kNose,
  kEar
};

Group group_of(int n) {
  if (n == 3 || n == 14 || n == 15) return Group::kJaw;
  if (n == 4 || n == 8 || n == 9 || n == 17 || n == 51 || n == 55 || n == 56)
    return Group::kUpperLip;
  if (n == 5 || n == 10 || n == 11 || n == 16 || n == 18 || n == 52 || n == 57 || n == 58)
    return Group::kLowerLip;
  if (n == 6 || n == 7 || n == 12 || n == 13 || (n >= 53 && n <= 54) || n == 59 || n == 60)
    return Group::kCorner;
  if (n >= 19 && n <= 22) return Group::kEyelid;
  if (n >= 31 && n <= 38) return Group::kBrow;
  if (n >= 39 && n <= 42) return Group::kCheek;
  if (n >= 43 && n <= 46) return Group::kTongue;
  if (n >= 61 && n <= 64) return Group::kNose;
  if (n >= 65 && n <= 68) return Group::kEar;
  return Group::kNone;
}

bool allowed(Group g, Region r, float y, float mouth_y) {
  switch (g) {
    case Group::kJaw:
      return r == Region::kJaw || r == Region::kLowerLip || r == Region::kLowerTeeth ||
             r == Region::kTongue;
    case Group::kUpperLip:
      return r == Region::kUpperLip || ((r == Region::kFace || r == Region::kRigid) && y > mouth_y);
    case Group::kLowerLip:
      return r == Region::kLowerLip || (r == Region::kJaw && y < mouth_y);
    case Group::kCorner:
      return r == Region::kUpperLip || r == Region::kLowerLip || r == Region::kFace ||
             r == Region::kJaw;
    case Group::kTongue:
      return r == Region::kTongue;
    case Group::kEyelid:
    case Group::kBrow:
    case Group::kNose:
    case Group::kEar:
      return r == Region::kFace || r == Region::kRigid;
    case Group::kCheek:
      return r == Region::kFace || r == Region::kJaw;
    default:
      return false;
  }
}

// Region of influence radius, in FAP units of the face (mouth width MW·1024 ~ 50 mm).
float radius_of(Group g, const FapUnits& u) {
  const float mw = static_cast<float>(u.mw * 1024), es = static_cast<float>(u.es * 1024);
  switch (g) {
    case Group::kUpperLip:
    case Group::kLowerLip:
      return 0.34f * mw;
    case Group::kCorner:
      return 0.4f * mw;
    case Group::kEyelid:
      return 0.18f * es;
    case Group::kBrow:
      return 0.25f * es;
    case Group::kCheek:
      return 0.35f * es;
    case Group::kTongue:
      return 0.5f * mw;
    case Group::kNose:
      return 0.2f * es;
    case Group::kEar:
      return 0.3f * es;
    default:
      return 0;
  }
}

glm::vec3 axis_vector(Axis a) {
  switch (a) {
    case Axis::kX:
      return {1, 0, 0};
    case Axis::kY:
      return {0, 1, 0};
    case Axis::kZ:
      return {0, 0, 1};
    default:
      return {0, 0, 0};
  }
}

// The lips' feature points along x, right corner to left corner, and which FAPs
// sit on each: lateral weights are hat functions between neighbouring points,
// so FAPs of equal value move the whole lip alike (a partition of unity).
struct LipLayout {
  float knots[5];  // x of the right corner, right middle, centre, left middle, left corner
  float mouth_y, upper_outer_y, lower_outer_y;
  bool ok = false;
};

LipLayout lip_layout(const FaceModel& m) {
  LipLayout l;
  for (const char* fp : {"8.3", "8.4", "8.5", "8.6", "8.1", "8.2", "2.2"}) {
    if (!m.fdp.count(fp)) return l;
  }
  l.knots[0] = m.fdp.at("8.4").x;
  l.knots[1] = m.fdp.at("8.6").x;
  l.knots[2] = m.fdp.at("8.1").x;
  l.knots[3] = m.fdp.at("8.5").x;
  l.knots[4] = m.fdp.at("8.3").x;
  l.mouth_y = m.fdp.at("2.2").y;
  l.upper_outer_y = m.fdp.at("8.1").y;
  l.lower_outer_y = m.fdp.at("8.2").y;
  l.ok = l.knots[0] < l.knots[1] && l.knots[1] < l.knots[2] && l.knots[2] < l.knots[3] &&
         l.knots[3] < l.knots[4] && l.upper_outer_y > l.mouth_y && l.lower_outer_y < l.mouth_y;
  return l;
}

// Hat function of knot k at x (beyond the corners, a raised cosine into the cheek).
float lateral(const LipLayout& l, int k, float x, float cheek) {
  const float* t = l.knots;
  if (k > 0 && x >= t[k - 1] && x <= t[k]) return (x - t[k - 1]) / (t[k] - t[k - 1]);
  if (k < 4 && x >= t[k] && x <= t[k + 1]) return (t[k + 1] - x) / (t[k + 1] - t[k]);
  if (k == 0 && x < t[0]) return raised_cosine(t[0] - x, cheek);
  if (k == 4 && x > t[4]) return raised_cosine(x - t[4], cheek);
  return x == t[k] ? 1.0f : 0.0f;
}

// Which lip knot a FAP sits on and which contour it moves (inner, outer, both for corners).
struct LipFap {
  int knot;
  bool upper;
  bool inner;
  bool corner;
};

bool lip_fap(int n, LipFap& out) {
  switch (n) {
    case 4:
      out = {2, true, true, false};
      return true;
    case 8:
      out = {3, true, true, false};
      return true;
    case 9:
      out = {1, true, true, false};
      return true;
    case 51:
      out = {2, true, false, false};
      return true;
    case 55:
      out = {3, true, false, false};
      return true;
    case 56:
      out = {1, true, false, false};
      return true;
    case 5:
      out = {2, false, true, false};
      return true;
    case 10:
      out = {3, false, true, false};
      return true;
    case 11:
      out = {1, false, true, false};
      return true;
    case 52:
      out = {2, false, false, false};
      return true;
    case 57:
      out = {3, false, false, false};
      return true;
    case 58:
      out = {1, false, false, false};
      return true;
    case 6:
    case 12:
      out = {4, true, true, true};
      return true;
    case 7:
    case 13:
      out = {0, true, true, true};
      return true;
    case 53:
    case 59:
      out = {4, true, false, true};
      return true;
    case 54:
    case 60:
      out = {0, true, false, true};
      return true;
    default:
      return false;
  }
}

// Weight of a lip FAP at a vertex: lateral hat × the vertical share of its
// contour (inner at the slit, outer at the lip's outer edge, blending across
// the lip), fading into the skin beyond the outer edge.
float lip_weight(const LipLayout& l, const LipFap& f, const glm::vec3& p, Region r, float mw) {
  const bool upper_side =
      r == Region::kUpperLip || ((r == Region::kFace || r == Region::kRigid) && p.y > l.mouth_y);
  const bool lower_side = r == Region::kLowerLip || (r == Region::kJaw && p.y < l.mouth_y);
  if (!upper_side && !lower_side) return 0;
  const float skin = 0.25f * mw;
  float
      vertical_outer;  // share of the outer contour, 0 at the slit → 1 at the outer edge and beyond
  float beyond;        // distance past the outer edge into the skin
  if (upper_side) {
    const float h = (p.y - l.mouth_y) / (l.upper_outer_y - l.mouth_y);
    vertical_outer = std::clamp(h, 0.0f, 1.0f);
    beyond = std::max(0.0f, p.y - l.upper_outer_y);
  } else {
    const float h = (l.mouth_y - p.y) / (l.mouth_y - l.lower_outer_y);
    vertical_outer = std::clamp(h, 0.0f, 1.0f);
    beyond = std::max(0.0f, l.lower_outer_y - p.y);
  }
  float w = lateral(l, f.knot, p.x, skin) * raised_cosine(beyond, skin);
  if (f.corner) {
    // Corners move both lips; inner and outer corner FAPs share like the rest.
    return w * (f.inner ? 1 - vertical_outer : vertical_outer);
  }
  if (f.upper != upper_side) return 0;
  return w * (f.inner ? 1 - vertical_outer : vertical_outer);
}

}  // namespace

FapDeformer::FapDeformer(const FaceModel& model) : model_(model), influence_(kFapCount) {
  const auto lip_it = model_.fdp.find("2.2");
  const float mouth_y = lip_it != model_.fdp.end() ? lip_it->second.y : 0.0f;
  const float mw = static_cast<float>(model_.fapu.mw * 1024);
  const LipLayout lips = lip_layout(model_);
  for (int n = 3; n <= kFapCount; ++n) {
    const FapDefinition& d = fap(n);
    const Group g = group_of(n);
    if (g == Group::kNone || !*d.fp) continue;
    const auto fp = model_.fdp.find(d.fp);
    if (fp == model_.fdp.end()) continue;
    auto& inf = influence_[static_cast<size_t>(n - 1)];
    LipFap lf{};
    const bool on_lips = lips.ok && lip_fap(n, lf) && n != 16 && n != 17;
    for (unsigned v = 0; v < model_.positions.size(); ++v) {
      const glm::vec3& p = model_.positions[v];
      const Region r = model_.regions[v];
      if (!allowed(g, r, p.y, mouth_y)) continue;
      float w = 0;
      if (on_lips) {
        w = lip_weight(lips, lf, p, r, mw);
      } else if (g == Group::kJaw) {
        // The jaw: all of it, fading laterally and just below the lip line into the cheeks.
        if (r == Region::kJaw) {
          // Fading towards the cheeks, and under the chin towards the throat.
          w = smoothstep(mouth_y + 4, mouth_y - 14, p.y) *
              (1 - smoothstep(0.8f * mw, 1.4f * mw, std::abs(p.x))) * smoothstep(-40, 10, p.z);
        } else if (r == Region::kLowerLip) {
          w = 1 - 0.6f * smoothstep(0.3f * mw, 0.5f * mw, std::abs(p.x));
        } else {
          w = 1;
        }
      } else {
        w = raised_cosine(glm::distance(p, fp->second), radius_of(g, model_.fapu));
      }
      if (w > 1e-4f) inf.push_back({v, w});
    }
  }
}

float FapDeformer::jaw_angle(float drop_mm) const {
  const auto chin = model_.fdp.find("2.1");
  if (chin == model_.fdp.end()) return 0;
  const glm::vec3 rel = chin->second - model_.jaw_hinge;
  // Newton on y(θ) = rel.y cos θ − rel.z sin θ = rel.y − drop.
  float a = 0;
  for (int i = 0; i < 8; ++i) {
    const float f = rel.y * std::cos(a) - rel.z * std::sin(a) - (rel.y - drop_mm);
    const float df = -rel.y * std::sin(a) - rel.z * std::cos(a);
    if (std::abs(df) < 1e-6f) break;
    a -= f / df;
  }
  return a;
}

double FapDeformer::lower_lip_per_jaw() const {
  const auto lip = model_.fdp.find("2.3");
  if (lip == model_.fdp.end()) return 1.0;
  const float a = jaw_angle(1.0f);
  const glm::vec3 rel = lip->second - model_.jaw_hinge;
  const glm::vec3 turned = glm::rotateX(rel, a);
  return rel.y - turned.y;  // the lower lip's drop for 1 mm of the chin
}

const std::vector<Influence>& FapDeformer::influence(int number) const {
  return influence_.at(static_cast<size_t>(number - 1));
}

void FapDeformer::apply(const FapFrame& frame, std::vector<glm::vec3>& out) const {
  out = model_.positions;
  const FapUnits& u = model_.fapu;
  for (int n = 3; n <= kFapCount; ++n) {
    if (!frame.has(n) || frame.get(n) == 0) continue;
    const FapDefinition& d = fap(n);
    const double amount = frame.get(n) * u.of(d.unit);
    const auto& inf = influence_[static_cast<size_t>(n - 1)];
    if (n == 3) {
      // open_jaw: turn about the hinge by the angle that drops 2.1 by `amount`
      // (the FAP is defined as 2.1's vertical motion).
      const float angle = jaw_angle(static_cast<float>(amount));
      for (const Influence& i : inf) {
        const glm::vec3 rel = model_.positions[i.vertex] - model_.jaw_hinge;
        // Positive opening turns the chin down and back (about +x).
        const glm::vec3 turned = glm::rotateX(rel, angle * i.weight);
        out[i.vertex] += turned - rel;
      }
    } else if (d.axis == Axis::kX || d.axis == Axis::kY || d.axis == Axis::kZ) {
      const glm::vec3 step = axis_vector(d.axis) * static_cast<float>(amount * d.sign);
      for (const Influence& i : inf) out[i.vertex] += step * i.weight;
    }
  }
  // Eyes (23–26) and the head (48–50) turn.
  for (int eye = 0; eye < 2; ++eye) {
    const int yaw = eye == 0 ? 23 : 24, pitch = eye == 0 ? 25 : 26;
    if (!frame.has(yaw) && !frame.has(pitch)) continue;
    const auto c = model_.fdp.find(eye == 0 ? "3.5" : "3.6");
    if (c == model_.fdp.end()) continue;
    const glm::vec3 centre = c->second - glm::vec3(0, 0, 12);
    const Region r = eye == 0 ? Region::kLeftEye : Region::kRightEye;
    for (unsigned v = 0; v < out.size(); ++v) {
      if (model_.regions[v] != r) continue;
      glm::vec3 p = out[v] - centre;
      p = glm::rotateY(p, static_cast<float>(frame.get(yaw) * 1e-5));
      p = glm::rotateX(p, static_cast<float>(-frame.get(pitch) * 1e-5));
      out[v] = centre + p;
    }
  }
  if (frame.has(48) || frame.has(49) || frame.has(50)) {
    const glm::vec3 neck(0, -60, -20);
    for (auto& p : out) {
      glm::vec3 q = p - neck;
      q = glm::rotateX(q, static_cast<float>(frame.get(48) * 1e-5));
      q = glm::rotateY(q, static_cast<float>(frame.get(49) * 1e-5));
      q = glm::rotateZ(q, static_cast<float>(frame.get(50) * 1e-5));
      p = neck + q;
    }
  }
}

}  // namespace speechface::render
