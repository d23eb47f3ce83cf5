#include "coordinator/preview.h"

#include <filesystem>

#include <spdlog/spdlog.h>

#include "renderer/image/image_io.h"

namespace bdlc {

Preview::Preview(std::string path, std::chrono::milliseconds interval)
    : path_(std::move(path)), interval_(interval), last_(std::chrono::steady_clock::now() - interval) {
  if (path_.empty()) return;
  writer_ = std::thread([this] {
    std::unique_lock<std::mutex> lock(mu_);
    for (;;) {
      cv_.wait(lock, [&] { return stop_ || pending_; });
      if (pending_) {
        Image image = std::move(*pending_);
        pending_.reset();
        lock.unlock();
        Write(image);
        lock.lock();
      } else if (stop_) {
        return;
      }
    }
  });
}

Preview::~Preview() {
  if (!writer_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  writer_.join();
}

void Preview::Offer(const Image& image) {
  if (path_.empty()) return;
  auto now = std::chrono::steady_clock::now();
  if (now - last_ < interval_) return;
  last_ = now;
  {
    std::lock_guard<std::mutex> lock(mu_);
    pending_ = image;  // a newer copy replaces one not yet written
  }
  cv_.notify_all();
}

void Preview::Write(const Image& image) const {
  try {
    std::string ext = std::filesystem::path(path_).extension().string();
    if (ext == ".png") {
      std::string part = path_ + ".part";
      WritePng(part, image);
      std::filesystem::rename(part, path_);
    } else {
      WriteExr(path_, image);
    }
  } catch (const std::exception& e) {
    spdlog::warn("preview {}: {}", path_, e.what());
  }
}

}  // namespace bdlc
