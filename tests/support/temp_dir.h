// Scratch directories for tests that write files.
#pragma once

#include <filesystem>
#include <string>

namespace bdlc::test {

// A fresh directory under the system's temporary one, named after `tag`
// and this process.
std::filesystem::path TempDir(const std::string& tag);

}  // namespace bdlc::test
