#include "coordinator/private_dir.h"

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace bdlc {
namespace fs = std::filesystem;

PrivateDir::PrivateDir() {
  std::string templ = (fs::temp_directory_path() / "bdlc-XXXXXX").string();
  if (!mkdtemp(templ.data()))  // mode 0700
    throw std::runtime_error("cannot create a private temporary directory: " + std::string(std::strerror(errno)));
  path_ = templ;
}

PrivateDir::~PrivateDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string PrivateDir::Write(const std::string& name, const std::string& bytes) const {
  std::string file = path_ + "/" + name;
  int fd = open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0 || write(fd, bytes.data(), bytes.size()) != ssize_t(bytes.size()) || close(fd) != 0)
    throw std::runtime_error("cannot write " + file + ": " + std::strerror(errno));
  return file;
}

}  // namespace bdlc
