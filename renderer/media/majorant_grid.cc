#include "renderer/media/majorant_grid.h"

#include <algorithm>

namespace bdlc {

MajorantGrid::MajorantGrid(const GridVolume& density, float scale) : density_(density) {
  const VoxelGrid& g = density.grid();
  for (int a = 0; a < 3; ++a) res_[a] = std::clamp(g.res[a] / 8, 1, 64);
  // A tiled grid: a profile over height, each cell the tile's maximum
  // over its layers (the warp moves points along x and y only).
  if (density.placement().tiled()) res_[0] = res_[1] = 1, res_[2] = std::clamp(g.res[2], 1, 64);
  cells_.resize(size_t(res_[0]) * res_[1] * res_[2]);
  // Per axis, the node range each majorant cell's footprint reaches.
  std::vector<int> lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < res_[a]; ++c) {
      Vec3 u0(0, 0, 0), u1(0, 0, 0);
      u0[a] = float(c) / res_[a];
      u1[a] = float(c + 1) / res_[a];
      lo[a].push_back(int(std::floor(density.GridFromBox(u0)[a])) - 1);
      hi[a].push_back(int(std::floor(density.GridFromBox(u1)[a])) + 2);
    }
  for (int z = 0; z < res_[2]; ++z)
    for (int y = 0; y < res_[1]; ++y)
      for (int x = 0; x < res_[0]; ++x) {
        float m = 0;
        for (int k = lo[2][z]; k <= hi[2][z]; ++k) {
          int nz = density.NodeIndex(k, 2);
          if (nz < 0) continue;
          for (int j = lo[1][y]; j <= hi[1][y]; ++j) {
            int ny = density.NodeIndex(j, 1);
            if (ny < 0) continue;
            for (int i = lo[0][x]; i <= hi[0][x]; ++i) {
              int nx = density.NodeIndex(i, 0);
              if (nx < 0) continue;
              for (int c = 0; c < g.channels; ++c) m = std::max(m, g.At(nx, ny, nz, c));
            }
          }
        }
        // The margin covers the rounding of the trilinear sum (weights
        // that add to 1 + ε).
        float bound = scale * m * (1 + 0x1p-16f);
        cells_[(size_t(z) * res_[1] + y) * res_[0] + x] = bound;
        max_ = std::max(max_, bound);
      }
}

}  // namespace bdlc
