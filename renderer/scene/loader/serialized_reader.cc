#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include <zlib.h>

#include "renderer/core/error.h"
#include "renderer/scene/loader/mesh_io.h"

namespace bdlc {
namespace {

constexpr uint16_t kMagic = 0x041C;
constexpr uint32_t kHasNormals = 0x0001, kHasTexcoords = 0x0002, kHasColors = 0x0008,
                   kDoublePrecision = 0x2000;

template <typename T>
T ReadLE(const std::string& path, const std::string& d, size_t off) {
  if (off + sizeof(T) > d.size()) ThrowInputError(path, "serialized file is truncated");
  T v;
  std::memcpy(&v, d.data() + off, sizeof(T));  // the format is little-endian, like this host
  return v;
}

// Inflates one zlib stream starting at `off`, up to its end marker.
std::string Inflate(const std::string& path, const std::string& d, size_t off) {
  z_stream zs{};
  if (inflateInit(&zs) != Z_OK) ThrowInputError(path, "zlib initialisation failed");
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(d.data() + off));
  zs.avail_in = uInt(d.size() - off);
  std::string out;
  char buf[1 << 16];
  int rc;
  do {
    zs.next_out = reinterpret_cast<Bytef*>(buf);
    zs.avail_out = sizeof buf;
    rc = inflate(&zs, Z_NO_FLUSH);
    if (rc != Z_OK && rc != Z_STREAM_END) {
      inflateEnd(&zs);
      ThrowInputError(path, "corrupt compressed mesh data ({})", zs.msg ? zs.msg : "zlib error");
    }
    out.append(buf, sizeof buf - zs.avail_out);
    if (out.size() > (size_t(1) << 34)) {
      inflateEnd(&zs);
      ThrowInputError(path, "mesh data inflates beyond 16 GiB");
    }
  } while (rc != Z_STREAM_END && zs.avail_in > 0);
  inflateEnd(&zs);
  if (rc != Z_STREAM_END) ThrowInputError(path, "compressed mesh data is truncated");
  return out;
}

}  // namespace

TriangleMesh LoadSerialized(const std::string& path, int shape_index) {
  std::ifstream in(path, std::ios::binary);
  if (!in) ThrowInputError(path, "cannot open serialized mesh file");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string d = ss.str();
  if (ReadLE<uint16_t>(path, d, 0) != kMagic) ThrowInputError(path, "not a Mitsuba serialized file");
  uint16_t version = ReadLE<uint16_t>(path, d, 2);
  if (version != 3 && version != 4)
    ThrowInputError(path, "unsupported serialized format version {}", version);
  if (shape_index < 0) ThrowInputError(path, "shape_index {} is negative", shape_index);

  size_t offset = 0;
  if (shape_index > 0) {
    uint32_t count = ReadLE<uint32_t>(path, d, d.size() - 4);
    if (uint32_t(shape_index) >= count)
      ThrowInputError(path, "shape_index {} out of range: the file holds {} meshes", shape_index,
                      count);
    size_t entry = version == 4 ? 8 : 4;
    size_t table = d.size() - 4 - entry * (count - shape_index);
    offset = version == 4 ? ReadLE<uint64_t>(path, d, table) : ReadLE<uint32_t>(path, d, table);
    if (ReadLE<uint16_t>(path, d, offset) != kMagic)
      ThrowInputError(path, "corrupt sub-mesh table (bad header at offset {})", offset);
  }
  std::string z = Inflate(path, d, offset + 4);
  size_t p = 0;
  uint32_t flags = ReadLE<uint32_t>(path, z, p);
  p += 4;
  if (version == 4) {
    size_t end = z.find('\0', p);
    if (end == std::string::npos) ThrowInputError(path, "unterminated mesh name");
    p = end + 1;
  }
  uint64_t nv = ReadLE<uint64_t>(path, z, p), nt = ReadLE<uint64_t>(path, z, p + 8);
  p += 16;
  bool dp = flags & kDoublePrecision;
  size_t fs = dp ? 8 : 4;
  size_t needed = nv * 3 * fs * (1 + bool(flags & kHasNormals) + bool(flags & kHasColors)) +
                  nv * 2 * fs * bool(flags & kHasTexcoords) + nt * 3 * (nv > 0xFFFFFFFFull ? 8 : 4);
  if (nv > (1ull << 32) || nt > (1ull << 32) || p + needed > z.size())
    ThrowInputError(path, "mesh {} claims {} vertices and {} triangles, more than its data holds",
                    shape_index, nv, nt);
  auto real = [&](size_t off) {
    return dp ? float(ReadLE<double>(path, z, off)) : ReadLE<float>(path, z, off);
  };
  TriangleMesh mesh;
  mesh.positions.resize(nv);
  for (size_t i = 0; i < nv; ++i, p += 3 * fs)
    mesh.positions[i] = Vec3(real(p), real(p + fs), real(p + 2 * fs));
  if (flags & kHasNormals) {
    mesh.normals.resize(nv);
    for (size_t i = 0; i < nv; ++i, p += 3 * fs)
      mesh.normals[i] = Vec3(real(p), real(p + fs), real(p + 2 * fs));
  }
  if (flags & kHasTexcoords) {
    mesh.uvs.resize(nv);
    for (size_t i = 0; i < nv; ++i, p += 2 * fs) mesh.uvs[i] = Vec2(real(p), real(p + fs));
  }
  if (flags & kHasColors) p += nv * 3 * fs;
  mesh.indices.resize(nt * 3);
  for (size_t i = 0; i < nt * 3; ++i) {
    uint64_t idx;
    if (nv > 0xFFFFFFFFull) {
      idx = ReadLE<uint64_t>(path, z, p);
      p += 8;
    } else {
      idx = ReadLE<uint32_t>(path, z, p);
      p += 4;
    }
    if (idx >= nv) ThrowInputError(path, "triangle refers to vertex {} of {}", idx, nv);
    mesh.indices[i] = uint32_t(idx);
  }
  return mesh;
}

}  // namespace bdlc
