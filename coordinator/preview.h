// `--preview FILE`: the finished tiles so far (the rest black), written
// every few seconds while the frame renders — EXR or PNG by the file's
// extension, whole and renamed, so a viewer never reads half a file. The
// copy is taken on the render's thread; a writer thread does the I/O.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "renderer/image/image.h"

namespace bdlc {

class Preview {
 public:
  // An empty `path`: no preview.
  explicit Preview(std::string path, std::chrono::milliseconds interval = std::chrono::seconds(3));
  ~Preview();  // writes the last snapshot taken, then stops
  Preview(const Preview&) = delete;
  Preview& operator=(const Preview&) = delete;

  // Copies `image` for writing when the interval has passed since the last copy.
  void Offer(const Image& image);

 private:
  void Write(const Image& image) const;

  const std::string path_;
  const std::chrono::milliseconds interval_;
  std::chrono::steady_clock::time_point last_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::optional<Image> pending_;
  bool stop_ = false;
  std::thread writer_;
};

}  // namespace bdlc
