// A coarse grid of upper bounds of σ_t over a grid medium, and the walk of
// a ray through it (MEDIA.md §2; pbrt-v4's MajorantGrid and DDA iterator).
// Delta and ratio tracking draw tentative collisions at each cell's bound
// σ̄, so they take few null steps where the medium is thin and none where
// it is empty.
//
// A cell's bound is `scale` times the largest node value whose trilinear
// footprint touches the cell, widened by one node on each side so that a
// point rounded across a cell face is still covered, and by 2^-16 for the
// rounding of the trilinear sum. Trilinear values are convex combinations
// of nodes, so σ_t ≤ σ̄ everywhere in the cell.
#pragma once

#include <cmath>
#include <vector>

#include "renderer/core/vec.h"
#include "renderer/media/grid_volume.h"

namespace bdlc {

class MajorantGrid {
 public:
  // Resolution: the density grid's over 8 per axis, in [1, 64] (our
  // choice); a tiled grid's: one cell across, a layer per voxel up.
  MajorantGrid(const GridVolume& density, float scale);

  float max() const { return max_; }
  const int* res() const { return res_; }

  // Calls visit(t0, t1, σ̄) for each cell the ray o + t·d crosses between
  // t = 0 and t_max inside the box, in order of t; stops when visit
  // returns false. Cells with σ̄ = 0 are visited too (callers skip them).
  template <class Visit>
  void Walk(const Vec3& o, const Vec3& d, float t_max, Visit&& visit) const;

 private:
  float Cell(int x, int y, int z) const { return cells_[(size_t(z) * res_[1] + y) * res_[0] + x]; }

  const GridVolume& density_;
  int res_[3];
  std::vector<float> cells_;
  float max_ = 0;
};

template <class Visit>
void MajorantGrid::Walk(const Vec3& o, const Vec3& d, float t_max, Visit&& visit) const {
  // In box coordinates ([0, 1]³) the ray keeps its parameter t.
  Vec3 ou = density_.BoxPoint(o), du = density_.BoxVector(d);
  float t0 = 0, t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    if (du[a] == 0) {
      if (ou[a] < 0 || ou[a] > 1) return;
      continue;
    }
    float ta = -ou[a] / du[a], tb = (1 - ou[a]) / du[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (!(t0 < t1)) return;
  // Amanatides–Woo from the entry point.
  int cell[3], step[3];
  float next[3], delta[3];
  for (int a = 0; a < 3; ++a) {
    float u = ou[a] + du[a] * t0;
    cell[a] = std::clamp(int(std::floor(u * res_[a])), 0, res_[a] - 1);
    if (du[a] > 0) {
      step[a] = 1;
      next[a] = t0 + (float(cell[a] + 1) / res_[a] - u) / du[a];
      delta[a] = 1 / (res_[a] * du[a]);
    } else if (du[a] < 0) {
      step[a] = -1;
      next[a] = t0 + (float(cell[a]) / res_[a] - u) / du[a];
      delta[a] = -1 / (res_[a] * du[a]);
    } else {
      step[a] = 0;
      next[a] = INFINITY;
      delta[a] = 0;
    }
  }
  float t = t0;
  while (t < t1) {
    int axis = next[0] < next[1] ? (next[0] < next[2] ? 0 : 2) : (next[1] < next[2] ? 1 : 2);
    float exit = std::min(next[axis], t1);
    if (exit > t && !visit(t, exit, Cell(cell[0], cell[1], cell[2]))) return;
    t = std::max(t, exit);
    cell[axis] += step[axis];
    if (cell[axis] < 0 || cell[axis] >= res_[axis]) return;
    next[axis] += delta[axis];
  }
}

}  // namespace bdlc
