/// @file
/// Angle units. The API takes radians unless a name ends in `_deg`; these convert at
/// the boundary (options, files, reports) so no file keeps its own copy of pi.
#pragma once

namespace vireloc {

/// Pi, to double precision.
inline constexpr double kPi = 3.14159265358979323846;

/// Degrees to radians.
constexpr double DegToRad(double degrees) { return degrees * kPi / 180.0; }

/// Radians to degrees.
constexpr double RadToDeg(double radians) { return radians * 180.0 / kPi; }

}  // namespace vireloc
