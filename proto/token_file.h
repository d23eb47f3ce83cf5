// The frame's shared token, read from a file: never from a command line or
// an environment variable, which other users of the machine can list.
#pragma once

#include <string>

namespace bdlc {

// The file's first line. Throws InputError naming the file when it cannot
// be read, is empty, or other users may read it (mode beyond 0600/0400).
std::string ReadTokenFile(const std::string& path);

}  // namespace bdlc
