// libFuzzer entry point: any bytes given to the `.vol` grid decoder must
// decode or fail with InputError — never crash, hang, or allocate without
// bound (VoxelGrid::kMaxValues caps what a header may claim, and the size
// is checked against the file before anything is allocated).
#include <cstddef>
#include <cstdint>
#include <string>

#include "renderer/core/error.h"
#include "renderer/media/voxel_grid.h"

extern "C" int LLVMFuzzerTestOneInputVol(const uint8_t* data, size_t size) {
  if (size > (1 << 20)) return 0;
  try {
    bdlc::VoxelGrid g = bdlc::DecodeVolFile(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    (void)g;
  } catch (const bdlc::InputError&) {
    // The expected outcome for malformed input.
  }
  return 0;
}

#ifdef BDLC_VOL_FUZZER_MAIN
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return LLVMFuzzerTestOneInputVol(data, size);
}
#endif
