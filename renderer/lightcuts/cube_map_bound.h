// An upper bound B(ω) ≥ f(ω) of a function of direction, stored as a cube
// map whose six faces are adaptive quad-trees (Walter et al. 2012 §5): the
// directionality bound of glossy VPL clusters and the material bound of
// glossy gather clusters.
//
// A cell holds an upper bound of f over its solid angle; inner cells hold
// the max of their children. Refinement follows where the bound is large
// (a glossy lobe gets deep cells, the rest of the sphere stays coarse), and
// a cell budget keeps the memory per map fixed: merging two maps (the bound
// of a cluster is the max over its children) collapses the cells whose
// detail matters least until the budget holds. Every step only loosens.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "renderer/materials/cone_bound.h"

namespace bdlc {

class CubeMapBound {
 public:
  // Deepest level: 32 × 32 cells per face, 2.8° wide.
  static constexpr int kMaxLevel = 5;
  // An upper bound of f over every direction of the cone (conservative).
  using ConeBound = std::function<float(const Cone&)>;

  CubeMapBound() = default;  // bounds nothing: 0 everywhere

  // Refines greedily the cell of largest value × solid angle until `max_cells`.
  static CubeMapBound Build(const ConeBound& f, int max_cells);
  // A bound of max(a, b), within `max_cells`.
  static CubeMapBound Max(const CubeMapBound& a, const CubeMapBound& b, int max_cells);

  // Upper bound of f over the cone's directions.
  float MaxOver(const Cone& c) const;
  // Upper bound of f over the sphere.
  float Max() const;

  bool empty() const { return cells_.empty(); }
  size_t cells() const { return cells_.size(); }
  size_t bytes() const { return cells_.size() * sizeof(Cell); }

  // The stored form, for serialisation.
  struct Cell {
    float value = 0;
    uint32_t children = 0;  // index of the first of 4 consecutive children; 0: a leaf
  };
  const std::vector<Cell>& raw_cells() const { return cells_; }
  // Adopts serialised cells; false (and no map) unless they form a map:
  // six faces or none, children blocks after their parent and inside.
  static bool FromCells(std::vector<Cell> cells, CubeMapBound* map);

 private:
  // Collapses the subtrees that cost least bound (value × solid angle) until
  // the map has at most `max_cells` cells.
  void Coarsen(int max_cells);

  // cells_[0..6) are the faces (geometry ids 0..5); the geometry of cell k
  // is known from the traversal, not stored.
  std::vector<Cell> cells_;
};

// The bounding cone of a cube-map cell, by geometry id: faces 0..5 at level
// 0, then each level's cells per face in Morton order, so the children of
// cell id g at level l are FirstChildId(g, l) + 0..3.
const Cone& CubeMapCellCone(uint32_t id);
uint32_t CubeMapFirstChildId(uint32_t id, int level);

}  // namespace bdlc
