// The volume interface (Mitsuba's `volume` family): a field over space that
// media read their density, albedo or fiber orientation from, at world
// points. Implementations: `constvolume` (const_volume.h) and
// `gridvolume` (grid_volume.h).
#pragma once

#include "renderer/core/vec.h"

namespace bdlc {

class Volume {
 public:
  virtual ~Volume() = default;
  // Channel 0 at p (a density).
  virtual float Lookup(const Vec3& p) const = 0;
  // RGB at p (an albedo): three channels, or one repeated.
  virtual Color LookupColor(const Vec3& p) const = 0;
  // A unit direction at p, or zero where there is none (fiber orientation).
  virtual Vec3 LookupDirection(const Vec3& p) const = 0;
  // An upper bound of every channel's value anywhere.
  virtual float Max() const = 0;
};

}  // namespace bdlc
