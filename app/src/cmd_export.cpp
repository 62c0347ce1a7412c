// speechface export DIR --out OUTDIR [--video]
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "capture/take.h"
#include "commands.h"
#include "image_file.h"

namespace speechface::app {
namespace {

struct ExportArgs {
  std::string dir;
  std::string out;
  bool video = false;
};

void run_export(const ExportArgs& a) {
  capture::TakeReader take(a.dir);
  const std::filesystem::path out = a.out;
  std::filesystem::create_directories(out);
  std::filesystem::copy_file(std::filesystem::path(a.dir) / "audio.wav", out / "audio.wav",
                             std::filesystem::copy_options::overwrite_existing);
  for (size_t c = 0; c < take.info().cameras.size(); ++c) {
    const auto cam_dir = out / ("cam" + std::to_string(c));
    std::filesystem::create_directories(cam_dir);
    capture::FrameRecord rec;
    capture::Image img;
    int64_t n = 0;
    while (take.next_frame(static_cast<int>(c), rec, img)) {
      char name[32];
      std::snprintf(name, sizeof name, "%06lld.png", static_cast<long long>(rec.video_index));
      write_image_png(cam_dir / name, img);
      ++n;
    }
    std::printf("camera %zu: %lld frames -> %s/\n", c, static_cast<long long>(n), cam_dir.c_str());
    if (a.video) {
      const std::string cmd =
          "ffmpeg -loglevel error -y -framerate " + std::to_string(take.info().cameras[c].fps) +
          " -i '" + (cam_dir / "%06d.png").string() + "' -i '" + (out / "audio.wav").string() +
          "' -c:v libx264 -pix_fmt yuv420p -c:a aac '" +
          (out / ("cam" + std::to_string(c) + ".mp4")).string() + "'";
      if (std::system(cmd.c_str()) != 0) {
        throw std::runtime_error("ffmpeg could not make the video (is ffmpeg installed?)");
      }
      std::printf("camera %zu: video with audio -> %s\n", c,
                  (out / ("cam" + std::to_string(c) + ".mp4")).c_str());
    }
  }
  std::printf("audio -> %s\n", (out / "audio.wav").c_str());
}

}  // namespace

void register_export(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* c = app.add_subcommand(
      "export",
      "A take for other tools: audio.wav and PNG frames per camera, or videos with --video.\n"
      "Example: speechface export takes/t1 --out t1-export --video");
  c->add_option("dir", args->dir, "Take directory")->required();
  c->add_option("--out", args->out, "Output directory")->required();
  c->add_flag("--video", args->video,
              "Also an H.264 video per camera with the audio (needs ffmpeg)");
  c->callback([args] { run_export(*args); });
}

}  // namespace speechface::app
