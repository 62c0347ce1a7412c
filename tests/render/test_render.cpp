// Rendering under a display (Xvfb + Mesa in CI): pictures of the face.
#include <gtest/gtest.h>

#include "render/face_model.h"
#include "render/face_renderer.h"
#include "render/fap_deformer.h"
#include "render/lip_faps.h"
#include "render/offscreen.h"
#include "test_paths.h"

namespace speechface::render {
namespace {

// Mean absolute difference of two images inside a box (fractions of width/height).
double difference(const RgbImage& a, const RgbImage& b, double x0, double y0, double x1,
                  double y1) {
  double sum = 0;
  size_t n = 0;
  for (int y = static_cast<int>(y0 * a.height); y < static_cast<int>(y1 * a.height); ++y) {
    for (int x = static_cast<int>(x0 * a.width); x < static_cast<int>(x1 * a.width); ++x) {
      for (int c = 0; c < 3; ++c) {
        const size_t i = (static_cast<size_t>(y) * a.width + x) * 3 + c;
        sum += std::abs(int(a.pixels[i]) - int(b.pixels[i]));
        ++n;
      }
    }
  }
  return sum / static_cast<double>(n);
}

TEST(Render, OpenJawChangesTheMouthNotTheEyes) {
  std::unique_ptr<OffscreenContext> ctx;
  try {
    ctx = std::make_unique<OffscreenContext>(640, 720);
  } catch (const std::exception& e) {
    GTEST_SKIP() << e.what();
  }
  const FaceModel m = make_default_face();
  FaceRenderer r(m, test::assets_dir() / "shaders");
  const FapDeformer d(m);
  std::vector<glm::vec3> p;
  const float bg[3] = {0.2f, 0.2f, 0.25f};
  FaceView view;
  view.width = 640;
  view.height = 720;
  auto shot = [&](const FapFrame& f) {
    d.apply(f, p);
    r.update(p);
    ctx->begin();
    r.draw(view, bg);
    return ctx->finish();
  };
  const RgbImage neutral = shot(FapFrame{});
  FapFrame open;
  open.set(3, 700);  // the jaw drops ~12 mm
  const RgbImage jaw = shot(open);
  const auto dir = test::fresh_temp_dir("render");
  write_png(dir / "neutral.png", neutral);
  write_png(dir / "open_jaw.png", jaw);
  RecordProperty("pictures", dir.string());
  // The face fills the middle of the picture.
  EXPECT_GT(difference(neutral,
                       RgbImage{neutral.width, neutral.height,
                                std::vector<uint8_t>(neutral.pixels.size(), 51)},
                       0.4, 0.3, 0.6, 0.5),
            20.0);
  // Mouth region (lower middle) changes; the eyes (upper middle) do not.
  const double mouth = difference(neutral, jaw, 0.38, 0.62, 0.62, 0.78);
  const double eyes = difference(neutral, jaw, 0.3, 0.32, 0.7, 0.42);
  EXPECT_GT(mouth, 8.0) << "mouth region mean difference";
  EXPECT_LT(eyes, 0.5) << "eye region mean difference";
  // Speaking with the lip parameters changes the mouth as well.
  const RgbImage speak = shot(lips_to_faps({-3, 12, 7, 10}, m.fapu));
  EXPECT_GT(difference(neutral, speak, 0.38, 0.62, 0.62, 0.78), 5.0);
}

// The live face on software GL draws one sample per pixel (antialiasing.h):
// the same picture as the multisampled one wherever the image is smooth, and
// hard edges where the multisampled one blends.
TEST(Render, WithoutMultisamplingOnlyTheEdgesDiffer) {
  std::unique_ptr<OffscreenContext> msaa, plain;
  try {
    msaa = std::make_unique<OffscreenContext>(320, 360, Antialiasing::kMultisample4);
    plain = std::make_unique<OffscreenContext>(320, 360, Antialiasing::kNone);
  } catch (const std::exception& e) {
    GTEST_SKIP() << e.what();
  }
  const FaceModel m = make_default_face();
  const float bg[3] = {0.2f, 0.2f, 0.25f};
  FaceView view;
  view.width = 320;
  view.height = 360;
  auto shot = [&](OffscreenContext& ctx) {
    ctx.begin();  // current first: each context has its own GL objects
    FaceRenderer r(m, test::assets_dir() / "shaders");
    r.draw(view, bg);
    return ctx.finish();
  };
  const RgbImage a = shot(*msaa), b = shot(*plain);
  const auto dir = test::fresh_temp_dir("render-aa");
  write_png(dir / "multisampled.png", a);
  write_png(dir / "single_sample.png", b);
  RecordProperty("pictures", dir.string());
  const auto at = [](const RgbImage& im, int x, int y, int c) {
    return int(im.pixels[(static_cast<size_t>(y) * im.width + x) * 3 + c]);
  };
  int smooth = 0, smooth_same = 0, edges = 0, edges_blended = 0;
  for (int y = 1; y + 1 < a.height; ++y) {
    for (int x = 1; x + 1 < a.width; ++x) {
      int lo = 255, hi = 0;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          lo = std::min(lo, at(b, x + dx, y + dy, 1));
          hi = std::max(hi, at(b, x + dx, y + dy, 1));
        }
      }
      const int diff = std::abs(at(a, x, y, 1) - at(b, x, y, 1));
      if (hi - lo < 6) {
        ++smooth;
        smooth_same += diff <= 2;
      } else if (hi - lo > 40) {
        ++edges;
        edges_blended += diff > 8;
      }
    }
  }
  ASSERT_GT(edges, 200) << "the face's outline";
  EXPECT_GT(static_cast<double>(smooth_same) / smooth, 0.995);
  EXPECT_GT(static_cast<double>(edges_blended) / edges, 0.08);  // ~1 in 3 straddles the edge
  RecordProperty("edge_pixels_blended_by_msaa",
                 std::to_string(edges_blended) + " of " + std::to_string(edges));
}

}  // namespace
}  // namespace speechface::render
