// Lossless video files in Matroska, through libavformat/libavcodec:
//   ffvhuff (default)  FFmpeg's lossless Huffman codec: rgb24 / gray, ~2 ms a
//                      648×484 RGB frame here, ~520 KB a frame
//   ffv1               better compression (~400 KB) but ~16 ms a frame: too slow
//                      for two RGB cameras at 60 fps on two cores
// (measured on this 2-core machine, tests/bench). Every frame is a key frame
// and clusters close every second, so a file cut short (a crash, a full disk)
// still decodes up to its last complete cluster.
// Private to capture; one object per thread.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>

#include "capture/frame.h"

namespace speechface::capture::detail {

enum class VideoCodec : int { kInvalid = 0, kFfvhuff = 1, kFfv1 = 2 };
std::string_view to_string(VideoCodec c);
VideoCodec parse_video_codec(std::string_view s);  // throws naming the accepted ones

class VideoWriter {
 public:
  VideoWriter(const std::filesystem::path& path, int width, int height, PixelFormat format, int fps,
              VideoCodec codec = VideoCodec::kFfvhuff);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Appends a frame of the writer's size and format. Throws on I/O errors
  // (the message says when the disk is full).
  void write(const Image& image);
  // Pushes buffered packets to the file (called about once a second).
  void flush();
  // Writes the trailer. Idempotent; the destructor calls it and swallows errors.
  void close();
  int64_t frames_written() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class VideoReader {
 public:
  // Throws naming the file when it is not a readable video.
  explicit VideoReader(const std::filesystem::path& path);
  ~VideoReader();
  VideoReader(const VideoReader&) = delete;
  VideoReader& operator=(const VideoReader&) = delete;

  int width() const;
  int height() const;
  PixelFormat format() const;
  // The next frame; false at the end. A damaged frame throws with its index.
  bool read(Image& out);
  int64_t frames_read() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// libav's message for an error code.
std::string av_error(int code);

}  // namespace speechface::capture::detail
