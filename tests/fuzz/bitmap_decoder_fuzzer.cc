// libFuzzer entry point: any bytes given to the texture decoder must decode
// or fail with InputError — never crash, hang, leak or allocate without
// bound (kMaxBitmapTexels caps what a header may claim).
#include <cstddef>
#include <cstdint>
#include <string>

#include "renderer/core/error.h"
#include "renderer/textures/bitmap_file.h"

extern "C" int LLVMFuzzerTestOneInputBitmap(const uint8_t* data, size_t size) {
  if (size > (1 << 20)) return 0;
  try {
    bdlc::BitmapFile b = bdlc::DecodeBitmapFile(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    (void)b;
  } catch (const bdlc::InputError&) {
    // The expected outcome for malformed input.
  }
  return 0;
}

#ifdef BDLC_BITMAP_FUZZER_MAIN
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return LLVMFuzzerTestOneInputBitmap(data, size);
}
#endif
