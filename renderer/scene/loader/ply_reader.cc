// A small PLY reader. Debian packages no PLY library short of Assimp, which
// would pull in a dozen importers for this one format; the format is simple
// enough to read exactly, and the fuzz target covers this reader too.
#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/scene/loader/mesh_io.h"

namespace bdlc {
namespace {

enum class Format { kAscii, kBinaryLE, kBinaryBE };
enum class Scalar { kI8, kU8, kI16, kU16, kI32, kU32, kF32, kF64 };

bool ParseScalar(const std::string& s, Scalar* out) {
  static const std::pair<const char*, Scalar> kNames[] = {
      {"char", Scalar::kI8},    {"int8", Scalar::kI8},     {"uchar", Scalar::kU8},
      {"uint8", Scalar::kU8},   {"short", Scalar::kI16},   {"int16", Scalar::kI16},
      {"ushort", Scalar::kU16}, {"uint16", Scalar::kU16},  {"int", Scalar::kI32},
      {"int32", Scalar::kI32},  {"uint", Scalar::kU32},    {"uint32", Scalar::kU32},
      {"float", Scalar::kF32},  {"float32", Scalar::kF32}, {"double", Scalar::kF64},
      {"float64", Scalar::kF64}};
  for (const auto& [name, type] : kNames)
    if (s == name) {
      *out = type;
      return true;
    }
  return false;
}

size_t ScalarSize(Scalar s) {
  switch (s) {
    case Scalar::kI8: case Scalar::kU8: return 1;
    case Scalar::kI16: case Scalar::kU16: return 2;
    case Scalar::kI32: case Scalar::kU32: case Scalar::kF32: return 4;
    case Scalar::kF64: return 8;
  }
  return 0;
}

struct PlyProperty {
  std::string name;
  Scalar type;
  bool is_list = false;
  Scalar count_type = Scalar::kU8;
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> props;
};

class Reader {
 public:
  Reader(const std::string& path, std::string data, size_t offset, Format format)
      : path_(path), data_(std::move(data)), pos_(offset), format_(format) {
    if (format_ == Format::kAscii) text_.str(data_.substr(offset));
  }

  double Read(Scalar s) {
    if (format_ == Format::kAscii) {
      double v;
      if (!(text_ >> v)) ThrowInputError(path_, "PLY data ends early or holds a non-number");
      return v;
    }
    size_t n = ScalarSize(s);
    if (pos_ + n > data_.size()) ThrowInputError(path_, "PLY data ends early (truncated file?)");
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, n);
    pos_ += n;
    bool swap = (format_ == Format::kBinaryBE) == (std::endian::native == std::endian::little);
    if (swap) std::reverse(b, b + n);
    switch (s) {
      case Scalar::kI8: return double(int8_t(b[0]));
      case Scalar::kU8: return double(b[0]);
      case Scalar::kI16: { int16_t v; std::memcpy(&v, b, 2); return v; }
      case Scalar::kU16: { uint16_t v; std::memcpy(&v, b, 2); return v; }
      case Scalar::kI32: { int32_t v; std::memcpy(&v, b, 4); return v; }
      case Scalar::kU32: { uint32_t v; std::memcpy(&v, b, 4); return v; }
      case Scalar::kF32: { float v; std::memcpy(&v, b, 4); return v; }
      case Scalar::kF64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0;
  }

 private:
  std::string path_, data_;
  size_t pos_;
  Format format_;
  std::istringstream text_;
};

}  // namespace

TriangleMesh LoadPly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) ThrowInputError(path, "cannot open PLY file");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string data = ss.str();

  // Header: line by line up to "end_header".
  size_t pos = 0;
  int line_no = 0;
  auto next_line = [&]() -> std::string {
    size_t end = data.find('\n', pos);
    if (end == std::string::npos) ThrowInputError(path, "PLY header has no end_header line");
    std::string line = data.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = end + 1;
    ++line_no;
    return line;
  };
  auto where = [&] { return path + ":" + std::to_string(line_no); };
  if (next_line() != "ply") ThrowInputError(where(), "not a PLY file (first line is not 'ply')");
  Format format = Format::kAscii;
  bool have_format = false;
  std::vector<PlyElement> elements;
  for (;;) {
    std::istringstream ls(next_line());
    std::string word;
    ls >> word;
    if (word == "end_header") break;
    if (word.empty() || word == "comment" || word == "obj_info") continue;
    if (word == "format") {
      std::string f, version;
      ls >> f >> version;
      if (f == "ascii") format = Format::kAscii;
      else if (f == "binary_little_endian") format = Format::kBinaryLE;
      else if (f == "binary_big_endian") format = Format::kBinaryBE;
      else ThrowInputError(where(), "unknown PLY format '{}'", f);
      have_format = true;
    } else if (word == "element") {
      PlyElement e;
      if (!(ls >> e.name >> e.count)) ThrowInputError(where(), "malformed element line");
      elements.push_back(e);
    } else if (word == "property") {
      if (elements.empty()) ThrowInputError(where(), "property before any element");
      PlyProperty p;
      std::string t;
      ls >> t;
      if (t == "list") {
        std::string ct, it;
        ls >> ct >> it >> p.name;
        if (!ParseScalar(ct, &p.count_type) || !ParseScalar(it, &p.type))
          ThrowInputError(where(), "unknown list type '{} {}'", ct, it);
        p.is_list = true;
      } else {
        if (!ParseScalar(t, &p.type)) ThrowInputError(where(), "unknown property type '{}'", t);
        ls >> p.name;
      }
      if (p.name.empty()) ThrowInputError(where(), "property without a name");
      elements.back().props.push_back(p);
    } else {
      ThrowInputError(where(), "unexpected header keyword '{}'", word);
    }
  }
  if (!have_format) ThrowInputError(path, "PLY header lacks a format line");

  TriangleMesh mesh;
  Reader reader(path, std::move(data), pos, format);
  bool seen_vertices = false;
  for (const PlyElement& e : elements) {
    if (e.name == "vertex") {
      // Guard against absurd counts before reserving memory.
      if (e.count > (1ull << 31)) ThrowInputError(path, "PLY vertex count {} is too large", e.count);
      int ix = -1, iy = -1, iz = -1, inx = -1, iny = -1, inz = -1, iu = -1, iv = -1;
      for (int i = 0; i < int(e.props.size()); ++i) {
        const std::string& n = e.props[i].name;
        if (e.props[i].is_list) continue;
        if (n == "x") ix = i;
        else if (n == "y") iy = i;
        else if (n == "z") iz = i;
        else if (n == "nx") inx = i;
        else if (n == "ny") iny = i;
        else if (n == "nz") inz = i;
        else if (n == "u" || n == "s" || n == "texture_u" || n == "texture_s") iu = i;
        else if (n == "v" || n == "t" || n == "texture_v" || n == "texture_t") iv = i;
      }
      if (ix < 0 || iy < 0 || iz < 0) ThrowInputError(path, "PLY vertices lack x, y or z");
      bool normals = inx >= 0 && iny >= 0 && inz >= 0, uvs = iu >= 0 && iv >= 0;
      std::vector<double> values(e.props.size());
      for (uint64_t k = 0; k < e.count; ++k) {
        for (size_t i = 0; i < e.props.size(); ++i) {
          const PlyProperty& p = e.props[i];
          if (p.is_list) {
            double n = reader.Read(p.count_type);
            for (int64_t j = 0; j < int64_t(n); ++j) reader.Read(p.type);
          } else {
            values[i] = reader.Read(p.type);
          }
        }
        mesh.positions.emplace_back(float(values[ix]), float(values[iy]), float(values[iz]));
        if (normals) mesh.normals.emplace_back(float(values[inx]), float(values[iny]), float(values[inz]));
        if (uvs) mesh.uvs.emplace_back(float(values[iu]), float(values[iv]));
      }
      seen_vertices = true;
    } else if (e.name == "face") {
      if (!seen_vertices) ThrowInputError(path, "PLY faces come before vertices");
      int list = -1;
      for (int i = 0; i < int(e.props.size()); ++i)
        if (e.props[i].is_list &&
            (e.props[i].name == "vertex_indices" || e.props[i].name == "vertex_index"))
          list = i;
      if (list < 0) ThrowInputError(path, "PLY faces lack a vertex_indices list");
      std::vector<uint32_t> poly;
      for (uint64_t k = 0; k < e.count; ++k) {
        for (int i = 0; i < int(e.props.size()); ++i) {
          const PlyProperty& p = e.props[i];
          if (!p.is_list) {
            reader.Read(p.type);
            continue;
          }
          double n = reader.Read(p.count_type);
          if (n < 0 || n > 1e6) ThrowInputError(path, "PLY face {} has {} vertices", k, n);
          poly.clear();
          for (int64_t j = 0; j < int64_t(n); ++j) {
            double idx = reader.Read(p.type);
            if (i != list) continue;
            if (idx < 0 || idx >= double(mesh.positions.size()))
              ThrowInputError(path, "PLY face {} refers to vertex {} of {}", k, idx,
                              mesh.positions.size());
            poly.push_back(uint32_t(idx));
          }
          if (i != list) continue;
          for (size_t j = 2; j < poly.size(); ++j) {
            mesh.indices.push_back(poly[0]);
            mesh.indices.push_back(poly[j - 1]);
            mesh.indices.push_back(poly[j]);
          }
        }
      }
    } else {
      // Skip elements we do not use, value by value (lists have variable size).
      for (uint64_t k = 0; k < e.count; ++k)
        for (const PlyProperty& p : e.props) {
          if (p.is_list) {
            double n = reader.Read(p.count_type);
            for (int64_t j = 0; j < int64_t(n); ++j) reader.Read(p.type);
          } else {
            reader.Read(p.type);
          }
        }
    }
  }
  if (mesh.indices.empty()) ThrowInputError(path, "PLY file has no faces");
  return mesh;
}

}  // namespace bdlc
