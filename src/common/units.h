// Unit factors: a value in degrees times kDeg is in radians (the scene files and the data
// sheets speak degrees; the code computes in radians).
#pragma once

namespace kittwin {

inline constexpr double kDeg = 3.14159265358979323846 / 180.0;

}  // namespace kittwin
