// libFuzzer entry point: any byte string given to the scene loader must
// either load or fail with InputError, never crash, hang or leak. File
// access is off, so the fuzzer explores the parser and the builders, not
// the file system.
#include <cstddef>
#include <cstdint>
#include <string>

#include "renderer/core/error.h"
#include "renderer/scene/loader/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1 << 16)) return 0;  // scenes are small; larger inputs only slow the search
  std::string xml(reinterpret_cast<const char*>(data), size);
  bdlc::SceneLoadOptions options;
  options.allow_files = false;
  for (bool lenient : {false, true}) {
    options.lenient = lenient;
    try {
      auto scene = bdlc::LoadSceneFromString(xml, "fuzz.xml", "/nonexistent", options);
    } catch (const bdlc::InputError&) {
      // The expected outcome for malformed input.
    }
  }
  return 0;
}
