#include "capture/v4l2_camera.h"

#include <fcntl.h>
#include <libv4l2.h>
#include <linux/videodev2.h>
#include <poll.h>
#include <sys/mman.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <stdexcept>

namespace speechface::capture {
namespace {

int xioctl(int fd, unsigned long request, void* arg) {
  int r;
  do {
    r = v4l2_ioctl(fd, request, arg);
  } while (r == -1 && errno == EINTR);
  return r;
}

uint32_t fourcc_of(const std::string& s) {
  if (s == "GREY") return V4L2_PIX_FMT_GREY;
  if (s == "YUYV") return V4L2_PIX_FMT_YUYV;
  if (s == "MJPG" || s == "MJPEG") return V4L2_PIX_FMT_MJPEG;
  throw std::invalid_argument("v4l2 pixel format '" + s + "': use GREY, YUYV or MJPG");
}

class V4l2Camera : public Camera {
 public:
  V4l2Camera(std::string path, CameraSettings settings)
      : path_(std::move(path)), settings_(std::move(settings)) {}
  ~V4l2Camera() override { stop(); }

  CameraDescription description() const override { return description_; }

  void start() override {
    const std::string where = "v4l2:" + path_;
    fd_ = v4l2_open(path_.c_str(), O_RDWR | O_NONBLOCK);
    if (fd_ < 0) {
      throw std::runtime_error(where + ": cannot open (" + std::strerror(errno) +
                               "); `speechface devices` lists the video devices");
    }
    v4l2_capability cap{};
    if (xioctl(fd_, VIDIOC_QUERYCAP, &cap) < 0 || !(cap.capabilities & V4L2_CAP_VIDEO_CAPTURE) ||
        !(cap.capabilities & V4L2_CAP_STREAMING)) {
      throw std::runtime_error(where + ": not a streaming video capture device");
    }
    // The device's own format: asked for, or the first of GREY, YUYV, MJPG it offers.
    uint32_t native = 0;
    if (!settings_.pixel_format.empty()) {
      native = fourcc_of(settings_.pixel_format);
    } else {
      v4l2_fmtdesc d{};
      d.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
      for (d.index = 0; xioctl(fd_, VIDIOC_ENUM_FMT, &d) == 0 && !native; ++d.index) {
        if (d.pixelformat == V4L2_PIX_FMT_GREY || d.pixelformat == V4L2_PIX_FMT_YUYV ||
            d.pixelformat == V4L2_PIX_FMT_MJPEG) {
          native = d.pixelformat;
        }
      }
      if (!native) throw std::runtime_error(where + ": offers none of GREY, YUYV, MJPG");
    }
    v4l2_format fmt{};
    fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    fmt.fmt.pix.width = static_cast<uint32_t>(settings_.width > 0 ? settings_.width : 648);  // §3
    fmt.fmt.pix.height = static_cast<uint32_t>(settings_.height > 0 ? settings_.height : 484);
    fmt.fmt.pix.pixelformat = native == V4L2_PIX_FMT_GREY ? V4L2_PIX_FMT_GREY : V4L2_PIX_FMT_RGB24;
    fmt.fmt.pix.field = V4L2_FIELD_NONE;
    if (xioctl(fd_, VIDIOC_S_FMT, &fmt) < 0) {
      throw std::runtime_error(where + ": cannot set the format (" + std::strerror(errno) + ")");
    }
    format_ =
        fmt.fmt.pix.pixelformat == V4L2_PIX_FMT_GREY ? PixelFormat::kMono8 : PixelFormat::kRgb8;
    v4l2_streamparm parm{};
    parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    parm.parm.capture.timeperframe = {1000, static_cast<uint32_t>(settings_.fps * 1000)};
    double fps = settings_.fps;
    if (xioctl(fd_, VIDIOC_S_PARM, &parm) == 0 && parm.parm.capture.timeperframe.numerator > 0) {
      fps = static_cast<double>(parm.parm.capture.timeperframe.denominator) /
            parm.parm.capture.timeperframe.numerator;
    }
    description_ = {"v4l2:" + path_, static_cast<int>(fmt.fmt.pix.width),
                    static_cast<int>(fmt.fmt.pix.height), format_, fps};
    v4l2_requestbuffers req{};
    req.count = static_cast<uint32_t>(std::max(2, settings_.buffers));
    req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    req.memory = V4L2_MEMORY_MMAP;
    if (xioctl(fd_, VIDIOC_REQBUFS, &req) < 0 || req.count < 2) {
      throw std::runtime_error(where + ": cannot get mmap buffers (" + std::strerror(errno) + ")");
    }
    for (uint32_t i = 0; i < req.count; ++i) {
      v4l2_buffer b{};
      b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
      b.memory = V4L2_MEMORY_MMAP;
      b.index = i;
      if (xioctl(fd_, VIDIOC_QUERYBUF, &b) < 0)
        throw std::runtime_error(where + ": QUERYBUF failed");
      void* p = v4l2_mmap(nullptr, b.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, b.m.offset);
      if (p == MAP_FAILED) throw std::runtime_error(where + ": mmap failed");
      maps_.push_back({p, b.length});
      if (xioctl(fd_, VIDIOC_QBUF, &b) < 0) throw std::runtime_error(where + ": QBUF failed");
    }
    v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (xioctl(fd_, VIDIOC_STREAMON, &type) < 0) {
      throw std::runtime_error(where + ": cannot start streaming (" + std::strerror(errno) + ")");
    }
    std::lock_guard lock(control_mutex_);
    ranges_.gain_unit = "steps";
    ranges_.exposure_us = control_range(V4L2_CID_EXPOSURE_ABSOLUTE, kExposureStepUs);
    ranges_.gain = control_range(V4L2_CID_GAIN, 1);
    read_controls();
  }

  // Exposure is V4L2_CID_EXPOSURE_ABSOLUTE (in 100 us), set after switching
  // V4L2_CID_EXPOSURE_AUTO to manual where the driver has it (UVC); gain is
  // V4L2_CID_GAIN, in the driver's own steps.
  std::string set_exposure_gain(const ExposureGain& want) override {
    std::lock_guard lock(control_mutex_);
    const std::string& id = description_.id;
    if (fd_ < 0) return id + ": not streaming";
    const auto refuse = [&](const char* what, const ControlRange& r, const char* unit) {
      if (!r.available()) return id + ": this camera has no " + what + " control";
      return id + ": " + what + " must be " + std::to_string(std::lround(r.min)) + " to " +
             std::to_string(std::lround(r.max)) + unit;
    };
    const auto failed = [&](const char* what) {
      const std::string m = id + ": " + what + ": " + std::strerror(errno);
      read_controls();
      return m;
    };
    if (want.exposure_us >= 0) {
      const ControlRange& r = ranges_.exposure_us;
      if (!r.available() || want.exposure_us < r.min || want.exposure_us > r.max)
        return refuse("exposure", r, " us");
      set_control(V4L2_CID_EXPOSURE_AUTO, V4L2_EXPOSURE_MANUAL);  // drivers without it: no matter
      if (!set_control(V4L2_CID_EXPOSURE_ABSOLUTE,
                       static_cast<int>(std::lround(want.exposure_us / kExposureStepUs))))
        return failed("exposure");
    }
    if (want.gain >= 0) {
      const ControlRange& r = ranges_.gain;
      if (!r.available() || want.gain < r.min || want.gain > r.max) return refuse("gain", r, "");
      if (!set_control(V4L2_CID_GAIN, static_cast<int>(std::lround(want.gain))))
        return failed("gain");
    }
    read_controls();  // what the driver took
    return "";
  }

  ExposureGain exposure_gain() const override {
    std::lock_guard lock(control_mutex_);
    return controls_;
  }
  ExposureGainRanges exposure_gain_ranges() const override {
    std::lock_guard lock(control_mutex_);
    return ranges_;
  }

  GrabStatus grab(Frame& out, int timeout_ms) override {
    if (fd_ < 0) return GrabStatus::kEnded;
    pollfd p{fd_, POLLIN, 0};
    const int r = poll(&p, 1, timeout_ms);
    if (r == 0) {
      timeouts_.fetch_add(1, std::memory_order_relaxed);
      return GrabStatus::kTimeout;
    }
    v4l2_buffer b{};
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    if (r < 0 || xioctl(fd_, VIDIOC_DQBUF, &b) < 0) {
      if (errno == EAGAIN) return GrabStatus::kTimeout;
      error_ = description_.id + ": " + std::strerror(errno) + " (the device was unplugged?)";
      return GrabStatus::kError;
    }
    const CameraDescription& d = description_;
    if (out.image.width != d.width || out.image.height != d.height ||
        out.image.format != d.format) {
      out.image = Image(d.width, d.height, d.format);
    }
    out.info.sequence = b.sequence;
    out.info.t_ns = monotonic_ns();
    out.info.device_t_ns =
        static_cast<int64_t>(b.timestamp.tv_sec) * 1000000000LL + b.timestamp.tv_usec * 1000LL;
    const bool ok = !(b.flags & V4L2_BUF_FLAG_ERROR) && b.bytesused >= out.image.pixels.size();
    if (ok) {
      std::memcpy(out.image.pixels.data(), maps_[b.index].first, out.image.pixels.size());
      out.info.status = FrameStatus::kOk;
      completed_.fetch_add(1, std::memory_order_relaxed);
    } else {
      out.info.status = FrameStatus::kIncomplete;
      incomplete_.fetch_add(1, std::memory_order_relaxed);
    }
    xioctl(fd_, VIDIOC_QBUF, &b);
    return GrabStatus::kFrame;
  }

  void stop() override {
    std::lock_guard lock(control_mutex_);
    if (fd_ < 0) return;
    v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    xioctl(fd_, VIDIOC_STREAMOFF, &type);
    for (auto& [p, n] : maps_) v4l2_munmap(p, n);
    maps_.clear();
    v4l2_close(fd_);
    fd_ = -1;
  }

  CameraCounters counters() const override {
    CameraCounters c;
    c.completed = completed_.load(std::memory_order_relaxed);
    c.incomplete = incomplete_.load(std::memory_order_relaxed);
    c.timeouts = timeouts_.load(std::memory_order_relaxed);
    return c;
  }
  std::string last_error() const override { return error_; }

 private:
  static constexpr double kExposureStepUs = 100;  // V4L2_CID_EXPOSURE_ABSOLUTE's unit

  // The control's range times `scale`, or none when the driver lacks it.
  ControlRange control_range(uint32_t id, double scale) const {
    v4l2_queryctrl q{};
    q.id = id;
    if (xioctl(fd_, VIDIOC_QUERYCTRL, &q) < 0 || (q.flags & V4L2_CTRL_FLAG_DISABLED)) return {};
    return {q.minimum * scale, q.maximum * scale};
  }
  bool set_control(uint32_t id, int value) const {
    v4l2_control c{id, value};
    return xioctl(fd_, VIDIOC_S_CTRL, &c) == 0;
  }
  double get_control(uint32_t id, double scale) const {
    v4l2_control c{id, 0};
    return xioctl(fd_, VIDIOC_G_CTRL, &c) == 0 ? c.value * scale : -1.0;
  }
  void read_controls() {
    controls_.exposure_us = ranges_.exposure_us.available()
                                ? get_control(V4L2_CID_EXPOSURE_ABSOLUTE, kExposureStepUs)
                                : -1.0;
    controls_.gain = ranges_.gain.available() ? get_control(V4L2_CID_GAIN, 1) : -1.0;
  }

  std::string path_;
  CameraSettings settings_;
  int fd_ = -1;
  PixelFormat format_ = PixelFormat::kInvalid;
  CameraDescription description_;
  std::vector<std::pair<void*, size_t>> maps_;
  std::atomic<uint64_t> completed_{0}, incomplete_{0}, timeouts_{0};
  std::string error_;
  mutable std::mutex control_mutex_;  // fd_ for the controls against stop(); the two below
  ExposureGainRanges ranges_;
  ExposureGain controls_;
};

}  // namespace

std::vector<V4l2DeviceInfo> list_v4l2_cameras() {
  std::vector<V4l2DeviceInfo> out;
  if (!std::filesystem::exists("/dev")) return out;
  for (const auto& e : std::filesystem::directory_iterator("/dev")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("video", 0) != 0) continue;
    const int fd = v4l2_open(e.path().c_str(), O_RDWR | O_NONBLOCK);
    if (fd < 0) continue;
    v4l2_capability cap{};
    if (xioctl(fd, VIDIOC_QUERYCAP, &cap) == 0 && (cap.device_caps & V4L2_CAP_VIDEO_CAPTURE)) {
      out.push_back({e.path().string(), reinterpret_cast<const char*>(cap.card)});
    }
    v4l2_close(fd);
  }
  return out;
}

std::unique_ptr<Camera> make_v4l2_camera(const std::string& path, const CameraSettings& settings) {
  return std::make_unique<V4l2Camera>(path, settings);
}

}  // namespace speechface::capture
