#include "frame_prefetch.h"

#include <exception>
#include <utility>

namespace topocover {

FramePrefetch::FramePrefetch(FrameSource source, FrameParts parts, const cv::Mat* current,
                             int depth)
    : source_(std::move(source)),
      parts_(parts),
      depth_(static_cast<std::size_t>(std::max(1, depth))),
      range_(source_.range()),
      total_(source_.total()) {
  threaded_ = !source_.DecodesOnManyThreads();
  if (current) {
    ready_.push_back(Take(*current, 0, threaded_));
    next_index_ = 1;
  }
  if (threaded_) thread_ = std::thread([this] { Run(); });
}

FramePrefetch::~FramePrefetch() {
  if (!threaded_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

DecodedFrame FramePrefetch::Take(const cv::Mat& grey, long long index, bool copy) {
  // The source's buffers are valid until its next read.
  DecodedFrame f;
  f.grey = copy ? grey.clone() : grey;
  if (parts_.full_range)
    f.grey_full = range_ == LumaRange::kFull ? f.grey : source_.FullRange(grey);
  f.t_s = source_.TimeOf(index);
  cv::Mat cb, cr;
  if (parts_.chroma && source_.Chroma(&cb, &cr)) {
    f.cb = copy ? cb.clone() : cb;
    f.cr = copy ? cr.clone() : cr;
  }
  return f;
}

void FramePrefetch::Run() {
  std::string why;
  try {
    cv::Mat grey;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [this] { return stop_ || ready_.size() < depth_; });
        if (stop_) break;
      }
      if (!source_.Read(&grey)) {
        why = source_.damage();
        break;
      }
      DecodedFrame f = Take(grey, next_index_++, true);
      std::lock_guard<std::mutex> lock(mutex_);
      ready_.push_back(std::move(f));
      changed_.notify_all();
    }
  } catch (const std::exception& e) {
    why = std::string("the frames cannot be read further: ") + e.what();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  done_ = true;
  damage_ = why;
  changed_.notify_all();
}

bool FramePrefetch::Next(DecodedFrame* frame) {
  if (!threaded_) {
    if (!ready_.empty()) {  // the frame handed in at construction
      *frame = std::move(ready_.front());
      ready_.pop_front();
      return true;
    }
    if (done_) return false;
    cv::Mat grey;
    try {
      if (source_.Read(&grey)) {
        *frame = Take(grey, next_index_++, false);
        return true;
      }
      damage_ = source_.damage();
    } catch (const std::exception& e) {
      damage_ = std::string("the frames cannot be read further: ") + e.what();
    }
    done_ = true;
    return false;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return !ready_.empty() || done_; });
  if (ready_.empty()) return false;
  *frame = std::move(ready_.front());
  ready_.pop_front();
  changed_.notify_all();
  return true;
}

std::string FramePrefetch::damage() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return damage_;
}

}  // namespace topocover
