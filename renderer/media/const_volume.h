// A volume with one value everywhere (Mitsuba's `constvolume`: a float, a
// spectrum or a vector).
#pragma once

#include "renderer/core/math.h"
#include "renderer/media/volume.h"

namespace bdlc {

class ConstVolume final : public Volume {
 public:
  explicit ConstVolume(Color value, Vec3 direction = Vec3(0, 0, 0))
      : value_(value),
        direction_(LengthSquared(direction) > 0 ? Normalize(direction) : Vec3(0, 0, 0)) {}

  float Lookup(const Vec3&) const override { return value_.r; }
  Color LookupColor(const Vec3&) const override { return value_; }
  Vec3 LookupDirection(const Vec3&) const override { return direction_; }
  float Max() const override { return value_.Max(); }

 private:
  Color value_;
  Vec3 direction_;
};

}  // namespace bdlc
