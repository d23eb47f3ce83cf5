// The light-data blob: what the coordinator broadcasts of a VPL frame
// (VPLs, light tree, cube maps), versioned and checked.
#include "renderer/frame/light_data_blob.h"

#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "renderer/frame/vpl_frame.h"
#include "renderer/vpl/vpl_pass.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

const Scene& Builtin() { return test::BuiltinScene(); }
VplSet BuiltinVpls(uint64_t n) { return TraceVpls(Builtin(), {.target_vpls = n, .seed = 7}); }

TEST(LightDataBlob, RoundTripsAndRejectsCorruption) {
  VplSet set = BuiltinVpls(20000);
  LightTree tree = BuildLightTree(Builtin(), set, 1);
  ASSERT_FALSE(tree.maps().empty()) << "the glossy ball's VPL clusters have cube maps";
  std::string blob = SerializeLightData(set, tree);
  EXPECT_EQ(blob, SerializeLightData(set, tree)) << "same data, same bytes";
  VplSet back;
  LightTree back_tree;
  DeserializeLightData(blob, &back, &back_tree);
  ASSERT_EQ(back.vpls.size(), set.vpls.size());
  EXPECT_EQ(back.paths, set.paths);
  EXPECT_EQ(SerializeLightData(back, back_tree), blob);
  ASSERT_EQ(back_tree.maps().size(), tree.maps().size());
  for (uint32_t n : tree.mapped_nodes()) {
    ASSERT_NE(back_tree.MapOf(n), nullptr);
    EXPECT_EQ(back_tree.MapOf(n)->MaxOver(Cone::Sphere()), tree.MapOf(n)->MaxOver(Cone::Sphere()));
  }
  std::string bad = blob;
  bad[bad.size() / 2] ^= 0x10;
  EXPECT_THROW(DeserializeLightData(bad, &back, &back_tree), InputError);
  EXPECT_THROW(DeserializeLightData(blob.substr(0, 100), &back, &back_tree), InputError);
  EXPECT_THROW(DeserializeLightData("not a blob", &back, &back_tree), InputError);
  RecordProperty("bytes_per_vpl", std::to_string(double(blob.size()) / set.vpls.size()));
  // Memory: VPL + tree nodes per VPL, far below the 256-byte budget.
  EXPECT_LT(double(set.bytes() + tree.bytes()) / set.vpls.size(), 256.0);
}

}  // namespace
}  // namespace bdlc
