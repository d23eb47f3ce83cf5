#include "proto/token_file.h"

#include <sys/stat.h>

#include <fstream>

#include "renderer/core/error.h"

namespace bdlc {

std::string ReadTokenFile(const std::string& path) {
  struct stat st;
  if (stat(path.c_str(), &st) != 0) ThrowInputError(path, "cannot read the token file");
  if (st.st_mode & (S_IRWXG | S_IRWXO))
    ThrowInputError(path, "the token file may be read by other users (mode {:o}): chmod 600 {}",
                    st.st_mode & 0777, path);
  std::ifstream in(path);
  std::string token;
  std::getline(in, token);
  while (!token.empty() && (token.back() == '\r' || token.back() == ' ')) token.pop_back();
  if (token.empty()) ThrowInputError(path, "the token file is empty");
  return token;
}

}  // namespace bdlc
