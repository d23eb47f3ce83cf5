// Conversion of sampled spectra to the linear Rec. 709 RGB that bdlc renders in.
//
// A spectrum given as "wavelength:value" pairs is interpolated linearly
// (zero outside its range), integrated against the CIE 1931 2° observer and
// normalised by the integral of y-bar, so a constant spectrum of 1 has Y = 1
// (the equal-energy normalisation Mitsuba 0.6 uses in RGB mode, for
// reflectances and emitters alike). XYZ goes to RGB by the Rec. 709 matrix.
// The observer is the multi-lobe Gaussian fit of Wyman, Sloan & Shirley
// (JCGT 2013), within about 1% of the tabulated curves.
#pragma once

#include <span>
#include <utility>

#include "renderer/core/vec.h"

namespace bdlc {

struct SpectrumSample {
  float wavelength_nm;
  float value;
};

Color SpectrumToRgb(std::span<const SpectrumSample> samples);
Vec3 SpectrumToXyz(std::span<const SpectrumSample> samples);
Color XyzToLinearRgb(const Vec3& xyz);

}  // namespace bdlc
