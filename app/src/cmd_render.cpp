// speechface render FAPFILE [--audio WAV] --out DIR|FILE.mkv|FILE.mp4
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "assets.h"
#include "commands.h"
#include "face_setup.h"
#include "render/face_renderer.h"
#include "render/fap_deformer.h"
#include "render/fap_file.h"
#include "render/offscreen.h"

namespace speechface::app {
namespace {

struct RenderArgs {
  std::string fap;
  std::string audio;
  std::string out;
  int width = 1280;
  int height = 720;
  float yaw = 0;
  FaceChoice face;
};

void run_render(const RenderArgs& a) {
  const render::FapSequence seq = render::read_fap_file(a.fap);
  const render::FaceModel face = load_face(a.face);
  render::OffscreenContext ctx(a.width, a.height);
  render::FaceRenderer renderer(face, asset_path("shaders"));
  const render::FapDeformer deformer(face);
  render::FaceView view;
  view.width = a.width;
  view.height = a.height;
  view.yaw_deg = a.yaw;
  const float bg[3] = {0.16f, 0.18f, 0.22f};
  const std::filesystem::path out = a.out;
  const std::string ext = out.extension().string();
  const bool video = ext == ".mkv" || ext == ".mp4" || ext == ".mov";
  std::FILE* pipe = nullptr;
  if (video) {
    std::string cmd = "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " +
                      std::to_string(a.width) + "x" + std::to_string(a.height) + " -r " +
                      std::to_string(seq.fps) + " -i - ";
    if (!a.audio.empty()) cmd += "-i '" + a.audio + "' -c:a aac -shortest ";
    cmd += "-c:v libx264 -pix_fmt yuv420p '" + out.string() + "'";
    pipe = popen(cmd.c_str(), "w");
    if (!pipe)
      throw std::runtime_error(
          "cannot run ffmpeg; install it or give --out a directory for PNG frames");
  } else {
    std::filesystem::create_directories(out);
  }
  std::vector<glm::vec3> positions;
  for (size_t k = 0; k < seq.frames.size(); ++k) {
    deformer.apply(seq.frames[k], positions);
    renderer.update(positions);
    ctx.begin();
    renderer.draw(view, bg);
    const render::RgbImage img = ctx.finish();
    if (pipe) {
      if (std::fwrite(img.pixels.data(), 1, img.pixels.size(), pipe) != img.pixels.size()) {
        pclose(pipe);
        throw std::runtime_error("ffmpeg stopped taking frames (see its message above)");
      }
    } else {
      char name[32];
      std::snprintf(name, sizeof name, "%06zu.png", k);
      render::write_png(out / name, img);
    }
  }
  if (pipe && pclose(pipe) != 0) throw std::runtime_error("ffmpeg failed to make " + out.string());
  std::printf("%s: %zu frames at %g fps -> %s%s\n", a.fap.c_str(), seq.frames.size(), seq.fps,
              out.c_str(), video ? (a.audio.empty() ? "" : " (with the audio)") : "/");
  if (!video && !a.audio.empty())
    std::printf("(the audio goes with a video output: --out FILE.mkv)\n");
}

}  // namespace

void register_render(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* c =
      app.add_subcommand("render",
                         "Render a FAP file with the face to PNG frames, or to a video with its "
                         "audio (needs ffmpeg) (§3.4).\n"
                         "Example: speechface render new.fap --audio new.wav --out new.mkv");
  c->add_option("fap", args->fap, "MPEG-4 FAP file (ASCII)")->required()->check(CLI::ExistingFile);
  c->add_option("--audio", args->audio, "WAV to put with the video")->check(CLI::ExistingFile);
  c->add_option("--out", args->out, "A directory for PNG frames, or FILE.mkv / FILE.mp4")
      ->required();
  c->add_option("--width", args->width, "Image width")
      ->check(CLI::Range(64, 7680))
      ->capture_default_str();
  c->add_option("--height", args->height, "Image height")
      ->check(CLI::Range(64, 4320))
      ->capture_default_str();
  c->add_option("--yaw", args->yaw, "Turn the view about the head, degrees")->capture_default_str();
  c->add_option("--mesh", args->face.mesh,
                "An external face mesh (PLY or OBJ) instead of the built-in head")
      ->check(CLI::ExistingFile);
  c->add_option("--fdp-map", args->face.fdp_map,
                "Its feature points: fdp,vertex or fdp,face,b0,b1,b2");
  c->add_option("--landmarks", args->face.landmarks,
                "Or its 68 landmarks: landmark face b0 b1 b2 (FLAME)");
  c->add_option("--mesh-scale", args->face.scale, "Mesh units to mm (1000 for metres)")
      ->capture_default_str();
  c->callback([args] { run_render(*args); });
}

}  // namespace speechface::app
