#include "capture_session.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "audio/level_meter.h"
#include "background_thread.h"
#include "thread_name.h"

namespace speechface::app {

using namespace std::chrono_literals;

CaptureSession::CaptureSession(std::vector<std::unique_ptr<capture::Camera>> cameras,
                               std::unique_ptr<capture::Microphone> microphone,
                               const SessionOptions& options)
    : cameras_(std::move(cameras)), microphone_(std::move(microphone)), options_(options) {
  if (cameras_.empty() || cameras_.size() > 2) {
    throw std::invalid_argument("a session takes one or two cameras");
  }
  for (size_t c = 0; c < cameras_.size(); ++c)
    camera_state_.push_back(std::make_unique<DeviceState>());
}

CaptureSession::~CaptureSession() {
  try {
    if (recording_) stop_recording();
  } catch (...) {
  }
  stop();
}

double CaptureSession::video_kept_s() const {
  if (!ring_ || descriptions_.empty() || descriptions_.front().fps <= 0)
    return options_.ring_seconds;
  return static_cast<double>(ring_->capacity()) / descriptions_.front().fps;
}

std::vector<capture::CameraDescription> CaptureSession::camera_descriptions() const {
  return descriptions_;
}

capture::MicrophoneDescription CaptureSession::microphone_description() const {
  return microphone_ ? microphone_->description() : capture::MicrophoneDescription{"none", 16000};
}

void CaptureSession::start() {
  if (running_) return;
  for (auto& cam : cameras_) cam->start();
  if (microphone_) microphone_->start();
  descriptions_.clear();
  for (auto& cam : cameras_) descriptions_.push_back(cam->description());
  // Every buffer is sized now, once.
  for (size_t c = 0; c < cameras_.size(); ++c) {
    const auto& d = descriptions_[c];
    prototype_.frames[c].image = capture::Image(d.width, d.height, d.format);
    capture::Frame f;
    f.image = prototype_.frames[c].image;
    frame_queues_.push_back(
        std::make_unique<capture::SpscQueue<capture::Frame>>(options_.camera_queue, f));
  }
  const int rate = microphone_ ? microphone_->description().sample_rate_hz : 16000;
  prototype_.audio.reserve(static_cast<size_t>(rate / 30 + 64));
  capture::AudioChunk chunk;
  chunk.samples.reserve(4096);
  audio_queue_ = std::make_unique<capture::SpscQueue<capture::AudioChunk>>(64, chunk);
  const double fps = descriptions_.front().fps;
  ring_ = std::make_unique<capture::AvRing>(
      static_cast<size_t>(std::max(8.0, std::ceil(options_.ring_seconds * fps))), prototype_);
  fps_mark_.assign(cameras_.size(), {capture::monotonic_ns(), 0});
  fps_.assign(cameras_.size(), 0.0);
  running_ = true;
  for (size_t c = 0; c < cameras_.size(); ++c) {
    camera_state_[c]->running = true;
    threads_.emplace_back([this, c] { camera_loop(c); });
  }
  if (microphone_) {
    mic_state_.running = true;
    threads_.emplace_back([this] { microphone_loop(); });
  }
  threads_.emplace_back([this] { sync_loop(); });
}

void CaptureSession::stop() {
  if (!running_) return;
  running_ = false;
  for (auto& t : threads_) t.join();
  threads_.clear();
  for (auto& cam : cameras_) cam->stop();
  if (microphone_) microphone_->stop();
}

void CaptureSession::camera_loop(size_t c) {
  name_this_thread("sf-camera-" + std::to_string(c));
  if (c < options_.camera_in_background.size() && options_.camera_in_background[c])
    run_this_thread_in_background();
  capture::Camera& cam = *cameras_[c];
  DeviceState& state = *camera_state_[c];
  capture::Frame scratch;
  scratch.image = prototype_.frames[c].image;
  while (running_) {
    const capture::GrabStatus s = cam.grab(scratch, 100);
    if (s == capture::GrabStatus::kTimeout) continue;
    if (s != capture::GrabStatus::kFrame) {
      std::lock_guard lock(state.error_mutex);
      state.error = cam.last_error().empty() ? "the stream ended" : cam.last_error();
      break;
    }
    scratch.info.camera = static_cast<int>(c);
    capture::Frame* slot = frame_queues_[c]->try_begin_push();
    if (!slot) {
      state.queue_dropped.fetch_add(1, std::memory_order_relaxed);
      continue;
    }
    std::swap(*slot, scratch);  // buffers change hands; nothing is allocated
    frame_queues_[c]->commit_push();
  }
  state.running = false;
}

void CaptureSession::microphone_loop() {
  name_this_thread("sf-microphone");
  capture::AudioChunk scratch;
  scratch.samples.reserve(4096);
  while (running_) {
    const capture::GrabStatus s = microphone_->read(scratch, 100);
    if (s == capture::GrabStatus::kTimeout) continue;
    if (s != capture::GrabStatus::kFrame) {
      std::lock_guard lock(mic_state_.error_mutex);
      mic_state_.error =
          microphone_->last_error().empty() ? "the stream ended" : microphone_->last_error();
      break;
    }
    capture::AudioChunk* slot = audio_queue_->try_begin_push();
    if (!slot) {
      mic_state_.queue_dropped.fetch_add(1, std::memory_order_relaxed);
      continue;
    }
    std::swap(*slot, scratch);
    audio_queue_->commit_push();
  }
  mic_state_.running = false;
}

void CaptureSession::sync_loop() {
  name_this_thread("sf-av-sync");
  capture::AssemblerOptions o;
  o.cameras = static_cast<int>(cameras_.size());
  o.fps = descriptions_.front().fps;
  o.sample_rate_hz = microphone_ ? microphone_->description().sample_rate_hz : 16000;
  o.has_microphone = microphone_ != nullptr;
  capture::SlotAssembler assembler(o);
  audio::LevelMeter meter;  // the Devices tab's and the presenter's microphone level
  std::vector<capture::Gap> gaps;
  capture::AvSlot* open = nullptr;
  bool ended[2] = {cameras_.size() < 1, cameras_.size() < 2};
  bool mic_ended = microphone_ == nullptr;
  int64_t last_seq[2] = {-1, -1};
  while (running_) {
    bool busy = false;
    while (capture::AudioChunk* a = audio_queue_->front()) {
      assembler.add_audio(*a);
      audio_queue_->pop();
      busy = true;
    }
    if (!mic_ended && microphone_ && !mic_state_.running && audio_queue_->size() == 0) {
      mic_ended = true;
      assembler.microphone_ended();
      gaps.push_back({capture::GapKind::kDeviceEnded, -1, capture::monotonic_ns(),
                      capture::monotonic_ns(), 0, "microphone: " + mic_state_.error_now()});
    }
    const capture::Frame* front[2] = {nullptr, nullptr};
    for (size_t c = 0; c < cameras_.size(); ++c) {
      // A late fragment of a frame already accounted for (a damaged GigE frame
      // can come twice): not a new frame, not a new gap.
      while (const capture::Frame* f = frame_queues_[c]->front()) {
        if (last_seq[c] < 0 || static_cast<int64_t>(f->info.sequence) > last_seq[c]) break;
        camera_state_[c]->late_fragments.fetch_add(1, std::memory_order_relaxed);
        frame_queues_[c]->pop();
      }
      front[c] = frame_queues_[c]->front();
      if (!front[c] && !ended[c] && !camera_state_[c]->running) {
        ended[c] = true;
        assembler.camera_ended(static_cast<int>(c));
        gaps.push_back({capture::GapKind::kDeviceEnded, static_cast<int>(c),
                        capture::monotonic_ns(), capture::monotonic_ns(), 0,
                        descriptions_[c].id + ": " + camera_state_[c]->error_now()});
      }
    }
    if (!open) open = &ring_->begin_write();
    const int64_t slot_index = assembler.slots_made();  // the slot being filled
    bool consumed[2] = {false, false};
    const auto step = assembler.step(front, consumed, *open, gaps, capture::monotonic_ns());
    // A frame dropped as late is accounted for by its kLateFrame gap alone.
    const bool late = step == capture::SlotAssembler::Step::kDroppedLate;
    for (size_t c = 0; c < cameras_.size(); ++c) {
      if (!consumed[c]) continue;
      const capture::Frame& f = *front[c];
      const auto seq = static_cast<int64_t>(f.info.sequence);
      if (last_seq[c] >= 0 && seq > last_seq[c] + 1) {
        gaps.push_back({capture::GapKind::kCameraFrames, static_cast<int>(c), f.info.t_ns,
                        f.info.t_ns, seq - last_seq[c] - 1,
                        "sequence jumped from " + std::to_string(last_seq[c]) + " to " +
                            std::to_string(seq) +
                            " (dropped by the device, the network or a full capture queue)"});
      }
      if (f.info.status == capture::FrameStatus::kIncomplete && !late) {
        gaps.push_back(
            {capture::GapKind::kIncompleteFrame, static_cast<int>(c), f.info.t_ns, f.info.t_ns, 1,
             "frame " + std::to_string(seq) + " arrived incomplete (lost packets); not kept"});
      }
      last_seq[c] = seq;
      frame_queues_[c]->pop();
      busy = true;
    }
    if (step == capture::SlotAssembler::Step::kSlot) {
      level_db_ = meter.add(open->audio, o.sample_rate_hz);
      drift_ppm_ = assembler.drift_ppm();
      ring_->end_write();
      open = nullptr;
      busy = true;
    }
    if (!gaps.empty()) {
      std::lock_guard lock(gaps_mutex_);
      for (capture::Gap& g : gaps) gaps_.emplace_back(slot_index, std::move(g));
      gaps.clear();
    }
    if (!busy) std::this_thread::sleep_for(1ms);
  }
}

void CaptureSession::recorder_loop(int64_t first_slot) {
  name_this_thread("sf-recorder");
  capture::AvRing::Reader reader{first_slot, 0};
  capture::AvSlot slot = prototype_;
  uint64_t dropped_seen = 0;
  // The gaps the sync thread found in the take's own slots: frames a camera
  // dropped before the first slot are found in it but precede it, and nothing
  // past the last slot belongs (but a device that ended it does).
  const auto take_gaps = [&] {
    std::vector<std::pair<int64_t, capture::Gap>> found;
    {
      std::lock_guard lock(gaps_mutex_);
      found.swap(gaps_);
    }
    std::vector<capture::Gap> gaps;
    const int64_t until = record_until_.load();
    for (auto& [index, g] : found) {
      const bool before =
          index < first_slot || (index == first_slot && g.kind == capture::GapKind::kCameraFrames);
      const bool after =
          index > until || (index == until && g.kind != capture::GapKind::kDeviceEnded);
      if (!before && !after) gaps.push_back(std::move(g));
    }
    return gaps;
  };
  // A device that ended during the take makes it incomplete (stop_recording).
  const auto write_gaps = [&](const std::vector<capture::Gap>& gaps) {
    if (gaps.empty()) return;
    take_->write_gaps(gaps);
    for (const capture::Gap& g : gaps) {
      if (g.kind != capture::GapKind::kDeviceEnded) continue;
      std::lock_guard lock(status_mutex_);
      if (device_ended_.empty()) device_ended_ = g.reason;
    }
  };
  try {
    while (reader.next < record_until_.load()) {
      if (!running_ && reader.next >= ring_->written()) break;
      write_gaps(take_gaps());
      if (ring_->read(reader, slot)) {
        take_->write(slot, reader.dropped - dropped_seen);
        dropped_seen = reader.dropped;
        recorded_slots_ = take_->slots_written();
        continue;
      }
      std::this_thread::sleep_for(2ms);
    }
    write_gaps(take_gaps());
  } catch (const std::exception& e) {
    // A write error (a full disk): stop this take cleanly; what is written stays valid.
    std::lock_guard lock(status_mutex_);
    recording_error_ = e.what();
    recording_ = false;
    record_until_ = 0;
  }
}

bool CaptureSession::wait_until_streaming(int frames, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  capture::AvSlot slot = prototype_;
  while (std::chrono::steady_clock::now() < deadline) {
    bool ready = ring_->written() >= frames;
    for (size_t c = 0; c < cameras_.size() && ready; ++c) {
      const capture::CameraCounters k = cameras_[c]->counters();
      ready = k.completed + k.incomplete >= static_cast<uint64_t>(frames);
    }
    // The newest slot holds every camera's frame: the streams are in step.
    if (ready && ring_->read_latest(slot)) {
      for (size_t c = 0; c < cameras_.size(); ++c) ready = ready && slot.has_frame[c];
      if (ready) return true;
    }
    std::this_thread::sleep_for(10ms);
  }
  return false;
}

int64_t CaptureSession::start_recording(const std::filesystem::path& dir, capture::TakeInfo info,
                                        int64_t max_slots) {
  if (!running_) throw std::logic_error("start the session before recording");
  if (recording_) throw std::logic_error("already recording");
  // A take needs every device: one that has stopped would leave it without
  // that camera's frames or without sound from its first slot.
  const auto refuse_if_stopped = [](const DeviceState& d, const std::string& device) {
    if (d.running) return;
    throw std::runtime_error("not recording: " + device + " has stopped (" + d.error_now() +
                             "); start the devices again (Devices tab), then record");
  };
  for (size_t c = 0; c < cameras_.size(); ++c)
    refuse_if_stopped(*camera_state_[c], "camera " + descriptions_[c].id);
  if (microphone_) refuse_if_stopped(mic_state_, "the microphone");
  info.cameras = descriptions_;
  info.microphone = microphone_description();
  take_ = std::make_unique<capture::TakeRecorder>(dir, info);
  {
    std::lock_guard lock(status_mutex_);
    recording_error_.clear();
    device_ended_.clear();
    recording_dir_ = dir.string();
  }
  {
    std::lock_guard lock(gaps_mutex_);
    gaps_.clear();
  }
  recorded_slots_ = 0;
  const int64_t first = ring_->written();
  record_until_ = max_slots >= 0 ? first + max_slots : INT64_MAX;
  recording_ = true;
  recorder_ = std::thread([this, first] { recorder_loop(first); });
  return first;
}

std::string CaptureSession::stop_recording() {
  if (!take_) throw std::logic_error("not recording");
  // What was captured up to now goes in (within the slot limit); nothing after.
  record_until_ = std::min(record_until_.load(), ring_->written());
  recording_ = false;
  if (recorder_.joinable()) recorder_.join();
  std::string status;
  {
    std::lock_guard lock(status_mutex_);
    status = !recording_error_.empty() ? "stopped: " + recording_error_
             : !device_ended_.empty()  ? "incomplete: " + device_ended_
                                       : "complete";
    recording_dir_.clear();
  }
  try {
    take_->finish(status, counters());
  } catch (const std::exception& e) {
    status = "stopped: " + std::string(e.what());
  }
  take_.reset();
  return status;
}

std::vector<capture::DeviceCounter> CaptureSession::counters() const {
  std::vector<capture::DeviceCounter> out;
  for (size_t c = 0; c < cameras_.size(); ++c) {
    const auto k = cameras_[c]->counters();
    const std::string id = descriptions_[c].id;
    out.push_back({id, "completed", k.completed});
    out.push_back({id, "incomplete", k.incomplete});
    out.push_back({id, "sequence_gaps", k.sequence_gaps});
    out.push_back({id, "timeouts", k.timeouts});
    out.push_back({id, "underruns", k.underruns});
    out.push_back({id, "missing_packets", k.missing_packets});
    out.push_back({id, "resent_packets", k.resent_packets});
    out.push_back({id, "queue_dropped", camera_state_[c]->queue_dropped.load()});
    out.push_back({id, "late_fragments", camera_state_[c]->late_fragments.load()});
  }
  if (microphone_) {
    const auto m = microphone_->counters();
    const std::string id = microphone_->description().id;
    out.push_back({id, "samples", m.samples});
    out.push_back({id, "xruns", m.xruns});
    out.push_back({id, "suspends", m.suspends});
    out.push_back({id, "lost_samples", m.lost_samples});
    out.push_back({id, "queue_dropped", mic_state_.queue_dropped.load()});
  }
  return out;
}

std::string CaptureSession::set_exposure_gain(int camera, const capture::ExposureGain& want) {
  if (camera < 0 || camera >= static_cast<int>(cameras_.size())) {
    return "there is no camera " + std::to_string(camera);
  }
  return cameras_[static_cast<size_t>(camera)]->set_exposure_gain(want);
}

SessionStatus CaptureSession::status() const {
  SessionStatus s;
  const int64_t now = capture::monotonic_ns();
  for (size_t c = 0; c < cameras_.size(); ++c) {
    DeviceStatus d;
    d.id = c < descriptions_.size() ? descriptions_[c].id : "";
    d.running = camera_state_[c]->running;
    d.error = camera_state_[c]->error_now();
    d.camera = cameras_[c]->counters();
    d.controls = cameras_[c]->exposure_gain();
    d.control_ranges = cameras_[c]->exposure_gain_ranges();
    d.queue_dropped = camera_state_[c]->queue_dropped;
    {
      std::lock_guard lock(fps_mutex_);
      if (c < fps_mark_.size()) {
        auto& [t, n] = fps_mark_[c];
        if (now - t >= 1'000'000'000LL) {
          fps_[c] =
              static_cast<double>(d.camera.completed - n) * 1e9 / static_cast<double>(now - t);
          fps_mark_[c] = {now, d.camera.completed};
        }
        d.fps = fps_[c];
      }
    }
    s.cameras.push_back(d);
  }
  if (microphone_) {
    s.microphone.id = microphone_->description().id;
    s.microphone.running = mic_state_.running;
    s.microphone.error = mic_state_.error_now();
    s.microphone.microphone = microphone_->counters();
  }
  s.slots = ring_ ? ring_->written() : 0;
  s.audio_drift_ppm = drift_ppm_;
  s.audio_level_db = level_db_;
  s.recording = recording_;
  s.recorded_slots = recorded_slots_;
  {
    std::lock_guard lock(status_mutex_);
    s.recording_error = recording_error_;
    s.recording_dir = recording_dir_;
  }
  return s;
}

}  // namespace speechface::app
