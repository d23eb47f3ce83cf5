// Where the sun is and how bright it is, as Mitsuba 0.6's `sun`, `sky` and
// `sunsky` emitters compute it.
//
// Position: the PSA algorithm of Blanco-Muriel et al., "Computing the Solar
// Vector" (Solar Energy 70(5), 2001), accurate to about half an arc minute.
// Radiance: the solar spectrum attenuated by the atmosphere (Rayleigh,
// aerosol, ozone, mixed gases, water vapour) after Preetham, Shirley and
// Smits, "A Practical Analytic Model for Daylight" (SIGGRAPH 1999), with the
// spectral tables they take from Iqbal, "An Introduction to Solar Radiation"
// (1983), converted to RGB by the CIE observer (spectrum.h).
#pragma once

#include "renderer/core/vec.h"

namespace bdlc {

// Mitsuba's spherical coordinates in the emitter's frame, +y up: `zenith`
// from +y (radians), `azimuth` about +y from −z toward +x (radians).
struct SunCoordinates {
  double zenith = 0, azimuth = 0;
};

// Local date and time and the observer's place (degrees; the time zone in
// hours east of UTC).
struct SunDateTime {
  int year = 2010, month = 7, day = 10;
  double hour = 15, minute = 0, second = 0;
};
struct SunLocation {
  double latitude = 35.6894, longitude = 139.6917, timezone = 9;
};

SunCoordinates SunPosition(const SunDateTime& when, const SunLocation& where);

// The unit direction of coordinates in the emitter's frame.
Vec3 SunCoordinatesToDirection(const SunCoordinates& c);
SunCoordinates DirectionToSunCoordinates(const Vec3& unit_direction);

// The sun's mean radiance over its disc as seen through the atmosphere at
// `zenith` (radians, < π/2) and `turbidity`, per nanometre of the spectrum
// (Mitsuba 0.6's RGB mode: the spectrum's XYZ normalised by ∫ȳ, to linear
// Rec. 709).
Color SunRadiance(double zenith, double turbidity);

// The sun's apparent angular radius (Mitsuba 0.6: 0.5358° / 2).
constexpr double kSunHalfAngleDegrees = 0.5358 / 2;

}  // namespace bdlc
