#include <sndfile.h>
#include <zlib.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "capture/csv.h"
#include "capture/take.h"
#include "take_json.h"
#include "video_file.h"

namespace speechface::capture {

std::string_view to_string(GapKind k) {
  switch (k) {
    case GapKind::kCameraFrames:
      return "camera_frames";
    case GapKind::kIncompleteFrame:
      return "incomplete_frame";
    case GapKind::kAudioSamples:
      return "audio_samples";
    case GapKind::kRingOverrun:
      return "ring_overrun";
    case GapKind::kDeviceEnded:
      return "device_ended";
    case GapKind::kUnpaired:
      return "unpaired";
    case GapKind::kLateFrame:
      return "late_frame";
    default:
      return "invalid";
  }
}

GapKind parse_gap_kind(std::string_view s) {
  for (GapKind k :
       {GapKind::kCameraFrames, GapKind::kIncompleteFrame, GapKind::kAudioSamples,
        GapKind::kRingOverrun, GapKind::kDeviceEnded, GapKind::kUnpaired, GapKind::kLateFrame}) {
    if (to_string(k) == s) return k;
  }
  return GapKind::kInvalid;
}

namespace {

// A take's CSV; a last line without its newline (cut by a crash) is dropped.
CsvTable read_index(const std::filesystem::path& path, const char* required_header) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": missing from the take");
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  if (!text.empty() && text.back() != '\n')
    text.erase(text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1);
  CsvTable t = parse_csv(text.empty() ? std::string(required_header) + "\n" : text, path);
  std::string header;
  for (size_t i = 0; i < t.header.size(); ++i) header += (i ? "," : "") + t.header[i];
  if (header != required_header) {
    throw std::runtime_error(path.string() + ": header is '" + header + "', expected '" +
                             required_header + "'");
  }
  return t;
}

FrameStatus parse_status(const CsvTable& t, size_t r, int c) {
  const std::string& s = t.rows[r][static_cast<size_t>(c)];
  for (FrameStatus f :
       {FrameStatus::kOk, FrameStatus::kIncomplete, FrameStatus::kMissing, FrameStatus::kEnded}) {
    if (to_string(f) == s) return f;
  }
  throw std::runtime_error(t.where(r) + "unknown frame status '" + s + "'");
}

}  // namespace

struct TakeReader::Impl {
  std::filesystem::path dir;
  TakeInfo info;
  std::vector<FrameRecord> frames;
  std::vector<AudioChunkRecord> chunks;
  std::vector<SlotRecord> slots;
  std::vector<Gap> gaps;
  std::vector<DeviceCounter> counters;
  std::map<int, std::unique_ptr<detail::VideoReader>> videos;
  std::map<int, size_t> cursor;  // next index into `frames` per camera
};

TakeReader::TakeReader(const std::filesystem::path& dir) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.dir = dir;
  if (!std::filesystem::is_directory(dir)) {
    throw std::runtime_error(dir.string() +
                             ": not a take directory (record one with `speechface record`)");
  }
  s.info = detail::read_take_json(dir / "take.json");
  const CsvTable f =
      read_index(dir / "frames.csv", "camera,sequence,t_ns,device_t_ns,status,video_index,crc32");
  for (size_t r = 0; r < f.rows.size(); ++r) {
    FrameRecord fr;
    fr.camera = static_cast<int>(f.integer(r, 0));
    if (fr.camera < 0 || static_cast<size_t>(fr.camera) >= s.info.cameras.size()) {
      throw std::runtime_error(f.where(r) + "camera " + std::to_string(fr.camera) +
                               " is not in take.json");
    }
    fr.sequence = static_cast<uint64_t>(f.integer(r, 1));
    fr.t_ns = f.integer(r, 2);
    fr.device_t_ns = f.integer(r, 3);
    fr.status = parse_status(f, r, 4);
    fr.video_index = f.integer(r, 5);
    fr.crc32 = static_cast<uint32_t>(f.integer(r, 6));
    s.frames.push_back(fr);
  }
  const CsvTable a = read_index(dir / "audio_chunks.csv", "first_sample,t_ns,count,wav_offset");
  for (size_t r = 0; r < a.rows.size(); ++r) {
    s.chunks.push_back({a.integer(r, 0), a.integer(r, 1), a.integer(r, 2), a.integer(r, 3)});
  }
  const CsvTable sl = read_index(dir / "slots.csv", "slot,t_ns,seq0,seq1,audio_first,audio_count");
  for (size_t r = 0; r < sl.rows.size(); ++r) {
    SlotRecord rec;
    rec.slot = sl.integer(r, 0);
    rec.t_ns = sl.integer(r, 1);
    rec.sequence[0] = sl.integer(r, 2);
    rec.sequence[1] = sl.integer(r, 3);
    rec.audio_first = sl.integer(r, 4);
    rec.audio_count = sl.integer(r, 5);
    s.slots.push_back(rec);
  }
  const CsvTable g = read_index(dir / "gaps.csv", "kind,device,from_t_ns,to_t_ns,count,reason");
  for (size_t r = 0; r < g.rows.size(); ++r) {
    Gap gap;
    gap.kind = parse_gap_kind(g.rows[r][0]);
    if (gap.kind == GapKind::kInvalid)
      throw std::runtime_error(g.where(r) + "unknown gap kind '" + g.rows[r][0] + "'");
    gap.device = static_cast<int>(g.integer(r, 1));
    gap.from_t_ns = g.integer(r, 2);
    gap.to_t_ns = g.integer(r, 3);
    gap.count = g.integer(r, 4);
    gap.reason = g.rows[r][5];
    s.gaps.push_back(gap);
  }
  if (std::filesystem::exists(dir / "counters.csv")) {
    const CsvTable c = read_index(dir / "counters.csv", "device,name,value");
    for (size_t r = 0; r < c.rows.size(); ++r) {
      s.counters.push_back({c.rows[r][0], c.rows[r][1], static_cast<uint64_t>(c.integer(r, 2))});
    }
  }
}

TakeReader::~TakeReader() = default;
TakeReader::TakeReader(TakeReader&&) noexcept = default;

const TakeInfo& TakeReader::info() const {
  return impl_->info;
}
const std::vector<FrameRecord>& TakeReader::frames() const {
  return impl_->frames;
}
const std::vector<AudioChunkRecord>& TakeReader::audio_chunks() const {
  return impl_->chunks;
}
const std::vector<SlotRecord>& TakeReader::slots() const {
  return impl_->slots;
}
const std::vector<Gap>& TakeReader::gaps() const {
  return impl_->gaps;
}
const std::vector<DeviceCounter>& TakeReader::counters() const {
  return impl_->counters;
}

std::vector<int16_t> TakeReader::audio() const {
  const auto path = impl_->dir / "audio.wav";
  SF_INFO sf{};
  SNDFILE* f = sf_open(path.c_str(), SFM_READ, &sf);
  if (!f) throw std::runtime_error(path.string() + ": not readable (" + sf_strerror(nullptr) + ")");
  if (sf.channels != 1) {
    sf_close(f);
    throw std::runtime_error(path.string() + ": expected one channel");
  }
  std::vector<int16_t> out(static_cast<size_t>(sf.frames));
  const sf_count_t got = sf_readf_short(f, out.data(), sf.frames);
  sf_close(f);
  out.resize(static_cast<size_t>(std::max<sf_count_t>(0, got)));
  return out;
}

bool TakeReader::next_frame(int camera, FrameRecord& record, Image& image) {
  Impl& s = *impl_;
  if (camera < 0 || static_cast<size_t>(camera) >= s.info.cameras.size()) {
    throw std::out_of_range("take has no camera " + std::to_string(camera));
  }
  size_t& i = s.cursor[camera];
  auto kept_from = [&](size_t from) {
    for (size_t j = from; j < s.frames.size(); ++j) {
      if (s.frames[j].camera == camera && s.frames[j].video_index >= 0) return true;
    }
    return false;
  };
  if (!kept_from(i)) return false;  // nothing (more) was kept for this camera
  auto& video = s.videos[camera];
  if (!video) {
    video =
        std::make_unique<detail::VideoReader>(s.dir / ("cam" + std::to_string(camera) + ".mkv"));
    const CameraDescription& d = s.info.cameras[static_cast<size_t>(camera)];
    if (video->width() != d.width || video->height() != d.height || video->format() != d.format) {
      throw std::runtime_error((s.dir / ("cam" + std::to_string(camera) + ".mkv")).string() +
                               ": size or format differs from take.json");
    }
  }
  for (; i < s.frames.size(); ++i) {
    const FrameRecord& r = s.frames[i];
    if (r.camera != camera || r.video_index < 0) continue;
    if (r.video_index != video->frames_read()) {
      throw std::runtime_error(
          (s.dir / "frames.csv").string() + ": camera " + std::to_string(camera) +
          " frame index out of order at video frame " + std::to_string(r.video_index));
    }
    if (!video->read(image)) return false;  // the video ends early (a crash): stop there
    const auto crc = static_cast<uint32_t>(
        crc32(0L, image.pixels.data(), static_cast<uInt>(image.pixels.size())));
    if (crc != r.crc32) {
      throw std::runtime_error((s.dir / ("cam" + std::to_string(camera) + ".mkv")).string() +
                               ": frame " + std::to_string(r.video_index) +
                               " is damaged (its checksum does not match "
                               "frames.csv)");
    }
    record = r;
    ++i;
    return true;
  }
  return false;
}

TakeSummary TakeReader::summarize() const {
  const Impl& s = *impl_;
  TakeSummary t;
  t.info = s.info;
  t.cameras.resize(s.info.cameras.size());
  for (size_t c = 0; c < t.cameras.size(); ++c) t.cameras[c].id = s.info.cameras[c].id;
  int64_t first_t = 0, last_t = 0;
  for (const FrameRecord& r : s.frames) {
    CameraSummary& c = t.cameras[static_cast<size_t>(r.camera)];
    if (r.status == FrameStatus::kOk && r.video_index >= 0) ++c.frames;
    if (first_t == 0 || r.t_ns < first_t) first_t = r.t_ns;
    last_t = std::max(last_t, r.t_ns);
  }
  t.duration_s = last_t > first_t ? static_cast<double>(last_t - first_t) / 1e9 : 0.0;
  for (const Gap& g : s.gaps) {
    if (g.device >= 0 && static_cast<size_t>(g.device) < t.cameras.size() &&
        (g.kind == GapKind::kCameraFrames || g.kind == GapKind::kIncompleteFrame ||
         g.kind == GapKind::kRingOverrun || g.kind == GapKind::kLateFrame)) {
      CameraSummary& c = t.cameras[static_cast<size_t>(g.device)];
      c.missing += g.count;
      c.missing_reasons.push_back(std::to_string(g.count) + " " + std::string(to_string(g.kind)) +
                                  ": " + g.reason);
    }
    if (g.kind == GapKind::kAudioSamples) {
      ++t.audio_gaps;
      t.audio_lost_samples += g.count;
    }
  }
  t.slots = static_cast<int64_t>(s.slots.size());
  for (const SlotRecord& r : s.slots) t.pairs += (r.sequence[0] >= 0 && r.sequence[1] >= 0);
  for (const AudioChunkRecord& a : s.chunks) t.audio_samples += a.count;
  // Drift: least-squares slope of slot time against sample index, against the
  // nominal rate. A slot's audio ends where the slot does (it starts where the
  // previous one ended, which lies further back after frames were skipped), so
  // the end sample is the one tied to the slot's time.
  if (s.chunks.size() >= 10) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    const auto end_of = [](const AudioChunkRecord& a) {
      return static_cast<double>(a.first_sample + a.count);
    };
    const double x0 = end_of(s.chunks.front());
    const double y0 = static_cast<double>(s.chunks.front().t_ns);
    for (const AudioChunkRecord& a : s.chunks) {
      const double x = end_of(a) - x0, y = static_cast<double>(a.t_ns) - y0;
      n += 1;
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
    }
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);  // ns per sample
    const double nominal = 1e9 / s.info.microphone.sample_rate_hz;
    t.audio_drift_ppm = (nominal / slope - 1.0) * 1e6;  // > 0: the audio clock runs fast
  }
  t.gaps = s.gaps;
  t.counters = s.counters;
  return t;
}

}  // namespace speechface::capture
