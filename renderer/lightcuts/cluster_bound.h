// Upper bounds of a light cluster's contribution to one sensor point:
// the cone of directions between them, the distance, the directionality.
#pragma once

#include "renderer/lightcuts/light_tree.h"
#include "renderer/materials/cone_bound.h"

namespace bdlc {

// Cone of directions from `x` toward the points of the node's box (finite
// clusters) or the node's directions (clusters at infinity). Half angle π
// when x is inside the box.
Cone DirectionConeToCluster(const Vec3& x, const LightNode& node);

// Squared distance from x to the node's box (0 inside). Finite nodes only.
float MinDistance2(const Vec3& x, const LightNode& node);

// Bound of min(D, C_D) over the directions of `toward_x` (unit directions
// leaving the cluster toward the sensor point), from the node's terms.
// `map`: the node's cube map (LightTree::MapOf), if it has one.
float MaxDirectionality(const LightNode& node, const CubeMapBound* map, const Cone& toward_x);

}  // namespace bdlc
