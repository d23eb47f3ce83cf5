// Grid lookups in both Mitsubas' conventions (MEDIA.md §1, §5.6): where the
// nodes sit, what lies between and beyond them, the wrap modes, the
// placement in the world, fiber directions as structure tensors, and the
// tiled, warped grid of the cloth (bdlc_tiled).
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "renderer/core/rng.h"
#include "renderer/media/grid_volume.h"
#include "renderer/media/majorant_grid.h"
#include "renderer/sampling/warp.h"

namespace bdlc {
namespace {

std::shared_ptr<VoxelGrid> Grid(int x, int y, int z, int channels = 1) {
  auto g = std::make_shared<VoxelGrid>();
  g->res[0] = x, g->res[1] = y, g->res[2] = z;
  g->channels = channels;
  g->bounds.lo = Vec3(0, 0, 0);
  g->bounds.hi = Vec3(1, 1, 1);
  g->data.resize(size_t(x) * y * z * channels);
  for (size_t i = 0; i < g->data.size(); ++i) g->data[i] = float((i * 7919) % 101) / 10;
  return g;
}

GridPlacement Place(GridConvention c, Bounds3 box, Transform to_world = Transform()) {
  GridPlacement p;
  p.to_world = to_world;
  p.box = box;
  p.convention = c;
  return p;
}

Bounds3 Box(Vec3 lo, Vec3 hi) {
  Bounds3 b;
  b.lo = lo, b.hi = hi;
  return b;
}

TEST(GridVolume, VertexCentredNodesAreExactAndTheMaxFacesAreEmpty) {
  auto g = Grid(4, 5, 3);
  Bounds3 box = Box(Vec3(-1, 2, 0), Vec3(3, 4, 1.5f));
  GridVolume v(g, Place(GridConvention::kVertexCentred, box));
  Vec3 extent = box.Diagonal();
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < 4; ++x) {
        Vec3 p = box.lo + Vec3(x * extent.x / 3, y * extent.y / 4, z * extent.z / 2);
        if (x < 3 && y < 4 && z < 2)
          EXPECT_NEAR(v.Lookup(p), g->At(x, y, z), 1e-5) << x << " " << y << " " << z;
        else
          EXPECT_EQ(v.Lookup(p), 0) << "Mitsuba 0.6 returns 0 on the max faces";
      }
  // Between nodes: the trilinear mean of the eight corners at a cell centre.
  Vec3 centre = box.lo + Vec3(1.5f * extent.x / 3, 2.5f * extent.y / 4, 0.5f * extent.z / 2);
  float mean = 0;
  for (int k = 0; k < 8; ++k) mean += g->At(1 + (k & 1), 2 + ((k >> 1) & 1), (k >> 2) & 1) / 8;
  EXPECT_NEAR(v.Lookup(centre), mean, 1e-5);
  EXPECT_EQ(v.Lookup(box.lo - Vec3(0.01f, 0, 0)), 0);
}

TEST(GridVolume, CellCentredNodesAreExactAndWrap) {
  auto g = Grid(4, 3, 2);
  Bounds3 unit = Box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  auto at_cell = [](int x, int y, int z) {
    return Vec3((x + 0.5f) / 4, (y + 0.5f) / 3, (z + 0.5f) / 2);
  };
  for (GridWrap wrap : {GridWrap::kClamp, GridWrap::kRepeat, GridWrap::kMirror})
    for (GridFilter filter : {GridFilter::kTrilinear, GridFilter::kNearest}) {
      GridPlacement p = Place(GridConvention::kCellCentred, unit);
      p.wrap = wrap;
      p.filter = filter;
      GridVolume v(g, p);
      for (int z = 0; z < 2; ++z)
        for (int y = 0; y < 3; ++y)
          for (int x = 0; x < 4; ++x) EXPECT_NEAR(v.Lookup(at_cell(x, y, z)), g->At(x, y, z), 1e-5);
    }
  // Beyond the box along x, one cell centre past either face.
  auto beyond = [&](GridWrap wrap, float u) {
    GridPlacement p = Place(GridConvention::kCellCentred, unit);
    p.wrap = wrap;
    p.filter = GridFilter::kNearest;
    return GridVolume(g, p).Lookup(Vec3(u, 0.5f / 3, 0.25f));
  };
  EXPECT_EQ(beyond(GridWrap::kClamp, 1.125f), g->At(3, 0, 0));
  EXPECT_EQ(beyond(GridWrap::kRepeat, 1.125f), g->At(0, 0, 0));
  EXPECT_EQ(beyond(GridWrap::kMirror, 1.125f), g->At(3, 0, 0));
  EXPECT_EQ(beyond(GridWrap::kMirror, 1.375f), g->At(2, 0, 0));
  EXPECT_EQ(beyond(GridWrap::kRepeat, -0.125f), g->At(3, 0, 0));
  EXPECT_EQ(beyond(GridWrap::kMirror, -0.125f), g->At(0, 0, 0));
  // Halfway between cell centres 1 and 2 along x: their mean.
  GridVolume tri(g, Place(GridConvention::kCellCentred, unit));
  EXPECT_NEAR(tri.Lookup(Vec3(0.5f, 0.5f / 3, 0.25f)), (g->At(1, 0, 0) + g->At(2, 0, 0)) / 2, 1e-5);
}

TEST(GridVolume, ToWorldPlacesTheBox) {
  auto g = Grid(3, 3, 3);
  Bounds3 unit = Box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  Transform t = Transform::Translate(Vec3(5, 0, 0)) * Transform::Scale(Vec3(2, 2, 2));
  GridVolume v(g, Place(GridConvention::kVertexCentred, unit, t));
  // Node (1, 0, 1) at local (0.5, 0, 0.5) → world (6, 0, 1).
  EXPECT_NEAR(v.Lookup(Vec3(6, 0, 1)), g->At(1, 0, 1), 1e-5);
  Bounds3 w = v.WorldBounds();
  EXPECT_NEAR(w.lo.x, 5, 1e-6);
  EXPECT_NEAR(w.hi.x, 7, 1e-6);
  EXPECT_NEAR(w.hi.z, 2, 1e-6);
}

TEST(GridVolume, DirectionsInterpolateWithoutSign) {
  auto g = Grid(2, 2, 2, 3);
  const Vec3 d = Normalize(Vec3(1, -1, 0));  // orthogonal to (1,1,1)
  for (int i = 0; i < 8; ++i) {
    // Alternate signs: d and −d are the same fiber.
    Vec3 s = i % 2 ? -d : d;
    g->data[3 * i] = s.x, g->data[3 * i + 1] = s.y, g->data[3 * i + 2] = s.z;
  }
  Bounds3 unit = Box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  GridVolume v(g, Place(GridConvention::kCellCentred, unit));
  Vec3 r = v.LookupDirection(Vec3(0.5f, 0.5f, 0.5f));
  EXPECT_NEAR(std::abs(Dot(r, d)), 1, 1e-5);
  // Two perpendicular fibers with weights 3:1 give the heavier one.
  auto h = Grid(2, 1, 1, 3);
  h->data = {0, 0, 1, 1, 0, 0};
  GridVolume hv(h, Place(GridConvention::kCellCentred, unit));
  Vec3 q = hv.LookupDirection(Vec3(0.375f, 0.5f, 0.5f));  // 3/4 of the way toward cell 0's weight
  EXPECT_NEAR(std::abs(q.z), 1, 1e-4);
  // A world rotation rotates the fiber; no fiber gives zero.
  GridVolume rotated(h, Place(GridConvention::kCellCentred, unit, Transform::Rotate(Vec3(1, 0, 0), 90)));
  Vec3 rq = rotated.LookupDirection(Transform::Rotate(Vec3(1, 0, 0), 90).Point(Vec3(0.375f, 0.5f, 0.5f)));
  EXPECT_NEAR(std::abs(rq.y), 1, 1e-4);
  std::fill(h->data.begin(), h->data.end(), 0.f);
  EXPECT_EQ(LengthSquared(hv.LookupDirection(Vec3(0.5f, 0.5f, 0.5f))), 0);
}

// A tile of 6 × 5 × 4 over a slab of 20 × 20 tiles, 0.1 × 0.1 each.
GridPlacement TiledPlace(float warp) {
  GridPlacement p = Place(GridConvention::kCellCentred, Box(Vec3(0, 0, 0), Vec3(2, 2, 0.3f)));
  p.tiling.tile = Vec2(0.1f, 0.1f);
  p.tiling.warp = warp;
  p.tiling.wavelength = Vec2(1.7f, 1.3f);
  return p;
}

TEST(GridVolume, ATiledGridRepeatsItsTileAcrossTheSlabAtTheWarpedPoint) {
  // Unwarped: every tile is the same, node for node, and values near a
  // tile edge continue into the next tile (no seam: the repeat wraps the
  // trilinear footprint). Warped: a point reads the unwarped grid at w(p).
  auto g = Grid(6, 5, 4);
  GridVolume flat(g, TiledPlace(0)), warped(g, TiledPlace(0.03f));
  Sampler sampler(3, 0, 0, 0);
  for (int k = 0; k < 2000; ++k) {
    Vec3 p(1.8f * sampler.Next1D(), 1.8f * sampler.Next1D(), 0.3f * sampler.Next1D());
    int tx = int(sampler.Next1D() * 2), ty = int(sampler.Next1D() * 2);
    Vec3 q = p + Vec3(0.1f * tx, 0.1f * ty, 0);
    ASSERT_NEAR(flat.Lookup(p), flat.Lookup(q), 2e-4) << "tile repeat at " << p.x << "," << p.y;
    const float w = 0.03f;
    Vec3 moved(p.x + w * std::sin(2 * kPi * p.y / 1.7f), p.y + w * std::sin(2 * kPi * p.x / 1.3f), p.z);
    ASSERT_NEAR(warped.Lookup(p), flat.Lookup(moved), 2e-4) << "warp at " << p.x << "," << p.y;
  }
  // Across a tile edge the value is the trilinear mix of the last node of
  // one tile and the first of the next.
  // (y, z at node (2, 1)'s centre.)
  float edge = flat.Lookup(Vec3(0.1f, 0.05f, 0.1125f));
  EXPECT_NEAR(edge, (g->At(5, 2, 1) + g->At(0, 2, 1)) / 2, 1e-3);
}

TEST(GridVolume, ATiledGridsFibersFollowTheWarp) {
  // A fiber t_tile in the tile is the image of a curve: moving along the
  // looked-up world direction t by ε moves the warped point along t_tile.
  auto g = Grid(6, 5, 4, 3);
  Vec3 tile_dir = Normalize(Vec3(1, 2, 0.5f));
  for (size_t i = 0; i < g->data.size(); i += 3) g->data[i] = tile_dir.x, g->data[i + 1] = tile_dir.y, g->data[i + 2] = tile_dir.z;
  const float w = 0.03f;
  GridVolume warped(g, TiledPlace(w));
  auto warp = [&](const Vec3& v) {
    return Vec3(v.x + w * std::sin(2 * kPi * v.y / 1.7f), v.y + w * std::sin(2 * kPi * v.x / 1.3f), v.z);
  };
  Sampler sampler(4, 0, 0, 0);
  for (int k = 0; k < 500; ++k) {
    Vec3 p(1.8f * sampler.Next1D(), 1.8f * sampler.Next1D(), 0.3f * sampler.Next1D());
    Vec3 t = warped.LookupDirection(p);
    ASSERT_NEAR(Length(t), 1, 1e-5);
    Vec3 moved = Normalize(warp(p + t * 1e-3f) - warp(p - t * 1e-3f));
    EXPECT_GT(std::abs(Dot(moved, tile_dir)), 0.9999f) << "at " << p.x << "," << p.y;
  }
}

TEST(GridVolume, ATiledGridsMajorantIsAProfileOverHeightAboveEveryValue) {
  auto g = Grid(6, 5, 4);
  GridVolume warped(g, TiledPlace(0.03f));
  MajorantGrid majorant(warped, 2.5f);
  EXPECT_EQ(majorant.res()[0], 1);
  EXPECT_EQ(majorant.res()[1], 1);
  EXPECT_EQ(majorant.res()[2], 4);
  Sampler sampler(5, 0, 0, 0);
  for (int k = 0; k < 200; ++k) {
    // A ray across the slab: every σ_t along it under the cell's bound.
    Vec3 o(2 * sampler.Next1D(), 2 * sampler.Next1D(), 0.3f * sampler.Next1D());
    Vec3 d = SquareToUniformSphere(sampler.Next2D());
    majorant.Walk(o, d, 3, [&](float t0, float t1, float bound) {
      for (int s = 0; s < 16; ++s) {
        float t = t0 + (t1 - t0) * (s + 0.5f) / 16;
        EXPECT_LE(2.5f * warped.Lookup(o + d * t), bound) << "ray " << k;
      }
      return true;
    });
  }
}

}  // namespace
}  // namespace bdlc
