#pragma once
// Rotation of SH coefficients. Rotating a map by R (the new map is g(d) = f(Rᵀ d)) mixes the
// coefficients within each band only: g_l = M_l f_l with M_l[m][n] = ∫ Y_lm(d) Y_ln(Rᵀ d) dω, a
// (2l+1)² orthogonal matrix, found here by a quadrature exact for the degree-2l integrand.
#include <glm/mat3x3.hpp>

#include "probebake/sh/coeffs.h"

namespace probebake {

using Mat3 = glm::dmat3;

ShCoeffs RotateSh(const ShCoeffs& sh, const Mat3& rotation);

// The rotation of `--rotate yaw,pitch,roll` (degrees): roll about +Z, then pitch about +X, then
// yaw about +Y (up), R = Ry(yaw) · Rx(pitch) · Rz(roll); each positive angle turns
// counter-clockwise looking down its axis.
Mat3 RotationFromYawPitchRoll(double yawDegrees, double pitchDegrees, double rollDegrees);

}  // namespace probebake
