// A directory only this user can enter, removed with everything in it
// when the object goes: where `bdlc render --workers N` hands its workers
// the token (never on a command line that `ps` shows) and their cache.
#pragma once

#include <string>

namespace bdlc {

class PrivateDir {
 public:
  PrivateDir();  // under the system's temporary directory
  ~PrivateDir();
  PrivateDir(const PrivateDir&) = delete;
  PrivateDir& operator=(const PrivateDir&) = delete;

  const std::string& path() const { return path_; }
  // Writes `bytes` to path()/name, readable by this user only; returns its path.
  std::string Write(const std::string& name, const std::string& bytes) const;

 private:
  std::string path_;
};

}  // namespace bdlc
