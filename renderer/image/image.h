// A linear RGB float image, row-major, origin at the top-left.
#pragma once

#include <vector>

#include "renderer/core/vec.h"

namespace bdlc {

struct Image {
  int width = 0, height = 0;
  std::vector<Color> pixels;

  Image() = default;
  Image(int w, int h) : width(w), height(h), pixels(size_t(w) * h) {}
  Color& at(int x, int y) { return pixels[size_t(y) * width + x]; }
  const Color& at(int x, int y) const { return pixels[size_t(y) * width + x]; }
};

}  // namespace bdlc
