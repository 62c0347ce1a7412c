// A take on disk: one recording of one sentence (issue: capture).
//
//   take.json         speaker, sentence, repetition, devices, calibration file,
//                     start time, status ("recording", "complete", "stopped: <why>")
//   cam<N>.mkv        camera N, lossless (FFVHuff or FFV1 in Matroska; ffprobe opens it)
//   audio.wav         the microphone, 16-bit PCM, exactly the samples received
//   frames.csv        per frame: camera,sequence,t_ns,device_t_ns,status,video_index,crc32
//                     (crc32 of the pixels: damage in a video is found, whatever the codec)
//   audio_chunks.csv  per audio chunk: first_sample,t_ns,count,wav_offset
//   slots.csv         per AV-ring slot: slot,t_ns,seq0,seq1,audio_first,audio_count
//   gaps.csv          every loss: kind,device,from_t_ns,to_t_ns,count,reason
//   counters.csv      device counters at the end: device,name,value
//
// Crash-safe: the index files and the WAV header are flushed about once a
// second and the videos close a cluster every second, so after kill -9 at most
// the last second is lost and the take still opens (status stays "recording").
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "capture/frame.h"

namespace speechface::capture {

struct CameraDescription {
  std::string id;  // "virtual:0", "aravis:Fake_1", "v4l2:/dev/video0", "replay:DIR/cam0"
  int width = 0;
  int height = 0;
  PixelFormat format = PixelFormat::kInvalid;
  double fps = 60.0;  // §3: 60 frames per second
};

struct MicrophoneDescription {
  std::string id;              // "alsa:default", "virtual:speaker", ...
  int sample_rate_hz = 16000;  // §3.1
};

struct TakeInfo {
  std::string speaker;
  std::string sentence;
  int repetition = 0;
  bool neutral = false;  // a neutral-face take
  std::string calibration_file;
  std::string start_time_utc;
  std::vector<CameraDescription> cameras;
  MicrophoneDescription microphone;
  std::string video_codec = "ffvhuff";  // ffvhuff or ffv1
  std::string status = "recording";
};

enum class GapKind : int {
  kInvalid = 0,
  kCameraFrames = 1,     // frames the camera's sequence numbers say were never delivered
  kIncompleteFrame = 2,  // a frame arrived damaged (lost packets) and was not kept as good
  kAudioSamples = 3,     // samples lost in an overrun or suspend
  kRingOverrun = 4,      // slots the recorder could not keep up with
  kDeviceEnded = 5,      // a device stopped delivering
  kUnpaired = 6,         // a frame without a partner from the other camera
  kLateFrame = 7,        // a frame that came after its slot had gone out without it; not kept
};
std::string_view to_string(GapKind k);
GapKind parse_gap_kind(std::string_view s);

struct Gap {
  GapKind kind = GapKind::kInvalid;
  int device = -1;  // camera index, or -1 for the microphone
  int64_t from_t_ns = 0;
  int64_t to_t_ns = 0;
  int64_t count = 0;  // frames or samples
  std::string reason;
};

struct FrameRecord {
  int camera = 0;
  uint64_t sequence = 0;
  int64_t t_ns = 0;
  int64_t device_t_ns = -1;
  FrameStatus status = FrameStatus::kInvalid;
  int64_t video_index = -1;  // frame number in cam<N>.mkv, -1 when no pixels were kept
  uint32_t crc32 = 0;        // of the kept pixels
};

struct AudioChunkRecord {
  int64_t first_sample = 0;  // the device's sample counter
  int64_t t_ns = 0;          // capture time of the first sample
  int64_t count = 0;
  int64_t wav_offset = 0;  // where the chunk starts in audio.wav
};

struct SlotRecord {
  int64_t slot = 0;
  int64_t t_ns = 0;
  int64_t sequence[2] = {-1, -1};  // the frame pair; -1 where a camera had none
  int64_t audio_first = 0;         // device sample index of the slot's 1/60 s
  int64_t audio_count = 0;
};

struct DeviceCounter {
  std::string device;
  std::string name;
  uint64_t value = 0;
};

// Writes a take. Construction creates the directory (which must not exist or
// be empty) and take.json. write_frame() may be called concurrently for
// different cameras; everything else from one thread. Every method throws on
// an I/O error with a message that names the file and says when the disk is
// full; what was written before stays valid.
class TakeWriter {
 public:
  TakeWriter(const std::filesystem::path& dir, const TakeInfo& info);
  ~TakeWriter();
  TakeWriter(const TakeWriter&) = delete;
  TakeWriter& operator=(const TakeWriter&) = delete;

  const std::filesystem::path& dir() const;
  // Keeps the pixels of an kOk frame; every frame gets its index row.
  void write_frame(const Frame& frame);
  void write_audio(int64_t first_sample, int64_t t_ns, std::span<const int16_t> samples);
  void write_slot(const SlotRecord& slot);
  void write_gap(const Gap& gap);
  // Flushes the index files, the WAV header and the videos (about once a second).
  void flush();
  // Closes every file, writes the counters and the final status.
  void finish(const std::string& status, const std::vector<DeviceCounter>& counters);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct CameraSummary {
  std::string id;
  int64_t frames = 0;                        // kept as good
  int64_t missing = 0;                       // never arrived or arrived damaged
  std::vector<std::string> missing_reasons;  // one line per gap
};

struct TakeSummary {
  TakeInfo info;
  std::vector<CameraSummary> cameras;
  int64_t slots = 0;
  int64_t pairs = 0;  // slots with both frames
  int64_t audio_samples = 0;
  int64_t audio_gaps = 0;
  int64_t audio_lost_samples = 0;
  double audio_drift_ppm = 0;  // audio clock against the capture clock
  double duration_s = 0;
  std::vector<Gap> gaps;
  std::vector<DeviceCounter> counters;
};

// Reads a take. Every malformed or truncated file gets an error naming it
// (a last line cut by a crash is ignored, as the crash-safety promise allows).
class TakeReader {
 public:
  explicit TakeReader(const std::filesystem::path& dir);
  ~TakeReader();
  TakeReader(TakeReader&&) noexcept;

  const TakeInfo& info() const;
  const std::vector<FrameRecord>& frames() const;
  const std::vector<AudioChunkRecord>& audio_chunks() const;
  const std::vector<SlotRecord>& slots() const;
  const std::vector<Gap>& gaps() const;
  const std::vector<DeviceCounter>& counters() const;
  // All of audio.wav (16-bit samples, the microphone's rate).
  std::vector<int16_t> audio() const;
  TakeSummary summarize() const;

  // Sequential decoding of one camera's kept frames, in order: the record and
  // the pixels. False at the end.
  bool next_frame(int camera, FrameRecord& record, Image& image);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace speechface::capture
