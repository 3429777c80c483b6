#pragma once
// Small numeric helpers shared by the sphere layouts. Vectors are GLM double vectors in the
// glTF world frame (right-handed, +Y up), see ../shared/CONVENTIONS.md "World frame".
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/geometric.hpp>
#include <cmath>
#include <numbers>

namespace probebake {

using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;
inline constexpr double kFourPi = 4.0 * std::numbers::pi;
inline constexpr double kInvPi = std::numbers::inv_pi;  // a product where a hot path would divide by π

// signNotZero of Cigolle et al. 2014: +1 for a >= 0 (so that 0 maps to a definite half).
inline double SignNotZero(double a) { return a >= 0.0 ? 1.0 : -1.0; }

inline double Clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

}  // namespace probebake
