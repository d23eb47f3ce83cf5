#include "renderer/image/image_io.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <stb_image.h>
#include <stb_image_write.h>

#include "renderer/core/error.h"
#include "renderer/image/srgb.h"

namespace bdlc {
namespace {

std::string TempPath(const std::string& path) { return path + ".part"; }

void CommitFile(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) ThrowInputError(path, "cannot rename {} into place: {}", tmp, ec.message());
}


}  // namespace

void WriteExr(const std::string& path, const Image& image, const ImageMetadata& metadata) {
  std::string tmp = TempPath(path);
  try {
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const char* c : {"R", "G", "B"}) header.channels().insert(c, Imf::Channel(Imf::FLOAT));
    for (const auto& [key, value] : metadata)
      header.insert("bdlc/" + key, Imf::StringAttribute(value));
    Imf::OutputFile file(tmp.c_str(), header);
    Imf::FrameBuffer fb;
    char* base = reinterpret_cast<char*>(const_cast<Color*>(image.pixels.data()));
    size_t xs = sizeof(Color), ys = sizeof(Color) * image.width;
    fb.insert("R", Imf::Slice(Imf::FLOAT, base + offsetof(Color, r), xs, ys));
    fb.insert("G", Imf::Slice(Imf::FLOAT, base + offsetof(Color, g), xs, ys));
    fb.insert("B", Imf::Slice(Imf::FLOAT, base + offsetof(Color, b), xs, ys));
    file.setFrameBuffer(fb);
    file.writePixels(image.height);
  } catch (const std::exception& e) {
    std::remove(tmp.c_str());
    ThrowInputError(path, "cannot write OpenEXR image: {}", e.what());
  }
  CommitFile(tmp, path);
}

Image ReadExr(const std::string& path, ImageMetadata* metadata) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
    Image image(w, h);
    const Imf::ChannelList& channels = file.header().channels();
    bool grey = !channels.findChannel("R") && channels.findChannel("Y");
    Imf::FrameBuffer fb;
    char* base = reinterpret_cast<char*>(image.pixels.data()) -
                 (size_t(dw.min.x) + size_t(dw.min.y) * w) * sizeof(Color);
    size_t xs = sizeof(Color), ys = sizeof(Color) * w;
    if (grey) {
      fb.insert("Y", Imf::Slice(Imf::FLOAT, base + offsetof(Color, r), xs, ys));
    } else {
      fb.insert("R", Imf::Slice(Imf::FLOAT, base + offsetof(Color, r), xs, ys));
      fb.insert("G", Imf::Slice(Imf::FLOAT, base + offsetof(Color, g), xs, ys));
      fb.insert("B", Imf::Slice(Imf::FLOAT, base + offsetof(Color, b), xs, ys));
    }
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    if (grey)
      for (Color& c : image.pixels) c = Color(c.r);
    if (metadata) {
      for (auto it = file.header().begin(); it != file.header().end(); ++it) {
        std::string name = it.name();
        if (name.rfind("bdlc/", 0) != 0) continue;
        if (auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
          (*metadata)[name.substr(5)] = s->value();
      }
    }
    return image;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    ThrowInputError(path, "cannot read OpenEXR image: {}", e.what());
  }
}

Image ReadImage(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(c));
  if (ext == ".exr") return ReadExr(path);
  if (ext == ".hdr" || ext == ".rgbe") {
    int w, h, n;
    float* data = stbi_loadf(path.c_str(), &w, &h, &n, 3);
    if (!data) ThrowInputError(path, "cannot read Radiance HDR image: {}", stbi_failure_reason());
    Image image(w, h);
    for (size_t i = 0; i < image.pixels.size(); ++i)
      image.pixels[i] = Color(data[3 * i], data[3 * i + 1], data[3 * i + 2]);
    stbi_image_free(data);
    return image;
  }
  ThrowInputError(path, "unsupported image format '{}' (expected .exr or .hdr)", ext);
}

std::vector<uint8_t> ToneMap(const Image& image, float exposure_stops) {
  float scale = std::exp2(exposure_stops);
  std::vector<uint8_t> bytes(image.pixels.size() * 3);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      float v = image.pixels[i][c] * scale;
      if (!std::isfinite(v)) v = 0;
      bytes[3 * i + c] = static_cast<uint8_t>(std::lround(LinearToSrgb(v) * 255.f));
    }
  }
  return bytes;
}

void WritePng(const std::string& path, const Image& image, float exposure_stops) {
  std::vector<uint8_t> bytes = ToneMap(image, exposure_stops);
  std::string tmp = TempPath(path);
  if (!stbi_write_png(tmp.c_str(), image.width, image.height, 3, bytes.data(), image.width * 3))
    ThrowInputError(path, "cannot write PNG image");
  CommitFile(tmp, path);
}

std::string EncodePng(int width, int height, const std::vector<uint8_t>& rgb) {
  std::string png;
  auto append = [](void* out, void* data, int size) { static_cast<std::string*>(out)->append(static_cast<const char*>(data), size_t(size)); };
  if (rgb.size() != size_t(width) * height * 3 ||
      !stbi_write_png_to_func(append, &png, width, height, 3, rgb.data(), width * 3))
    throw std::runtime_error("cannot encode a " + std::to_string(width) + "x" + std::to_string(height) + " PNG");
  return png;
}

}  // namespace bdlc
