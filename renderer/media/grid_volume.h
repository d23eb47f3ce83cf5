// A voxel grid placed in the scene and looked up at world points
// (Mitsuba's `gridvolume`; MEDIA.md §1). Both Mitsubas' conventions:
// - Mitsuba 0.6, vertex-centred: the grid's nodes sit at
//   min + (i, j, k)·(max − min)/(res − 1); trilinear between nodes, and 0
//   wherever a node of the cell is missing (on and beyond the max faces).
// - Mitsuba 3, cell-centred: node i sits at (i + ½)/res of the box;
//   indices outside wrap (clamp, repeat, mirror); trilinear or nearest.
// The box is the file's unless the scene replaces it (0.6 `min`/`max`;
// Mitsuba 3 spans the unit cube unless `use_grid_bbox`), under `toWorld`.
#pragma once

#include <memory>

#include "renderer/core/transform.h"
#include "renderer/core/vec.h"
#include "renderer/media/volume.h"
#include "renderer/media/voxel_grid.h"

namespace bdlc {

enum class GridConvention { kVertexCentred, kCellCentred };
enum class GridWrap { kClamp, kRepeat, kMirror };
enum class GridFilter { kTrilinear, kNearest };

// bdlc's `bdlc_tiled` volume (our extension, MEDIA.md §6): the grid is
// one tile, cell-centred, repeated over the box along x and y with period
// `tile` (volume units; along z it spans the box), and looked up at the
// warped point q = v + warp · (sin(2π v_y / wavelength.x), sin(2π v_x /
// wavelength.y), 0) so that its repeats do not align. Fiber directions
// follow the warp: t = J_w⁻¹ t_tile, normalised. Densities are not rescaled.
struct GridTiling {
  Vec2 tile;  // 0: not tiled
  float warp = 0;
  Vec2 wavelength{1, 1};
};

struct GridPlacement {
  Transform to_world;
  Bounds3 box;  // volume space
  GridConvention convention = GridConvention::kVertexCentred;
  GridWrap wrap = GridWrap::kClamp;          // cell-centred only
  GridFilter filter = GridFilter::kTrilinear;  // cell-centred only
  GridTiling tiling;
  bool tiled() const { return tiling.tile.x > 0; }
};

class GridVolume final : public Volume {
 public:
  GridVolume(std::shared_ptr<const VoxelGrid> grid, const GridPlacement& placement);

  const VoxelGrid& grid() const { return *grid_; }
  const GridPlacement& placement() const { return placement_; }
  int channels() const { return grid_->channels; }

  float Lookup(const Vec3& p) const override { return Lookup(p, 0); }
  // Channel c at world point p.
  float Lookup(const Vec3& p, int c) const;
  Color LookupColor(const Vec3& p) const override;
  // Every channel at p into out[0 .. channels).
  void LookupChannels(const Vec3& p, float* out) const;
  // A 3-channel grid of directions at p, interpolated as structure tensors
  // (sign-free: d and −d are one fiber), in world space.
  Vec3 LookupDirection(const Vec3& p) const override;
  float Max() const override;

  // The node index the lookups use for index i along `axis` (wrapped for
  // cell-centred grids), or −1 where a vertex-centred grid has none.
  int NodeIndex(int i, int axis) const;

  // Continuous grid coordinates of p: node i at coordinate i.
  Vec3 GridCoordinates(const Vec3& p) const;
  // The same from coordinates in the box, [0, 1]³ inside it.
  Vec3 GridFromBox(const Vec3& u) const;
  // World point and direction to box coordinates (affine: a ray keeps its
  // parameter t).
  Vec3 BoxPoint(const Vec3& p) const;
  Vec3 BoxVector(const Vec3& d) const;
  // The box in world space (the bounds of its eight transformed corners).
  Bounds3 WorldBounds() const;

 private:
  // Calls visit(weight, x, y, z) for the nodes that interpolate at p
  // (none outside a vertex-centred grid).
  template <class Visit>
  void ForEachNode(const Vec3& p, Visit&& visit) const;
  int Wrap(int i, int axis) const;
  // The warped point of a tiled grid, and J_w⁻¹ d there (unnormalised).
  Vec3 Warp(const Vec3& v) const;
  Vec3 UnwarpDirection(const Vec3& v, const Vec3& d) const;

  std::shared_ptr<const VoxelGrid> grid_;
  GridPlacement placement_;
  Transform to_local_;  // world → volume space
};

}  // namespace bdlc
