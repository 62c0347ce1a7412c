#include <sndfile.h>
#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "capture/line_file.h"
#include "capture/take.h"
#include "take_json.h"
#include "video_file.h"

namespace speechface::capture {

struct TakeWriter::Impl {
  std::filesystem::path dir;
  TakeInfo info;
  std::vector<std::unique_ptr<detail::VideoWriter>> videos;
  std::mutex index_mutex;  // frames.csv is shared by the cameras' writers
  std::unique_ptr<LineFile> frames, chunks, slots, gaps;
  SNDFILE* wav = nullptr;
  int64_t wav_samples = 0;
  bool finished = false;
};

TakeWriter::TakeWriter(const std::filesystem::path& dir, const TakeInfo& info)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.dir = dir;
  s.info = info;
  if (std::filesystem::exists(dir) && !std::filesystem::is_empty(dir)) {
    throw std::runtime_error(dir.string() + ": already holds files; record into a new directory");
  }
  std::filesystem::create_directories(dir);
  if (info.cameras.empty()) throw std::invalid_argument("a take needs at least one camera");
  detail::write_take_json(dir / "take.json", info);
  for (size_t c = 0; c < info.cameras.size(); ++c) {
    const CameraDescription& cam = info.cameras[c];
    s.videos.push_back(std::make_unique<detail::VideoWriter>(
        dir / ("cam" + std::to_string(c) + ".mkv"), cam.width, cam.height, cam.format,
        static_cast<int>(std::lround(cam.fps)), detail::parse_video_codec(info.video_codec)));
  }
  s.frames = std::make_unique<LineFile>(
      dir / "frames.csv", "camera,sequence,t_ns,device_t_ns,status,video_index,crc32");
  s.chunks =
      std::make_unique<LineFile>(dir / "audio_chunks.csv", "first_sample,t_ns,count,wav_offset");
  s.slots =
      std::make_unique<LineFile>(dir / "slots.csv", "slot,t_ns,seq0,seq1,audio_first,audio_count");
  s.gaps =
      std::make_unique<LineFile>(dir / "gaps.csv", "kind,device,from_t_ns,to_t_ns,count,reason");
  SF_INFO sf{};
  sf.samplerate = info.microphone.sample_rate_hz;
  sf.channels = 1;
  sf.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  s.wav = sf_open((dir / "audio.wav").c_str(), SFM_WRITE, &sf);
  if (!s.wav)
    throw std::runtime_error((dir / "audio.wav").string() + ": cannot create (" +
                             sf_strerror(nullptr) + ")");
}

TakeWriter::~TakeWriter() {
  if (impl_->wav) sf_close(impl_->wav);
}

const std::filesystem::path& TakeWriter::dir() const {
  return impl_->dir;
}

void TakeWriter::write_frame(const Frame& frame) {
  Impl& s = *impl_;
  const int c = frame.info.camera;
  if (c < 0 || static_cast<size_t>(c) >= s.videos.size()) {
    throw std::invalid_argument("take: frame from camera " + std::to_string(c) +
                                " not in the take");
  }
  int64_t video_index = -1;
  unsigned long crc = 0;
  if (frame.info.status == FrameStatus::kOk) {
    s.videos[static_cast<size_t>(c)]->write(frame.image);  // each camera's own writer
    video_index = s.videos[static_cast<size_t>(c)]->frames_written() - 1;
    crc = crc32(0L, frame.image.pixels.data(), static_cast<uInt>(frame.image.pixels.size()));
  }
  std::lock_guard lock(s.index_mutex);
  s.frames->line(
      "%d,%llu,%lld,%lld,%s,%lld,%lu", c, static_cast<unsigned long long>(frame.info.sequence),
      static_cast<long long>(frame.info.t_ns), static_cast<long long>(frame.info.device_t_ns),
      std::string(to_string(frame.info.status)).c_str(), static_cast<long long>(video_index), crc);
}

void TakeWriter::write_audio(int64_t first_sample, int64_t t_ns, std::span<const int16_t> samples) {
  Impl& s = *impl_;
  const auto n = static_cast<sf_count_t>(samples.size());
  if (sf_writef_short(s.wav, samples.data(), n) != n) {
    throw std::runtime_error((s.dir / "audio.wav").string() + ": writing failed (" +
                             sf_strerror(s.wav) + "); is the disk full?");
  }
  s.chunks->line("%lld,%lld,%lld,%lld", static_cast<long long>(first_sample),
                 static_cast<long long>(t_ns), static_cast<long long>(n),
                 static_cast<long long>(s.wav_samples));
  s.wav_samples += n;
}

void TakeWriter::write_slot(const SlotRecord& r) {
  impl_->slots->line("%lld,%lld,%lld,%lld,%lld,%lld", static_cast<long long>(r.slot),
                     static_cast<long long>(r.t_ns), static_cast<long long>(r.sequence[0]),
                     static_cast<long long>(r.sequence[1]), static_cast<long long>(r.audio_first),
                     static_cast<long long>(r.audio_count));
}

void TakeWriter::write_gap(const Gap& g) {
  std::string reason = g.reason;
  for (char& ch : reason) {
    if (ch == ',' || ch == '\n') ch = ';';
  }
  impl_->gaps->line("%s,%d,%lld,%lld,%lld,%s", std::string(to_string(g.kind)).c_str(), g.device,
                    static_cast<long long>(g.from_t_ns), static_cast<long long>(g.to_t_ns),
                    static_cast<long long>(g.count), reason.c_str());
}

void TakeWriter::flush() {
  Impl& s = *impl_;
  {
    std::lock_guard lock(s.index_mutex);
    s.frames->flush();
  }
  s.chunks->flush();
  s.slots->flush();
  s.gaps->flush();
  sf_command(s.wav, SFC_UPDATE_HEADER_NOW, nullptr, 0);
  if (sf_error(s.wav) != SF_ERR_NO_ERROR) {
    throw std::runtime_error((s.dir / "audio.wav").string() + ": " + sf_strerror(s.wav));
  }
  for (auto& v : s.videos) v->flush();
}

void TakeWriter::finish(const std::string& status, const std::vector<DeviceCounter>& counters) {
  Impl& s = *impl_;
  if (s.finished) return;
  s.finished = true;
  std::string first_error;
  auto attempt = [&](auto&& step) {
    try {
      step();
    } catch (const std::exception& e) {
      if (first_error.empty()) first_error = e.what();
    }
  };
  for (auto& v : s.videos) attempt([&] { v->close(); });
  attempt([&] {
    s.frames->close();
    s.chunks->close();
    s.slots->close();
    s.gaps->close();
  });
  attempt([&] {
    const int r = sf_close(s.wav);
    s.wav = nullptr;
    if (r != 0) throw std::runtime_error((s.dir / "audio.wav").string() + ": closing failed");
  });
  attempt([&] {
    LineFile f(s.dir / "counters.csv", "device,name,value");
    for (const auto& c : counters) {
      f.line("%s,%s,%llu", c.device.c_str(), c.name.c_str(),
             static_cast<unsigned long long>(c.value));
    }
    f.close();
  });
  s.info.status = first_error.empty() ? status : status + "; " + first_error;
  attempt([&] { detail::write_take_json(s.dir / "take.json", s.info); });
  if (!first_error.empty()) throw std::runtime_error(first_error);
}

}  // namespace speechface::capture
