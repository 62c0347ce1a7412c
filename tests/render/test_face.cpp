#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <fstream>

#include "render/face_model.h"
#include "render/fap_deformer.h"
#include "render/lip_faps.h"
#include "render/marker_faps.h"
#include "test_paths.h"

namespace speechface::render {
namespace {

const FaceModel& face() {
  static const FaceModel m = make_default_face();
  return m;
}

TEST(Face, FeaturePointsAndUnitsArePlausible) {
  const FaceModel& m = face();
  for (const char* fp :
       {"2.1", "2.2", "2.3", "8.1", "8.2", "8.3", "8.4", "9.3", "9.15", "3.5", "3.6", "4.1"}) {
    EXPECT_TRUE(m.fdp.count(fp)) << fp;
  }
  EXPECT_NEAR(m.fapu.mw * 1024, 52, 4);             // mouth width, mm
  EXPECT_NEAR(m.fapu.mns * 1024, 18, 4);            // mouth-nose separation
  EXPECT_NEAR(m.fapu.es * 1024, 62, 4);             // eye separation
  EXPECT_GT(m.fdp.at("8.3").x, m.fdp.at("8.4").x);  // 8.3 is on the face's left (+x)
  EXPECT_GT(m.fdp.at("8.1").y, m.fdp.at("8.2").y);
}

// Every FAP moves the vertices it should and no others.
TEST(Face, EveryFapMovesItsRegionAndNothingElse) {
  const FaceModel& m = face();
  const FapDeformer d(m);
  std::vector<glm::vec3> p;
  int checked = 0;
  for (int n = 3; n <= kFapCount; ++n) {
    const FapDefinition& def = fap(n);
    if (d.influence(n).empty()) continue;  // the face lacks this FAP's feature point (ears, ...)
    FapFrame f;
    f.set(n, 200);
    d.apply(f, p);
    std::vector<bool> may(m.vertex_count(), false);
    for (const Influence& i : d.influence(n)) may[i.vertex] = true;
    size_t moved = 0;
    for (size_t v = 0; v < p.size(); ++v) {
      const float dist = glm::distance(p[v], m.positions[v]);
      if (dist > 1e-5f) {
        ++moved;
        EXPECT_TRUE(may[v]) << "FAP " << n << " (" << def.name << ") moved vertex " << v
                            << " outside its region";
      }
      // Lip FAPs never touch the eyes; eye and brow FAPs never the lips.
      if (dist > 1e-5f && (n <= 18 || (n >= 51 && n <= 60))) {
        EXPECT_NE(m.regions[v], Region::kLeftEye);
        EXPECT_NE(m.regions[v], Region::kRightEye);
      }
      if (dist > 1e-5f && n >= 19 && n <= 38) {
        EXPECT_NE(m.regions[v], Region::kUpperLip);
        EXPECT_NE(m.regions[v], Region::kLowerLip);
      }
    }
    EXPECT_GT(moved, 0u) << "FAP " << n << " (" << def.name << ") moved nothing";
    // Upper-lip FAPs leave the lower lip alone and vice versa (the slit holds).
    for (const Influence& i : d.influence(n)) {
      const Region r = m.regions[i.vertex];
      if (n == 4 || n == 51 || n == 8 || n == 55) {
        EXPECT_NE(r, Region::kLowerLip) << n;
      }
      if (n == 5 || n == 52 || n == 10 || n == 57) {
        EXPECT_NE(r, Region::kUpperLip) << n;
      }
    }
    ++checked;
  }
  EXPECT_GE(checked, 40);
}

TEST(Face, TranslationFapsMoveTheirFeaturePointByValueTimesUnit) {
  const FaceModel& m = face();
  const FapDeformer d(m);
  std::vector<glm::vec3> p;
  for (int n : {4, 5, 51, 52, 53, 54, 31, 32}) {
    const FapDefinition& def = fap(n);
    // The vertex nearest the feature point within the FAP's region.
    const glm::vec3 fp = m.fdp.at(def.fp);
    unsigned best = 0;
    float best_w = 0;
    for (const Influence& i : d.influence(n)) {
      if (i.weight > best_w) best_w = i.weight, best = i.vertex;
    }
    FapFrame f;
    f.set(n, 300);
    d.apply(f, p);
    const glm::vec3 step = p[best] - m.positions[best];
    const float expect =
        static_cast<float>(300 * m.fapu.of(def.unit)) * best_w * static_cast<float>(def.sign);
    const float along = def.axis == Axis::kX ? step.x : def.axis == Axis::kY ? step.y : step.z;
    EXPECT_NEAR(along, expect, 1e-3f) << def.name;
    EXPECT_GT(best_w, 0.9f) << def.name << ": a vertex near " << def.fp << " (" << fp.x << ","
                            << fp.y << ")";
  }
}

TEST(Face, OpenJawDropsTheChinByItsAmount) {
  const FaceModel& m = face();
  const FapDeformer d(m);
  std::vector<glm::vec3> p;
  FapFrame f;
  f.set(3, 512);  // half a mouth-nose separation
  d.apply(f, p);
  // The vertex at the chin's bottom (2.1) drops by 512 MNS.
  unsigned chin = 0;
  float best = 1e9f;
  for (unsigned v = 0; v < m.vertex_count(); ++v) {
    const float dd = glm::distance(m.positions[v], m.fdp.at("2.1"));
    if (dd < best && m.regions[v] == Region::kJaw) best = dd, chin = v;
  }
  const float drop = m.positions[chin].y - p[chin].y;
  EXPECT_NEAR(drop, 512 * m.fapu.mns, 0.05 * 512 * m.fapu.mns);
  // Lower teeth go with it; upper teeth stay.
  for (unsigned v = 0; v < m.vertex_count(); ++v) {
    if (m.regions[v] == Region::kUpperTeeth) {
      EXPECT_EQ(p[v], m.positions[v]);
    }
  }
}

// The vertex of region `r` nearest feature point `fp` on the neutral face.
unsigned nearest_vertex(const FaceModel& m, const char* fp, Region r) {
  unsigned best = 0;
  float bd = 1e9f;
  for (unsigned i = 0; i < m.vertex_count(); ++i) {
    const float dd = glm::distance(m.positions[i], m.fdp.at(fp));
    if (m.regions[i] == r && dd < bd) bd = dd, best = i;
  }
  return best;
}

// The v1..v4 mapping, measured back on the deformed face.
TEST(LipFaps, DeformedFaceShowsTheLipParameters) {
  const FaceModel& m = face();
  const FapDeformer d(m);
  std::vector<glm::vec3> p;
  const std::array<double, 4> v{6.0, 10.0, 5.0, 8.0};  // mm: wider, open, jaw down, lower lip down
  const FapFrame f = lips_to_faps(v, m.fapu, 0, d.lower_lip_per_jaw());
  EXPECT_EQ(f.get(3), static_cast<int>(std::lround(5.0 / m.fapu.mns)));
  EXPECT_EQ(f.get(53), static_cast<int>(std::lround(3.0 / m.fapu.mw)));
  EXPECT_EQ(f.get(51), static_cast<int>(std::lround(-(10.0 - 8.0) / m.fapu.mns)));
  d.apply(f, p);
  const auto nearest = [&](const char* fp, Region r) { return nearest_vertex(m, fp, r); };
  const unsigned up = nearest("2.2", Region::kUpperLip), lo = nearest("2.3", Region::kLowerLip);
  const float opening = (p[up].y - p[lo].y) - (m.positions[up].y - m.positions[lo].y);
  EXPECT_NEAR(opening, 10.0f, 0.5f) << "v2, the lip opening";
  const float lower_drop = m.positions[lo].y - p[lo].y;
  EXPECT_NEAR(lower_drop, 8.0f, 0.5f) << "v4, the lower lip";
  const unsigned lc = nearest("8.3", Region::kUpperLip), rc = nearest("8.4", Region::kUpperLip);
  const float widening = (p[lc].x - p[rc].x) - (m.positions[lc].x - m.positions[rc].x);
  EXPECT_NEAR(widening, 6.0f, 0.5f) << "v1, the lip width";
}

// The markers themselves (the paper's debugging path): the face does what they did.
TEST(MarkerFaps, DeformedFaceMovesAsTheMarkersDid) {
  const FaceModel& m = face();
  const FapDeformer d(m);
  const double r = d.lower_lip_per_jaw();
  // Corners 3 mm out each, the chin 5 mm down, the lower lip 8 mm down, the upper 2 mm up.
  const MarkerDisplacements disp{{"8.3", {3, 0, 0}},  {"8.4", {-3, 0, 0}}, {"2.10", {0, -5, 0}},
                                 {"8.2", {0, -8, 0}}, {"8.7", {0, -8, 0}}, {"8.8", {0, -8, 0}},
                                 {"8.1", {0, 2, 0}},  {"8.5", {0, 2, 0}},  {"8.6", {0, 2, 0}}};
  const FapFrame f = markers_to_faps(disp, m.fapu, 7, r);
  EXPECT_EQ(f.number, 7);
  EXPECT_EQ(f.get(3), static_cast<int>(std::lround(5.0 / m.fapu.mns)));  // open_jaw
  EXPECT_EQ(f.get(53), static_cast<int>(std::lround(3.0 / m.fapu.mw)));  // both corners out
  EXPECT_EQ(f.get(54), f.get(53));
  EXPECT_EQ(f.get(51), static_cast<int>(std::lround(-2.0 / m.fapu.mns)));  // the upper lip up
  EXPECT_EQ(f.get(52), static_cast<int>(std::lround((-8.0 + r * 5.0) / m.fapu.mns)));
  EXPECT_EQ(f.get(4), f.get(51));  // inner lips follow the outer
  EXPECT_FALSE(f.has(61));         // no nose marker moved: no nose FAP
  std::vector<glm::vec3> p;
  d.apply(f, p);
  const auto nearest = [&](const char* fp, Region reg) { return nearest_vertex(m, fp, reg); };
  const unsigned up = nearest("2.2", Region::kUpperLip), lo = nearest("2.3", Region::kLowerLip);
  EXPECT_NEAR(m.positions[lo].y - p[lo].y, 8.0f, 0.5f) << "the lower lip";
  EXPECT_NEAR(p[up].y - m.positions[up].y, 2.0f, 0.5f) << "the upper lip";
  const unsigned lc = nearest("8.3", Region::kUpperLip), rc = nearest("8.4", Region::kUpperLip);
  EXPECT_NEAR((p[lc].x - p[rc].x) - (m.positions[lc].x - m.positions[rc].x), 6.0f, 0.5f);
}

TEST(MarkerFaps, FapUnitsComeFromTheSpeakersNeutralFace) {
  const MarkerDisplacements neutral{{"9.15", {0, -47, 9}},
                                    {"8.1", {0, -58, 11}},
                                    {"8.2", {0, -70, 9}},
                                    {"8.3", {25, -64, -2}},
                                    {"8.4", {-25, -64, -2}}};
  const FapUnits u = fapu_from_markers(neutral);
  EXPECT_DOUBLE_EQ(u.mns, 17.0 / 1024);  // nose bottom to the mouth's middle (y −64)
  EXPECT_DOUBLE_EQ(u.mw, 50.0 / 1024);
  MarkerDisplacements no_nose = neutral;
  no_nose.erase("9.15");
  try {
    fapu_from_markers(no_nose);
    ADD_FAILURE() << "FAP units without the nose marker";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("9.15"), std::string::npos) << e.what();
  }
}

TEST(ExternalMesh, FlameTemplateLoadsWithItsLandmarks) {
  SPEECHFACE_REQUIRE_SHARED(dir, "flame-template");
  const FaceModel m =
      load_face_mesh_with_landmarks(dir / "template.ply", dir / "flame_static_embedding_68.txt",
                                    test::assets_dir() / "face/ibug68_to_mpeg4.csv", 1000.0f);
  EXPECT_EQ(m.vertex_count(), 5023u);
  EXPECT_EQ(m.triangles.size(), 9976u * 3);
  EXPECT_NEAR(m.fapu.mw * 1024, 48, 6);   // FLAME's mouth is ~48 mm wide
  EXPECT_NEAR(m.fapu.es * 1024, 65, 10);  // and its eyes ~65 mm apart
  const FapDeformer d(m);
  EXPECT_FALSE(d.influence(3).empty());
  EXPECT_FALSE(d.influence(53).empty());
  std::vector<glm::vec3> p;
  FapFrame f;
  f.set(3, 400);
  d.apply(f, p);
  int dropped = 0;
  for (const Influence& i : d.influence(3))
    dropped += p[i.vertex].y < m.positions[i.vertex].y - 0.5f;
  EXPECT_GT(dropped, 100);
}

TEST(ExternalMesh, BadFilesAreClearErrors) {
  const auto dir = test::fresh_temp_dir("mesh");
  EXPECT_THROW(load_face_mesh(dir / "none.ply", dir / "map.csv"), std::runtime_error);
  std::ofstream(dir / "bad.obj") << "this is not a mesh\n";
  EXPECT_THROW(load_face_mesh(dir / "bad.obj", dir / "map.csv"), std::runtime_error);
  std::ofstream(dir / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(dir / "map.csv") << "fdp,vertex\n8.3,99\n";
  try {
    load_face_mesh(dir / "tri.obj", dir / "map.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("map.csv:2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace speechface::render
