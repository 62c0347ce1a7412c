#include "video_file.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
}

#include <cerrno>
#include <stdexcept>
#include <string>

namespace speechface::capture::detail {

std::string av_error(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

std::string_view to_string(VideoCodec c) {
  switch (c) {
    case VideoCodec::kFfvhuff:
      return "ffvhuff";
    case VideoCodec::kFfv1:
      return "ffv1";
    default:
      return "invalid";
  }
}

VideoCodec parse_video_codec(std::string_view s) {
  if (s == "ffvhuff") return VideoCodec::kFfvhuff;
  if (s == "ffv1") return VideoCodec::kFfv1;
  throw std::invalid_argument("unknown video codec '" + std::string(s) + "': use ffvhuff or ffv1");
}

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what, int code) {
  std::string msg = path.string() + ": " + what + " (" + av_error(code) + ")";
  if (code == AVERROR(ENOSPC)) msg += "; the disk is full";
  throw std::runtime_error(msg);
}

}  // namespace

struct VideoWriter::Impl {
  std::filesystem::path path;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  PixelFormat format = PixelFormat::kInvalid;
  bool packed_rgb = false;  // rgb24 as is; else bgr0 (FFV1)
  int64_t next_pts = 0;
  bool closed = false;

  void drain() {
    while (true) {
      const int r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      if (r < 0) fail(path, "encoding failed", r);
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      const int w = av_interleaved_write_frame(fmt, packet);
      if (w < 0) fail(path, "writing a frame failed", w);
    }
  }
};

VideoWriter::VideoWriter(const std::filesystem::path& path, int width, int height,
                         PixelFormat format, int fps, VideoCodec codec)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.path = path;
  s.format = format;
  if (format != PixelFormat::kMono8 && format != PixelFormat::kRgb8) {
    throw std::invalid_argument("video writer: frames must be mono8 or rgb8");
  }
  int r = avformat_alloc_output_context2(&s.fmt, nullptr, "matroska", path.c_str());
  if (r < 0) fail(path, "cannot set up the Matroska muxer", r);
  const bool is_ffv1 = codec == VideoCodec::kFfv1;
  if (!is_ffv1 && codec != VideoCodec::kFfvhuff)
    throw std::invalid_argument("video writer: unknown codec");
  const AVCodec* enc = avcodec_find_encoder(is_ffv1 ? AV_CODEC_ID_FFV1 : AV_CODEC_ID_FFVHUFF);
  if (!enc)
    throw std::runtime_error("this libavcodec has no " + std::string(to_string(codec)) +
                             " encoder");
  s.stream = avformat_new_stream(s.fmt, nullptr);
  s.codec = avcodec_alloc_context3(enc);
  s.codec->width = width;
  s.codec->height = height;
  s.packed_rgb = !is_ffv1;
  s.codec->pix_fmt = format == PixelFormat::kMono8 ? AV_PIX_FMT_GRAY8
                     : is_ffv1                     ? AV_PIX_FMT_BGR0
                                                   : AV_PIX_FMT_RGB24;
  s.codec->time_base = AVRational{1, fps};
  s.codec->framerate = AVRational{fps, 1};
  s.codec->gop_size = 1;  // every frame a key frame
  s.codec->thread_count = 1;
  if (is_ffv1) {
    s.codec->level = 3;
    av_opt_set_int(s.codec->priv_data, "slicecrc", 1, 0);
    av_opt_set_int(s.codec->priv_data, "slices", 4, 0);
  }
  if (s.fmt->oformat->flags & AVFMT_GLOBALHEADER) s.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  r = avcodec_open2(s.codec, enc, nullptr);
  if (r < 0) fail(path, "cannot open the video encoder", r);
  avcodec_parameters_from_context(s.stream->codecpar, s.codec);
  s.stream->time_base = s.codec->time_base;
  r = avio_open(&s.fmt->pb, path.c_str(), AVIO_FLAG_WRITE);
  if (r < 0) fail(path, "cannot create", r);
  AVDictionary* opts = nullptr;
  av_dict_set(&opts, "cluster_time_limit", "1000", 0);
  r = avformat_write_header(s.fmt, &opts);
  av_dict_free(&opts);
  if (r < 0) fail(path, "cannot write the Matroska header", r);
  s.frame = av_frame_alloc();
  s.frame->format = s.codec->pix_fmt;
  s.frame->width = width;
  s.frame->height = height;
  r = av_frame_get_buffer(s.frame, 0);
  if (r < 0) fail(path, "cannot allocate a frame", r);
  s.packet = av_packet_alloc();
}

VideoWriter::~VideoWriter() {
  try {
    close();
  } catch (...) {
  }
  av_packet_free(&impl_->packet);
  av_frame_free(&impl_->frame);
  avcodec_free_context(&impl_->codec);
  if (impl_->fmt) {
    if (impl_->fmt->pb) avio_closep(&impl_->fmt->pb);
    avformat_free_context(impl_->fmt);
  }
}

void VideoWriter::write(const Image& image) {
  Impl& s = *impl_;
  if (s.closed) throw std::logic_error("video writer: write after close");
  if (image.width != s.codec->width || image.height != s.codec->height ||
      image.format != s.format) {
    throw std::invalid_argument(s.path.string() + ": frame size or format changed mid-take");
  }
  int r = av_frame_make_writable(s.frame);
  if (r < 0) fail(s.path, "frame buffer", r);
  for (int y = 0; y < image.height; ++y) {
    const uint8_t* src = image.row(y);
    uint8_t* dst = s.frame->data[0] + static_cast<ptrdiff_t>(y) * s.frame->linesize[0];
    if (s.format == PixelFormat::kMono8 || s.packed_rgb) {
      std::copy(src, src + image.stride(), dst);
    } else {
      for (int x = 0; x < image.width; ++x) {  // RGB → BGR0, exact
        dst[4 * x + 0] = src[3 * x + 2];
        dst[4 * x + 1] = src[3 * x + 1];
        dst[4 * x + 2] = src[3 * x + 0];
        dst[4 * x + 3] = 0;
      }
    }
  }
  s.frame->pts = s.next_pts++;
  r = avcodec_send_frame(s.codec, s.frame);
  if (r < 0) fail(s.path, "encoding failed", r);
  s.drain();
}

void VideoWriter::flush() {
  if (impl_->closed) return;
  avio_flush(impl_->fmt->pb);
  if (impl_->fmt->pb->error < 0) fail(impl_->path, "writing failed", impl_->fmt->pb->error);
}

void VideoWriter::close() {
  Impl& s = *impl_;
  if (s.closed) return;
  s.closed = true;
  int r = avcodec_send_frame(s.codec, nullptr);
  if (r < 0 && r != AVERROR_EOF) fail(s.path, "flushing the encoder failed", r);
  s.drain();
  r = av_write_trailer(s.fmt);
  if (r < 0) fail(s.path, "writing the trailer failed", r);
  r = avio_closep(&s.fmt->pb);
  if (r < 0) fail(s.path, "closing failed", r);
}

int64_t VideoWriter::frames_written() const {
  return impl_->next_pts;
}

struct VideoReader::Impl {
  std::filesystem::path path;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* codec = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  int stream = -1;
  PixelFormat format = PixelFormat::kInvalid;
  bool packed_rgb = false;
  int64_t frames = 0;
  bool flushing = false;
};

VideoReader::VideoReader(const std::filesystem::path& path) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.path = path;
  if (!std::filesystem::exists(path))
    throw std::runtime_error(path.string() + ": no such video file");
  int r = avformat_open_input(&s.fmt, path.c_str(), nullptr, nullptr);
  if (r < 0) fail(path, "not a readable video", r);
  r = avformat_find_stream_info(s.fmt, nullptr);
  if (r < 0) fail(path, "cannot read the video's stream information", r);
  s.stream = av_find_best_stream(s.fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (s.stream < 0) throw std::runtime_error(path.string() + ": holds no video stream");
  const AVCodecParameters* par = s.fmt->streams[s.stream]->codecpar;
  const AVCodec* dec = avcodec_find_decoder(par->codec_id);
  if (!dec) throw std::runtime_error(path.string() + ": no decoder for its video codec");
  s.codec = avcodec_alloc_context3(dec);
  avcodec_parameters_to_context(s.codec, par);
  s.codec->thread_count = 1;
  s.codec->err_recognition = AV_EF_CRCCHECK;
  r = avcodec_open2(s.codec, dec, nullptr);
  if (r < 0) fail(path, "cannot open the decoder", r);
  if (s.codec->pix_fmt == AV_PIX_FMT_GRAY8) {
    s.format = PixelFormat::kMono8;
  } else if (s.codec->pix_fmt == AV_PIX_FMT_RGB24) {
    s.format = PixelFormat::kRgb8;
    s.packed_rgb = true;
  } else if (s.codec->pix_fmt == AV_PIX_FMT_BGR0 || s.codec->pix_fmt == AV_PIX_FMT_BGRA) {
    s.format = PixelFormat::kRgb8;
  } else {
    throw std::runtime_error(path.string() + ": pixel format " +
                             std::string(av_get_pix_fmt_name(s.codec->pix_fmt)
                                             ? av_get_pix_fmt_name(s.codec->pix_fmt)
                                             : "?") +
                             " is not one speechface writes (gray, rgb24 or bgr0)");
  }
  s.frame = av_frame_alloc();
  s.packet = av_packet_alloc();
}

VideoReader::~VideoReader() {
  av_packet_free(&impl_->packet);
  av_frame_free(&impl_->frame);
  avcodec_free_context(&impl_->codec);
  avformat_close_input(&impl_->fmt);
}

int VideoReader::width() const {
  return impl_->codec->width;
}
int VideoReader::height() const {
  return impl_->codec->height;
}
PixelFormat VideoReader::format() const {
  return impl_->format;
}
int64_t VideoReader::frames_read() const {
  return impl_->frames;
}

bool VideoReader::read(Image& out) {
  Impl& s = *impl_;
  while (true) {
    int r = avcodec_receive_frame(s.codec, s.frame);
    if (r == 0) break;
    if (r == AVERROR_EOF) return false;
    if (r != AVERROR(EAGAIN)) {
      fail(s.path, "frame " + std::to_string(s.frames) + " is damaged", r);
    }
    if (s.flushing) return false;
    r = av_read_frame(s.fmt, s.packet);
    if (r < 0) {
      // End of file, or a file cut short: decode what is buffered.
      s.flushing = true;
      avcodec_send_packet(s.codec, nullptr);
      continue;
    }
    if (s.packet->stream_index == s.stream) {
      r = avcodec_send_packet(s.codec, s.packet);
      if (r < 0 && r != AVERROR(EAGAIN)) {
        av_packet_unref(s.packet);
        fail(s.path, "frame " + std::to_string(s.frames) + " is damaged", r);
      }
    }
    av_packet_unref(s.packet);
  }
  if (s.frame->width != s.codec->width || s.frame->height != s.codec->height ||
      (s.frame->decode_error_flags != 0) || (s.frame->flags & AV_FRAME_FLAG_CORRUPT)) {
    fail(s.path, "frame " + std::to_string(s.frames) + " is damaged", AVERROR_INVALIDDATA);
  }
  out = Image(s.frame->width, s.frame->height, s.format);
  for (int y = 0; y < out.height; ++y) {
    const uint8_t* src = s.frame->data[0] + static_cast<ptrdiff_t>(y) * s.frame->linesize[0];
    uint8_t* dst = out.row(y);
    if (s.format == PixelFormat::kMono8 || s.packed_rgb) {
      std::copy(src, src + out.stride(), dst);
    } else {
      for (int x = 0; x < out.width; ++x) {
        dst[3 * x + 0] = src[4 * x + 2];
        dst[3 * x + 1] = src[4 * x + 1];
        dst[3 * x + 2] = src[4 * x + 0];
      }
    }
  }
  av_frame_unref(s.frame);
  ++s.frames;
  return true;
}

}  // namespace speechface::capture::detail
