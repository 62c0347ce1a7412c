#include "capture/aravis_camera.h"

#include <arv.h>
extern "C" {
#include <libswscale/swscale.h>
}

#include <atomic>
#include <cmath>
#include <cstring>
#include <ctime>
#include <mutex>
#include <stdexcept>

#include "capture/device_clock.h"

namespace speechface::capture {
namespace {

// GError → exception text, freeing it.
void check(GError* error, const std::string& what) {
  if (!error) return;
  std::string msg = what + ": " + error->message;
  g_clear_error(&error);
  throw std::runtime_error(msg);
}

int64_t realtime_minus_monotonic_ns() {
  timespec rt{}, mono{};
  clock_gettime(CLOCK_REALTIME, &rt);
  clock_gettime(CLOCK_MONOTONIC, &mono);
  return (static_cast<int64_t>(rt.tv_sec) - mono.tv_sec) * 1000000000LL +
         (rt.tv_nsec - mono.tv_nsec);
}

AVPixelFormat bayer_of(ArvPixelFormat f) {
  switch (f) {
    case ARV_PIXEL_FORMAT_BAYER_RG_8:
      return AV_PIX_FMT_BAYER_RGGB8;
    case ARV_PIXEL_FORMAT_BAYER_GR_8:
      return AV_PIX_FMT_BAYER_GRBG8;
    case ARV_PIXEL_FORMAT_BAYER_GB_8:
      return AV_PIX_FMT_BAYER_GBRG8;
    case ARV_PIXEL_FORMAT_BAYER_BG_8:
      return AV_PIX_FMT_BAYER_BGGR8;
    default:
      return AV_PIX_FMT_NONE;
  }
}

class AravisCamera : public Camera {
 public:
  AravisCamera(std::string name, CameraSettings settings)
      : name_(std::move(name)), settings_(std::move(settings)) {}
  ~AravisCamera() override { stop(); }

  CameraDescription description() const override { return description_; }

  void start() override {
    GError* error = nullptr;
    camera_ = arv_camera_new(name_.c_str(), &error);
    if (!camera_) {
      std::string msg = error ? error->message : "not found";
      g_clear_error(&error);
      throw std::runtime_error(
          "aravis:" + name_ + ": cannot open the camera (" + msg +
          "); is it connected and on this subnet? `speechface devices` lists what is reachable");
    }
    const std::string where = "aravis:" + name_;
    if (!settings_.pixel_format.empty()) {
      arv_camera_set_pixel_format_from_string(camera_, settings_.pixel_format.c_str(), &error);
      check(error, where + ": pixel format " + settings_.pixel_format);
    }
    if (settings_.width > 0 && settings_.height > 0) {
      arv_camera_set_region(camera_, settings_.offset_x, settings_.offset_y, settings_.width,
                            settings_.height, &error);
      check(error, where + ": region");
    }
    arv_camera_set_acquisition_mode(camera_, ARV_ACQUISITION_MODE_CONTINUOUS, &error);
    check(error, where + ": acquisition mode");
    if (settings_.external_trigger) {
      arv_camera_set_trigger(camera_, "Line1", &error);
      check(error, where + ": trigger on Line1");
    } else {
      arv_camera_clear_triggers(camera_, &error);
      g_clear_error(&error);  // cameras without triggers
      if (arv_camera_is_frame_rate_available(camera_, nullptr)) {
        arv_camera_set_frame_rate(camera_, settings_.fps, &error);
        check(error, where + ": frame rate " + std::to_string(settings_.fps));
      }
    }
    if (settings_.exposure_us >= 0 && arv_camera_is_exposure_time_available(camera_, nullptr)) {
      arv_camera_set_exposure_time(camera_, settings_.exposure_us, &error);
      check(error, where + ": exposure");
    }
    if (settings_.gain_db >= 0 && arv_camera_is_gain_available(camera_, nullptr)) {
      arv_camera_set_gain(camera_, settings_.gain_db, &error);
      check(error, where + ": gain");
    }
    read_exposure_gain();
    read_ranges();
    int x = 0, y = 0, w = 0, h = 0;
    arv_camera_get_region(camera_, &x, &y, &w, &h, &error);
    check(error, where + ": region");
    pixel_format_ = arv_camera_get_pixel_format(camera_, &error);
    check(error, where + ": pixel format");
    PixelFormat out_format;
    if (pixel_format_ == ARV_PIXEL_FORMAT_MONO_8) {
      out_format = PixelFormat::kMono8;
    } else if (pixel_format_ == ARV_PIXEL_FORMAT_RGB_8_PACKED) {
      out_format = PixelFormat::kRgb8;
    } else if (bayer_of(pixel_format_) != AV_PIX_FMT_NONE) {
      out_format = PixelFormat::kRgb8;
      sws_ = sws_getContext(w, h, bayer_of(pixel_format_), w, h, AV_PIX_FMT_RGB24, SWS_BILINEAR,
                            nullptr, nullptr, nullptr);
      if (!sws_) throw std::runtime_error(where + ": cannot set up demosaicing");
    } else {
      const char* s = arv_camera_get_pixel_format_as_string(camera_, nullptr);
      throw std::runtime_error(where + ": pixel format " + std::string(s ? s : "?") +
                               " is not supported; use Mono8, RGB8 or Bayer*8 (--pixel-format)");
    }
    const double fps = arv_camera_is_frame_rate_available(camera_, nullptr)
                           ? arv_camera_get_frame_rate(camera_, nullptr)
                           : settings_.fps;
    description_ = {"aravis:" + name_, w, h, out_format, fps};

    stream_ = arv_camera_create_stream(camera_, nullptr, nullptr, &error);
    check(error, where + ": cannot create the stream");
    if (ARV_IS_GV_STREAM(stream_)) {
      g_object_set(stream_, "packet-resend",
                   settings_.packet_resend ? ARV_GV_STREAM_PACKET_RESEND_ALWAYS
                                           : ARV_GV_STREAM_PACKET_RESEND_NEVER,
                   "socket-buffer", ARV_GV_STREAM_SOCKET_BUFFER_AUTO, nullptr);
    }
    const guint payload = arv_camera_get_payload(camera_, &error);
    check(error, where + ": payload size");
    for (int i = 0; i < std::max(2, settings_.buffers); ++i) {
      arv_stream_push_buffer(stream_, arv_buffer_new_allocate(payload));  // pre-allocated, recycled
    }
    clock_offset_ns_ = realtime_minus_monotonic_ns();
    arv_camera_start_acquisition(camera_, &error);
    check(error, where + ": cannot start acquisition");
  }

  std::string set_exposure_gain(const ExposureGain& want) override {
    std::lock_guard lock(control_mutex_);
    if (!camera_) return name_ + ": not streaming";
    const std::string& id = description_.id;
    GError* error = nullptr;
    const auto failed = [&](const std::string& what) {
      std::string m = id + ": " + what + ": " + error->message;
      g_clear_error(&error);
      read_exposure_gain();
      return m;
    };
    if (want.exposure_us >= 0) {
      if (!arv_camera_is_exposure_time_available(camera_, nullptr))
        return id + ": this camera has no exposure control";
      arv_camera_set_exposure_time(camera_, want.exposure_us, &error);
      if (error) return failed("exposure " + std::to_string(std::lround(want.exposure_us)) + " us");
    }
    if (want.gain >= 0) {
      if (!arv_camera_is_gain_available(camera_, nullptr))
        return id + ": this camera has no gain control";
      arv_camera_set_gain(camera_, want.gain, &error);
      if (error) return failed("gain " + std::to_string(std::lround(want.gain)) + " dB");
    }
    read_exposure_gain();  // what the camera took (it rounds to its steps)
    return "";
  }

  ExposureGain exposure_gain() const override { return {exposure_us_.load(), gain_db_.load()}; }
  ExposureGainRanges exposure_gain_ranges() const override {
    std::lock_guard lock(control_mutex_);
    return ranges_;
  }

  // The bounds the camera states for exposure and gain (none where it has no control).
  void read_ranges() {
    GError* error = nullptr;
    ExposureGainRanges r;
    if (arv_camera_is_exposure_time_available(camera_, nullptr)) {
      arv_camera_get_exposure_time_bounds(camera_, &r.exposure_us.min, &r.exposure_us.max, &error);
      if (error) r.exposure_us = {};
      g_clear_error(&error);
    }
    if (arv_camera_is_gain_available(camera_, nullptr)) {
      arv_camera_get_gain_bounds(camera_, &r.gain.min, &r.gain.max, &error);
      if (error) r.gain = {};
      g_clear_error(&error);
    }
    std::lock_guard lock(control_mutex_);
    ranges_ = r;
  }

  // Reads exposure and gain back from the camera (-1 where it has none).
  void read_exposure_gain() {
    GError* error = nullptr;
    exposure_us_ = arv_camera_is_exposure_time_available(camera_, nullptr)
                       ? arv_camera_get_exposure_time(camera_, &error)
                       : -1.0;
    g_clear_error(&error);
    gain_db_ = arv_camera_is_gain_available(camera_, nullptr) ? arv_camera_get_gain(camera_, &error)
                                                              : -1.0;
    g_clear_error(&error);
  }

  GrabStatus grab(Frame& out, int timeout_ms) override {
    if (!stream_) return GrabStatus::kEnded;
    ArvBuffer* buffer =
        arv_stream_timeout_pop_buffer(stream_, static_cast<guint64>(timeout_ms) * 1000);
    update_counters();
    if (!buffer) {
      timeouts_.fetch_add(1, std::memory_order_relaxed);
      // A camera that stops (unplugged, powered off, its process killed) shows as
      // a long run of timeouts; after 2 s the stream is declared ended.
      silent_ms_ += timeout_ms;
      if (silent_ms_ >= 2000) {
        error_ = description_.id + ": no frame for 2 s; the camera stopped or was disconnected";
        return GrabStatus::kEnded;
      }
      return GrabStatus::kTimeout;
    }
    silent_ms_ = 0;
    const ArvBufferStatus status = arv_buffer_get_status(buffer);
    out.info.device_t_ns = static_cast<int64_t>(arv_buffer_get_timestamp(buffer));
    const auto system_ns = static_cast<int64_t>(arv_buffer_get_system_timestamp(buffer));
    // Device time on the host clock: the arrival time without its jitter.
    out.info.t_ns = device_clock_.host_time(
        out.info.device_t_ns, system_ns > 0 ? system_ns - clock_offset_ns_ : monotonic_ns());
    out.info.sequence = unwrap(arv_buffer_get_frame_id(buffer));
    if (status == ARV_BUFFER_STATUS_SUCCESS) {
      size_t size = 0;
      const auto* data = static_cast<const uint8_t*>(arv_buffer_get_image_data(buffer, &size));
      const CameraDescription& d = description_;
      if (out.image.width != d.width || out.image.height != d.height ||
          out.image.format != d.format) {
        out.image = Image(d.width, d.height, d.format);
      }
      if (sws_) {
        const uint8_t* src[1] = {data};
        const int src_stride[1] = {d.width};
        uint8_t* dst[1] = {out.image.pixels.data()};
        const int dst_stride[1] = {static_cast<int>(out.image.stride())};
        sws_scale(sws_, src, src_stride, 0, d.height, dst, dst_stride);
      } else if (size >= out.image.pixels.size()) {
        std::memcpy(out.image.pixels.data(), data, out.image.pixels.size());
      } else {
        out.info.status = FrameStatus::kIncomplete;
        arv_stream_push_buffer(stream_, buffer);
        return GrabStatus::kFrame;
      }
      out.info.status = FrameStatus::kOk;
      completed_.fetch_add(1, std::memory_order_relaxed);
    } else {
      out.info.status = FrameStatus::kIncomplete;  // missing packets: never a good frame
      incomplete_.fetch_add(1, std::memory_order_relaxed);
    }
    arv_stream_push_buffer(stream_, buffer);
    return GrabStatus::kFrame;
  }

  void stop() override {
    if (camera_) {
      arv_camera_stop_acquisition(camera_, nullptr);
    }
    if (stream_) {
      g_object_unref(stream_);
      stream_ = nullptr;
    }
    std::lock_guard lock(control_mutex_);  // the controls may be in use from another thread
    if (camera_) {
      g_object_unref(camera_);
      camera_ = nullptr;
    }
    if (sws_) {
      sws_freeContext(sws_);
      sws_ = nullptr;
    }
  }

  CameraCounters counters() const override {
    CameraCounters c;
    c.completed = completed_.load(std::memory_order_relaxed);
    c.incomplete = incomplete_.load(std::memory_order_relaxed);
    c.timeouts = timeouts_.load(std::memory_order_relaxed);
    c.underruns = underruns_.load(std::memory_order_relaxed);
    c.missing_packets = missing_.load(std::memory_order_relaxed);
    c.resent_packets = resent_.load(std::memory_order_relaxed);
    return c;
  }
  std::string last_error() const override { return error_; }

 private:
  // GigE Vision block ids are 16 bits and skip 0; damaged buffers may carry a
  // stale id. The 64-bit sequence is the unwrapping nearest the last one.
  uint64_t unwrap(uint64_t raw) {
    if (raw == 0) return have_id_ ? last_seq_ + 1 : 0;  // id lost with the leader
    if (!have_id_ || raw > 65535) {
      have_id_ = true;
      last_seq_ = raw;
      return raw;
    }
    const int64_t base =
        static_cast<int64_t>(last_seq_) - static_cast<int64_t>((last_seq_ - 1) % 65535 + 1);
    int64_t best = base + static_cast<int64_t>(raw);
    for (const int64_t c : {best - 65535, best + 65535}) {
      if (c > 0 && std::llabs(c - static_cast<int64_t>(last_seq_)) <
                       std::llabs(best - static_cast<int64_t>(last_seq_)))
        best = c;
    }
    last_seq_ = std::max<uint64_t>(last_seq_, static_cast<uint64_t>(best));
    return static_cast<uint64_t>(best);
  }

  void update_counters() {
    guint64 completed = 0, failures = 0, underruns = 0;
    arv_stream_get_statistics(stream_, &completed, &failures, &underruns);
    underruns_.store(underruns, std::memory_order_relaxed);
    if (ARV_IS_GV_STREAM(stream_)) {
      guint64 resent = 0, missing = 0;
      arv_gv_stream_get_statistics(ARV_GV_STREAM(stream_), &resent, &missing);
      resent_.store(resent, std::memory_order_relaxed);
      missing_.store(missing, std::memory_order_relaxed);
    }
  }

  std::string name_;
  CameraSettings settings_;
  ArvCamera* camera_ = nullptr;
  ArvStream* stream_ = nullptr;
  ArvPixelFormat pixel_format_ = 0;
  SwsContext* sws_ = nullptr;
  CameraDescription description_;
  int64_t clock_offset_ns_ = 0;
  mutable std::mutex control_mutex_;  // camera_ for set_exposure_gain() against stop(); ranges_
  ExposureGainRanges ranges_;
  std::atomic<double> exposure_us_{-1.0}, gain_db_{-1.0};
  DeviceClock device_clock_;
  bool have_id_ = false;
  uint64_t last_seq_ = 0;
  int silent_ms_ = 0;
  std::atomic<uint64_t> completed_{0}, incomplete_{0}, timeouts_{0}, underruns_{0}, missing_{0},
      resent_{0};
  std::string error_;
};

}  // namespace

std::vector<AravisDeviceInfo> list_aravis_cameras(bool include_fake) {
  if (include_fake) arv_enable_interface("Fake");
  arv_update_device_list();
  std::vector<AravisDeviceInfo> out;
  const unsigned n = arv_get_n_devices();
  auto str = [](const char* s) { return std::string(s ? s : ""); };
  for (unsigned i = 0; i < n; ++i) {
    out.push_back({str(arv_get_device_id(i)), str(arv_get_device_model(i)),
                   str(arv_get_device_serial_nbr(i)), str(arv_get_device_address(i)),
                   str(arv_get_device_protocol(i))});
  }
  return out;
}

std::unique_ptr<Camera> make_aravis_camera(const std::string& name,
                                           const CameraSettings& settings) {
  return std::make_unique<AravisCamera>(name, settings);
}

}  // namespace speechface::capture
