#include "renderer/frame/scene_bundle.h"


#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "renderer/core/byte_io.h"
#include "renderer/core/error.h"
#include "renderer/core/sha256.h"

namespace bdlc {
namespace fs = std::filesystem;
namespace {

constexpr char kMagic[8] = {'B', 'D', 'L', 'C', 'S', 'B', 'N', 'D'};
constexpr uint32_t kVersion = 1;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) ThrowInputError(path, "cannot read a file of the scene");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

std::string SceneBundle::Digest() const {
  std::string manifest = main + '\n';
  for (const auto& [k, v] : defines) manifest += k + '=' + v + '\n';
  for (const BundleFile& f : files) manifest += f.path + ' ' + f.sha256 + '\n';
  return Sha256Hex(manifest);
}

uint64_t SceneBundle::bytes() const {
  uint64_t n = 0;
  for (const BundleFile& f : files) n += f.bytes.size();
  return n;
}

SceneBundle BundleScene(const std::string& xml, const SceneLoadOptions& options) {
  std::set<std::string> read;
  SceneLoadOptions recording = options;
  recording.locate = [&](const std::string& path) {
    std::string located = options.locate ? options.locate(path) : LocateOnDisk(path);
    if (!located.empty()) read.insert(path);
    return located;
  };
  LoadScene(xml, recording);
  SceneBundle b;
  b.main = xml;
  b.defines = options.defines;
  for (const std::string& path : read) {
    std::string located = options.locate ? options.locate(path) : LocateOnDisk(path);
    BundleFile f{path, "", ReadFile(located)};
    f.sha256 = Sha256Hex(f.bytes);
    b.files.push_back(std::move(f));
  }
  return b;
}

std::string SerializeSceneBundle(const SceneBundle& b) {
  ByteWriter w;
  w.PutHeader(kMagic, kVersion);
  w.PutString(b.main);
  w.Put(uint64_t(b.defines.size()));
  for (const auto& [k, v] : b.defines) {
    w.PutString(k);
    w.PutString(v);
  }
  w.Put(uint64_t(b.files.size()));
  for (const BundleFile& f : b.files) {
    w.PutString(f.path);
    w.PutString(f.sha256);
    w.PutString(f.bytes);
  }
  return std::move(w.out);
}

SceneBundle DeserializeSceneBundle(const std::string& data) {
  ByteReader r(data, "scene bundle");
  r.ExpectHeader(kMagic, kVersion);
  SceneBundle b;
  b.main = r.GetString();
  for (uint64_t n = r.Get<uint64_t>(), i = 0; i < n; ++i) {
    std::string k = r.GetString();
    b.defines[k] = r.GetString();
  }
  for (uint64_t n = r.Get<uint64_t>(), i = 0; i < n; ++i) {
    BundleFile f;
    f.path = r.GetString();
    f.sha256 = r.GetString();
    f.bytes = r.GetString();
    if (Sha256Hex(f.bytes) != f.sha256)
      ThrowInputError("scene bundle", "file '{}' does not match its SHA-256", f.path);
    b.files.push_back(std::move(f));
  }
  if (!r.done()) ThrowInputError("scene bundle", "trailing bytes after the last file");
  return b;
}

std::unique_ptr<Scene> LoadBundledScene(const SceneBundle& b, const std::string& cache_dir,
                                        bool lenient) {
  std::map<std::string, std::string> local;
  for (const BundleFile& f : b.files) {
    // The file's own name is kept: readers choose the format by extension.
    fs::path dir = fs::path(cache_dir) / "objects" / f.sha256;
    fs::path p = dir / fs::path(f.path).filename();
    std::error_code ec;
    if (!fs::is_regular_file(p, ec) || fs::file_size(p, ec) != f.bytes.size()) {
      fs::create_directories(dir);
      fs::path tmp = p;
      tmp += ".part";
      {
        std::ofstream out(tmp, std::ios::binary);
        out.write(f.bytes.data(), std::streamsize(f.bytes.size()));
        if (!out) ThrowInputError(tmp.string(), "cannot write to the scene cache");
      }
      fs::rename(tmp, p);
    }
    local[f.path] = p.string();
  }
  SceneLoadOptions o;
  o.defines = b.defines;
  o.lenient = lenient;
  o.locate = [&local](const std::string& path) {
    auto it = local.find(path);
    return it == local.end() ? std::string() : it->second;
  };
  return LoadScene(b.main, o);
}

}  // namespace bdlc
