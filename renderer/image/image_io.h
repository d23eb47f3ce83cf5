// Reading and writing images: OpenEXR (float32 RGB, with metadata), Radiance
// HDR (read), PNG previews (tone-mapped sRGB, write).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "renderer/image/image.h"

namespace bdlc {

// Metadata stored as string attributes in the EXR header, prefixed "bdlc/".
using ImageMetadata = std::map<std::string, std::string>;

// Writes to `path` via a temporary file and rename, so a reader never sees a
// partial image. Throws InputError on failure.
void WriteExr(const std::string& path, const Image& image, const ImageMetadata& metadata = {});
// Reads R, G, B (missing channels read as 0; Y-only images as grey).
Image ReadExr(const std::string& path, ImageMetadata* metadata = nullptr);
// Reads .exr or .hdr by extension.
Image ReadImage(const std::string& path);
// Tone map: x·2^exposure, clamp to [0,1], sRGB transfer curve, 8 bit.
void WritePng(const std::string& path, const Image& image, float exposure_stops = 0);
// That tone map's RGB bytes, three per pixel, row-major.
std::vector<uint8_t> ToneMap(const Image& image, float exposure_stops = 0);
// A PNG file's bytes, in memory, of 8-bit RGB rows (stb_image_write).
std::string EncodePng(int width, int height, const std::vector<uint8_t>& rgb);

}  // namespace bdlc
