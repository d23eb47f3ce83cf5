#include "renderer/scene/sun_model.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "renderer/scene/spectrum.h"

namespace bdlc {

namespace {

constexpr double kPiD = 3.14159265358979323846;
double Radians(double degrees) { return degrees * (kPiD / 180); }

// Iqbal's tables as Preetham et al. use them: wavelength [nm], value.
// Ozone absorption k_o [1/cm].
const SpectrumSample kOzone[] = {
    {300, 10.0f},  {305, 4.8f},   {310, 2.7f},   {315, 1.35f},  {320, .8f},    {325, .380f},
    {330, .160f},  {335, .075f},  {340, .04f},   {345, .019f},  {350, .007f},  {355, .0f},
    {445, .003f},  {450, .003f},  {455, .004f},  {460, .006f},  {465, .008f},  {470, .009f},
    {475, .012f},  {480, .014f},  {485, .017f},  {490, .021f},  {495, .025f},  {500, .03f},
    {505, .035f},  {510, .04f},   {515, .045f},  {520, .048f},  {525, .057f},  {530, .063f},
    {535, .07f},   {540, .075f},  {545, .08f},   {550, .085f},  {555, .095f},  {560, .103f},
    {565, .110f},  {570, .12f},   {575, .122f},  {580, .12f},   {585, .118f},  {590, .115f},
    {595, .12f},   {600, .125f},  {605, .130f},  {610, .12f},   {620, .105f},  {630, .09f},
    {640, .079f},  {650, .067f},  {660, .057f},  {670, .048f},  {680, .036f},  {690, .028f},
    {700, .023f},  {710, .018f},  {720, .014f},  {730, .011f},  {740, .010f},  {750, .009f},
    {760, .007f},  {770, .004f},  {780, .0f},    {790, .0f}};
// Mixed-gas absorption k_g [1/km].
const SpectrumSample kMixedGas[] = {{759, 0}, {760, 3.0f}, {770, 0.210f}, {771, 0}};
// Water-vapour absorption k_wa [1/cm].
const SpectrumSample kWaterVapour[] = {
    {689, 0},          {690, 0.160e-1f}, {700, 0.240e-1f}, {710, 0.125e-1f}, {720, 0.100e+1f},
    {730, 0.870f},     {740, 0.610e-1f}, {750, 0.100e-2f}, {760, 0.100e-4f}, {770, 0.100e-4f},
    {780, 0.600e-3f},  {790, 0.175e-1f}, {800, 0.360e-1f}};
// Extraterrestrial solar spectral radiance [W/(m² nm sr)], 380–750 nm.
const SpectrumSample kSolar[] = {
    {380, 16559.0f}, {390, 16233.7f}, {400, 21127.5f}, {410, 25888.2f}, {420, 25829.1f},
    {430, 24232.3f}, {440, 26760.5f}, {450, 29658.3f}, {460, 30545.4f}, {470, 30057.5f},
    {480, 30663.7f}, {490, 28830.4f}, {500, 28712.1f}, {510, 27825.0f}, {520, 27100.6f},
    {530, 27233.6f}, {540, 26361.3f}, {550, 25503.8f}, {560, 25060.2f}, {570, 25311.6f},
    {580, 25355.9f}, {590, 25134.2f}, {600, 24631.5f}, {610, 24173.2f}, {620, 23685.3f},
    {630, 23212.1f}, {640, 22827.7f}, {650, 22339.8f}, {660, 21970.2f}, {670, 21526.7f},
    {680, 21097.9f}, {690, 20728.3f}, {700, 20240.4f}, {710, 19870.8f}, {720, 19427.2f},
    {730, 19072.4f}, {740, 18628.9f}, {750, 18259.2f}};

// Linear interpolation, zero outside the table (as Mitsuba's
// InterpolatedSpectrum evaluates it).
template <size_t N>
double Table(const SpectrumSample (&t)[N], double lambda) {
  if (lambda < t[0].wavelength_nm || lambda > t[N - 1].wavelength_nm) return 0;
  for (size_t i = 1; i < N; ++i)
    if (lambda <= t[i].wavelength_nm) {
      double a = t[i - 1].wavelength_nm, b = t[i].wavelength_nm;
      return t[i - 1].value + (lambda - a) / (b - a) * (t[i].value - t[i - 1].value);
    }
  return t[N - 1].value;
}

}  // namespace

SunCoordinates SunPosition(const SunDateTime& when, const SunLocation& where) {
  // Days since JD 2451545.0 (noon, 1 January 2000, UT), from the Gregorian
  // date by integer arithmetic (C's truncating division, as published).
  double ut_hours = when.hour - where.timezone + (when.minute + when.second / 60.0) / 60.0;
  int aux1 = (when.month - 14) / 12;
  int aux2 = (1461 * (when.year + 4800 + aux1)) / 4 + (367 * (when.month - 2 - 12 * aux1)) / 12 -
             (3 * ((when.year + 4900 + aux1) / 100)) / 4 + when.day - 32075;
  double n = double(aux2) - 0.5 + ut_hours / 24.0 - 2451545.0;

  // Ecliptic coordinates.
  double omega = 2.1429 - 0.0010394594 * n;
  double mean_longitude = 4.8950630 + 0.017202791698 * n;
  double anomaly = 6.2400600 + 0.0172019699 * n;
  double ecliptic_longitude = mean_longitude + 0.03341607 * std::sin(anomaly) +
                              0.00034894 * std::sin(2 * anomaly) - 0.0001134 -
                              0.0000203 * std::sin(omega);
  double obliquity = 0.4090928 - 6.2140e-9 * n + 0.0000396 * std::cos(omega);

  // Celestial coordinates.
  double sin_longitude = std::sin(ecliptic_longitude);
  double right_ascension =
      std::atan2(std::cos(obliquity) * sin_longitude, std::cos(ecliptic_longitude));
  if (right_ascension < 0) right_ascension += 2 * kPiD;
  double declination = std::asin(std::sin(obliquity) * sin_longitude);

  // Local coordinates.
  double gmst = 6.6974243242 + 0.0657098283 * n + ut_hours;
  double lmst = Radians(gmst * 15 + where.longitude);
  double latitude = Radians(where.latitude);
  double hour_angle = lmst - right_ascension;
  SunCoordinates c;
  c.zenith = std::acos(std::cos(latitude) * std::cos(hour_angle) * std::cos(declination) +
                       std::sin(declination) * std::sin(latitude));
  c.azimuth = std::atan2(-std::sin(hour_angle), std::tan(declination) * std::cos(latitude) -
                                                    std::sin(latitude) * std::cos(hour_angle));
  if (c.azimuth < 0) c.azimuth += 2 * kPiD;
  // Parallax: the observer stands on the Earth's surface, not at its centre.
  constexpr double kEarthRadiusKm = 6371.01, kAstronomicalUnitKm = 149597890;
  c.zenith += (kEarthRadiusKm / kAstronomicalUnitKm) * std::sin(c.zenith);
  return c;
}

Vec3 SunCoordinatesToDirection(const SunCoordinates& c) {
  double st = std::sin(c.zenith), ct = std::cos(c.zenith);
  return Vec3(float(std::sin(c.azimuth) * st), float(ct), float(-std::cos(c.azimuth) * st));
}

SunCoordinates DirectionToSunCoordinates(const Vec3& d) {
  SunCoordinates c;
  c.azimuth = std::atan2(double(d.x), double(-d.z));
  if (c.azimuth < 0) c.azimuth += 2 * kPiD;
  c.zenith = std::acos(std::clamp(double(d.y), -1.0, 1.0));
  return c;
}

Color SunRadiance(double zenith, double turbidity) {
  double beta = 0.04608365822050 * turbidity - 0.04586025928522;  // aerosol amount
  double zenith_degrees = zenith * (180 / kPiD);
  // Relative optical air mass (Kasten's formula).
  double m = 1 / (std::cos(zenith) + 0.15 * std::pow(93.885 - zenith_degrees, -1.253));
  constexpr double kAlpha = 1.3;   // ratio of small to large aerosol particles
  constexpr double kOzoneCm = .35;  // ozone column [cm at NTP]
  constexpr double kWaterCm = 2.0;  // precipitable water vapour [cm]
  std::vector<SpectrumSample> spectrum;
  for (int i = 0; i < 91; ++i) {
    double lambda = 350 + 5 * i, um = lambda / 1000;
    double rayleigh = std::exp(-m * 0.008735 * std::pow(um, -4.08));
    double aerosol = std::exp(-m * beta * std::pow(um, -kAlpha));
    double ozone = std::exp(-m * Table(kOzone, lambda) * kOzoneCm);
    double kg = Table(kMixedGas, lambda);
    double gas = std::exp(-1.41 * kg * m / std::pow(1 + 118.93 * kg * m, 0.45));
    double kwa = Table(kWaterVapour, lambda);
    double water = std::exp(-0.2385 * kwa * kWaterCm * m / std::pow(1 + 20.07 * kwa * kWaterCm * m, 0.45));
    spectrum.push_back({float(lambda),
                        float(Table(kSolar, lambda) * rayleigh * aerosol * ozone * gas * water)});
  }
  return SpectrumToRgb(spectrum);
}

}  // namespace bdlc
