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

bool FramePrefetch::ReadNext(DecodedFrame* frame, bool copy, std::string* why) {
  try {
    cv::Mat grey;
    if (source_.Read(&grey)) {
      *frame = Take(grey, next_index_++, copy);
      return true;
    }
    *why = source_.damage();
  } catch (const std::exception& e) {
    *why = std::string("the frames cannot be read further: ") + e.what();
  }
  return false;
}

void FramePrefetch::Run() {
  std::string why;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return stop_ || ready_.size() < depth_; });
      if (stop_) break;
    }
    DecodedFrame f;
    if (!ReadNext(&f, true, &why)) break;
    std::lock_guard<std::mutex> lock(mutex_);
    ready_.push_back(std::move(f));
    changed_.notify_all();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  done_ = true;
  damage_ = why;
  changed_.notify_all();
}

bool FramePrefetch::Next(DecodedFrame* frame) {
  std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
  if (threaded_) {
    lock.lock();
    changed_.wait(lock, [this] { return !ready_.empty() || done_; });
  } else if (ready_.empty() && !done_) {
    // No decoder thread: read here, straight from the source's buffers.
    if (ReadNext(frame, false, &damage_)) return true;
    done_ = true;
  }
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
