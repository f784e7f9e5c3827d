#include "topocover/vision/video_reader.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <opencv2/core.hpp>

#include <array>
#include <cmath>
#include <filesystem>

namespace topocover {
namespace {

std::string AvError(int code) {
  std::array<char, AV_ERROR_MAX_STRING_SIZE> text{};
  av_strerror(code, text.data(), text.size());
  return text.data();
}

// Full-range ("JPEG") luma: the deprecated yuvj formats (what MJPEG decodes to),
// grey, and any frame that says so.
bool IsFullRange(const AVFrame& f) {
  if (f.color_range == AVCOL_RANGE_JPEG) return true;
  if (f.color_range == AVCOL_RANGE_MPEG) return false;
  switch (f.format) {
    case AV_PIX_FMT_YUVJ420P:
    case AV_PIX_FMT_YUVJ422P:
    case AV_PIX_FMT_YUVJ444P:
    case AV_PIX_FMT_YUVJ440P:
    case AV_PIX_FMT_YUVJ411P:
    case AV_PIX_FMT_GRAY8:
      return true;
    default:
      return false;
  }
}

// An 8-bit luma plane, one byte per pixel, in plane 0: the frame can be used as
// it is (planar and semi-planar YUV, grey).
bool HasLumaPlane(AVPixelFormat format) {
  const AVPixFmtDescriptor* d = av_pix_fmt_desc_get(format);
  if (!d || d->nb_components < 1) return false;
  if (d->flags & (AV_PIX_FMT_FLAG_RGB | AV_PIX_FMT_FLAG_PAL | AV_PIX_FMT_FLAG_HWACCEL |
                  AV_PIX_FMT_FLAG_BITSTREAM | AV_PIX_FMT_FLAG_BE)) {
    return false;
  }
  const AVComponentDescriptor& y = d->comp[0];
  return y.plane == 0 && y.step == 1 && y.depth == 8 && y.shift == 0 && y.offset == 0;
}

// Cb and Cr in planes 1 and 2 of their own, one byte per sample (planar YUV).
bool HasChromaPlanes(AVPixelFormat format) {
  const AVPixFmtDescriptor* d = av_pix_fmt_desc_get(format);
  if (!d || d->nb_components < 3 || !HasLumaPlane(format)) return false;
  for (int c = 1; c <= 2; ++c) {
    const AVComponentDescriptor& p = d->comp[c];
    if (p.plane != c || p.step != 1 || p.depth != 8 || p.shift != 0 || p.offset != 0)
      return false;
  }
  return true;
}

}  // namespace

void StretchToFullRange(const cv::Mat& limited, cv::Mat* full) {
  // convertTo is vectorised and rounds and saturates as asked.
  limited.convertTo(*full, CV_8U, 255.0 / 219.0, -16.0 * 255.0 / 219.0);
}

void StretchChromaToFullRange(const cv::Mat& limited, cv::Mat* full) {
  limited.convertTo(*full, CV_8U, 255.0 / 224.0, 128.0 - 128.0 * 255.0 / 224.0);
}

struct VideoReader::State {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVPacket* packet = nullptr;
  AVFrame* frame = nullptr;
  SwsContext* sws = nullptr;
  int sws_format = -1;  // the source format `sws` was set up for
  int stream = -1;
  AVRational time_base{0, 1};
  std::int64_t start_pts = 0;
  double fps = 0;
  long long frame_count = 0;
  long long index = -1;  // of the frame last read
  double time_s = 0;
  bool draining = false;    // the demuxer is done; the decoder gives what it holds
  bool intra_only = false;  // every frame decodes on its own
  int bad_packets = 0;      // consecutive packets the decoder refused
  std::string damage;
  LumaRange range = LumaRange::kFull;             // of the frame last read
  cv::Mat converted, converted_cb, converted_cr;  // swscale's YUV 4:4:4
  cv::Mat cb, cr;  // the chroma planes of the frame last read (empty: none)

  ~State() {
    sws_freeContext(sws);
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
    avformat_close_input(&format);
  }
};

VideoReader::VideoReader(std::unique_ptr<State> state) : s_(std::move(state)) {}
VideoReader::VideoReader(VideoReader&&) noexcept = default;
VideoReader& VideoReader::operator=(VideoReader&&) noexcept = default;
VideoReader::~VideoReader() = default;

Result<VideoReader> VideoReader::Open(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return Error{"no such video file", path};
  av_log_set_level(AV_LOG_QUIET);  // errors come back as values, not on stderr
  auto s = std::make_unique<State>();
  if (int r = avformat_open_input(&s->format, path.c_str(), nullptr, nullptr); r < 0) {
    return Error{"cannot open the video (not a format FFmpeg reads: " + AvError(r) + ")",
                 path};
  }
  if (int r = avformat_find_stream_info(s->format, nullptr); r < 0)
    return Error{"cannot read the video's streams: " + AvError(r), path};
  const AVCodec* decoder = nullptr;
  s->stream = av_find_best_stream(s->format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
  if (s->stream < 0 || !decoder) {
    return Error{s->stream == AVERROR_DECODER_NOT_FOUND
                     ? "no decoder for the video's codec"
                     : "the file has no video stream",
                 path};
  }
  AVStream* st = s->format->streams[s->stream];
  s->codec = avcodec_alloc_context3(decoder);
  s->packet = av_packet_alloc();
  s->frame = av_frame_alloc();
  if (!s->codec || !s->packet || !s->frame) return Error{"out of memory", path};
  if (int r = avcodec_parameters_to_context(s->codec, st->codecpar); r < 0)
    return Error{"cannot set up the decoder: " + AvError(r), path};
  s->codec->thread_count = 0;  // as many as there are cores
  if (const AVCodecDescriptor* d = avcodec_descriptor_get(s->codec->codec_id))
    s->intra_only = (d->props & AV_CODEC_PROP_INTRA_ONLY) != 0;
  if (int r = avcodec_open2(s->codec, decoder, nullptr); r < 0)
    return Error{"cannot open the decoder: " + AvError(r), path};
  if (s->codec->width <= 0 || s->codec->height <= 0)
    return Error{"the video stream has no frame size", path};
  s->time_base = st->time_base;
  s->start_pts = st->start_time == AV_NOPTS_VALUE ? 0 : st->start_time;
  const AVRational rate = av_guess_frame_rate(s->format, st, nullptr);
  s->fps = rate.num > 0 && rate.den > 0 ? av_q2d(rate) : 0.0;
  s->frame_count = st->nb_frames;
  if (s->frame_count <= 0 && s->fps > 0) {
    double seconds = 0;
    if (st->duration != AV_NOPTS_VALUE)
      seconds = st->duration * av_q2d(st->time_base);
    else if (s->format->duration != AV_NOPTS_VALUE)
      seconds = static_cast<double>(s->format->duration) / AV_TIME_BASE;
    s->frame_count = static_cast<long long>(std::floor(seconds * s->fps + 0.5));
  }
  return VideoReader(std::move(s));
}

bool VideoReader::Skip() {
  State& s = *s_;
  if (!s.intra_only || s.draining) {
    cv::Mat unused;
    return Read(&unused);
  }
  for (;;) {
    const int read = av_read_frame(s.format, s.packet);
    if (read < 0) {
      if (read != AVERROR_EOF)
        s.damage = "the file cannot be read further: " + AvError(read);
      return false;
    }
    const bool ours = s.packet->stream_index == s.stream;
    av_packet_unref(s.packet);
    if (ours) {
      ++s.index;
      return true;
    }
  }
}

bool VideoReader::Read(cv::Mat* luma) {
  State& s = *s_;
  for (;;) {
    const int got = avcodec_receive_frame(s.codec, s.frame);
    if (got == 0) break;
    if (got == AVERROR_EOF) return false;
    if (got != AVERROR(EAGAIN)) {
      s.damage = "the decoder failed: " + AvError(got);
      return false;
    }
    if (s.draining) return false;
    const int read = av_read_frame(s.format, s.packet);
    if (read < 0) {
      if (read != AVERROR_EOF)
        s.damage = "the file cannot be read further: " + AvError(read);
      s.draining = true;
      avcodec_send_packet(s.codec, nullptr);
      continue;
    }
    if (s.packet->stream_index == s.stream) {
      const int sent = avcodec_send_packet(s.codec, s.packet);
      // A damaged packet is skipped, as players do; a long run of them ends the
      // stream.
      if (sent < 0 && sent != AVERROR(EAGAIN)) {
        if (++s.bad_packets >= 25) {
          s.damage = "the video's data cannot be decoded: " + AvError(sent);
          av_packet_unref(s.packet);
          return false;
        }
      } else {
        s.bad_packets = 0;
      }
    }
    av_packet_unref(s.packet);
  }
  const AVFrame& f = *s.frame;
  ++s.index;
  const std::int64_t pts = f.best_effort_timestamp;
  s.time_s = pts != AV_NOPTS_VALUE ? (pts - s.start_pts) * av_q2d(s.time_base)
             : s.fps > 0           ? s.index / s.fps
                                   : 0.0;
  const auto format = static_cast<AVPixelFormat>(f.format);
  if (HasLumaPlane(format)) {
    *luma = cv::Mat(f.height, f.width, CV_8UC1, f.data[0],
                    static_cast<std::size_t>(f.linesize[0]));
    s.range = IsFullRange(f) ? LumaRange::kFull : LumaRange::kLimited;
    s.cb.release();
    s.cr.release();
    if (HasChromaPlanes(format)) {
      const AVPixFmtDescriptor* d = av_pix_fmt_desc_get(format);
      const int cw = AV_CEIL_RSHIFT(f.width, d->log2_chroma_w),
                ch = AV_CEIL_RSHIFT(f.height, d->log2_chroma_h);
      s.cb = cv::Mat(ch, cw, CV_8UC1, f.data[1], static_cast<std::size_t>(f.linesize[1]));
      s.cr = cv::Mat(ch, cw, CV_8UC1, f.data[2], static_cast<std::size_t>(f.linesize[2]));
    }
    return true;
  }
  if (!s.sws || s.sws_format != f.format) {
    sws_freeContext(s.sws);
    s.sws = sws_getContext(f.width, f.height, format, f.width, f.height,
                           AV_PIX_FMT_YUV444P, SWS_POINT, nullptr, nullptr, nullptr);
    if (!s.sws) {
      s.damage = std::string("cannot convert frames of pixel format ") +
                 (av_get_pix_fmt_name(format) ? av_get_pix_fmt_name(format) : "?") +
                 " to YUV";
      return false;
    }
    s.sws_format = f.format;
    // Full-range YUV out, whatever the source's range.
    int* inv_table = nullptr;
    int* table = nullptr;
    int src_range = 0, dst_range = 0, brightness = 0, contrast = 0, saturation = 0;
    sws_getColorspaceDetails(s.sws, &inv_table, &src_range, &table, &dst_range,
                             &brightness, &contrast, &saturation);
    sws_setColorspaceDetails(s.sws, inv_table, IsFullRange(f) ? 1 : 0, table, 1,
                             brightness, contrast, saturation);
  }
  s.converted.create(f.height, f.width, CV_8UC1);
  s.converted_cb.create(f.height, f.width, CV_8UC1);
  s.converted_cr.create(f.height, f.width, CV_8UC1);
  uint8_t* dst[] = {s.converted.data, s.converted_cb.data, s.converted_cr.data};
  const int dst_stride[] = {static_cast<int>(s.converted.step),
                            static_cast<int>(s.converted_cb.step),
                            static_cast<int>(s.converted_cr.step)};
  sws_scale(s.sws, f.data, f.linesize, 0, f.height, dst, dst_stride);
  *luma = s.converted;
  s.cb = s.converted_cb;
  s.cr = s.converted_cr;
  s.range = LumaRange::kFull;
  return true;
}

bool VideoReader::Chroma(cv::Mat* cb, cv::Mat* cr) const {
  if (s_->cb.empty()) return false;
  *cb = s_->cb;
  *cr = s_->cr;
  return true;
}

LumaRange VideoReader::range() const { return s_->range; }
double VideoReader::time_s() const { return s_->time_s; }
double VideoReader::fps() const { return s_->fps; }
long long VideoReader::frame_count() const { return s_->frame_count; }
bool VideoReader::DecodesOnManyThreads() const {
  return s_->codec->active_thread_type != 0 && s_->codec->thread_count > 1;
}
int VideoReader::width() const { return s_->codec->width; }
int VideoReader::height() const { return s_->codec->height; }
const std::string& VideoReader::damage() const { return s_->damage; }

}  // namespace topocover
