// References kept across sweeps. A reference takes the longest of any run
// in a sweep, and the same scene, size, method and samples under the same
// build give the same pixels bit for bit: so its files are kept under
// CACHE/<key>/, the key the SHA-256 of everything that decides them — the
// build (the bdlc executable's own SHA-256: any change of code is another
// build), the scene's digest (its XML and every file it names), the size,
// the method, the samples and the seeds. CACHE/<key>/key.txt says which.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace bdlc {

class ReferenceCache {
 public:
  // `dir` empty: no cache (Fetch finds nothing, Store keeps nothing).
  explicit ReferenceCache(std::string dir) : dir_(std::move(dir)) {}
  // $XDG_CACHE_HOME/bdlc/references, else ~/.cache/bdlc/references.
  static std::string DefaultDir();

  using Fields = std::vector<std::pair<std::string, std::string>>;
  // The key of these (name, value) fields: the SHA-256 of their text.
  static std::string Key(const Fields& fields);

  // Copies the entry's files named as `files`' file names to `files`;
  // false (nothing copied) unless the entry holds them all.
  bool Fetch(const std::string& key, const std::vector<std::filesystem::path>& files) const;
  // Keeps `files` as the entry of `fields`, whole or not at all (a temporary
  // directory renamed into place). Failing to store only warns: the
  // sweep's own files are intact.
  // The entry's key.txt holds the fields' text.
  void Store(const Fields& fields, const std::vector<std::filesystem::path>& files) const;

  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
};

// SHA-256 of this process's executable.
std::string ExecutableDigest();

}  // namespace bdlc
