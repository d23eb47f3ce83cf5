#include "coordinator/reference_cache.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <spdlog/spdlog.h>

#include "renderer/core/sha256.h"

namespace bdlc {
namespace fs = std::filesystem;

std::string ReferenceCache::DefaultDir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::string(xdg) + "/bdlc/references";
  if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.cache/bdlc/references";
  return "";
}

namespace {

std::string Text(const ReferenceCache::Fields& fields) {
  std::string text;
  for (const auto& [name, value] : fields) text += name + "=" + value + "\n";
  return text;
}

}  // namespace

std::string ReferenceCache::Key(const Fields& fields) { return Sha256Hex(Text(fields)); }

bool ReferenceCache::Fetch(const std::string& key, const std::vector<fs::path>& files) const {
  if (dir_.empty()) return false;
  fs::path entry = fs::path(dir_) / key;
  for (const fs::path& f : files)
    if (!fs::exists(entry / f.filename())) return false;
  for (const fs::path& f : files) fs::copy_file(entry / f.filename(), f, fs::copy_options::overwrite_existing);
  return true;
}

void ReferenceCache::Store(const Fields& fields, const std::vector<fs::path>& files) const {
  if (dir_.empty()) return;
  std::string key = Key(fields);
  fs::path entry = fs::path(dir_) / key, tmp = fs::path(dir_) / (key + ".part-" + std::to_string(getpid()));
  std::error_code ec;
  fs::create_directories(tmp, ec);
  for (const fs::path& f : files)
    if (!ec) fs::copy_file(f, tmp / f.filename(), fs::copy_options::overwrite_existing, ec);
  if (!ec) std::ofstream(tmp / "key.txt") << Text(fields);
  if (!ec) fs::rename(tmp, entry, ec);  // another sweep may have stored it first: theirs is as good
  if (ec) {
    if (!fs::exists(entry)) spdlog::warn("could not keep the reference in {}: {}", dir_, ec.message());
    fs::remove_all(tmp, ec);
  }
}

std::string ExecutableDigest() {
  std::ifstream in("/proc/self/exe", std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return Sha256Hex(bytes.str());
}

}  // namespace bdlc
