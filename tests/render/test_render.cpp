// Rendering under a display (Xvfb + Mesa in CI): pictures of the face.
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <array>

#include "render/face_model.h"
#include "render/face_renderer.h"
#include "render/fap_deformer.h"
#include "render/lip_faps.h"
#include "render/offscreen.h"
#include "render/window_region.h"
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

// The panel's face view: the face drawn into a rectangle of a framebuffer that
// holds something else, straight in or through a multisampled scene resolved
// there. Outside the rectangle nothing changes; inside, the two agree but at
// the face's edges.
TEST(Render, TheFaceGoesIntoItsRectangleOfTheFramebuffer) {
  constexpr int kW = 400, kH = 300, kX = 120, kY = 40, kRw = 160, kRh = 184;
  const FaceModel m = make_default_face();
  const float bg[3] = {0.2f, 0.2f, 0.25f};
  auto shot = [&](Antialiasing a) {
    OffscreenContext ctx(kW, kH, Antialiasing::kNone);
    ctx.begin();
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);  // the rest of the window: green
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    FaceRenderer r(m, test::assets_dir() / "shaders");
    WindowRegionTarget target(a);
    FaceView view;
    target.begin(kX, kY, kRw, kRh, view);
    r.draw(view, bg);
    target.end();
    return ctx.finish();
  };
  RgbImage plain, msaa;
  try {
    plain = shot(Antialiasing::kNone);
    msaa = shot(Antialiasing::kMultisample4);
  } catch (const std::exception& e) {
    GTEST_SKIP() << e.what();
  }
  const auto dir = test::fresh_temp_dir("render-region");
  write_png(dir / "straight.png", plain);
  write_png(dir / "multisampled.png", msaa);
  RecordProperty("pictures", dir.string());
  const auto px = [](const RgbImage& im, int x, int y_up) {  // y from the bottom, as GL's
    const size_t i = (static_cast<size_t>(im.height - 1 - y_up) * im.width + x) * 3;
    return std::array<int, 3>{im.pixels[i], im.pixels[i + 1], im.pixels[i + 2]};
  };
  int outside_green = 0, outside = 0, inside_same = 0, inside = 0, skin = 0;
  for (const RgbImage* im : {&plain, &msaa}) {
    for (int y = 0; y < kH; y += 2) {
      for (int x = 0; x < kW; x += 2) {
        const bool in = x >= kX && x < kX + kRw && y >= kY && y < kY + kRh;
        const auto p = px(*im, x, y);
        if (!in) {
          ++outside;
          outside_green += p == std::array<int, 3>{0, 255, 0};
        } else if (im == &msaa) {
          ++inside;
          const auto q = px(plain, x, y);
          inside_same += std::abs(p[1] - q[1]) <= 2;
          skin += p[0] > 120 && p[0] > p[1] && p[1] > p[2];
        }
      }
    }
  }
  EXPECT_EQ(outside_green, outside) << "the face left its rectangle";
  EXPECT_GT(static_cast<double>(inside_same) / inside, 0.9) << "the two ways agree inside";
  EXPECT_GT(static_cast<double>(skin) / inside, 0.2) << "the face is in its rectangle";
  // The corners of the rectangle are the face view's own background.
  for (const RgbImage* im : {&plain, &msaa}) {
    for (const auto& [x, y] : {std::pair{kX + 1, kY + 1}, std::pair{kX + kRw - 2, kY + kRh - 2}}) {
      const auto p = px(*im, x, y);
      EXPECT_NEAR(p[0], 51, 2);
      EXPECT_NEAR(p[2], 64, 2);
    }
  }
}

}  // namespace
}  // namespace speechface::render
