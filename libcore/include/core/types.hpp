// SPDX-License-Identifier: MIT
/// Basic vector types and the unit statement of grantherm.
///
/// Units: SI throughout (m, kg, s, N, J, Pa). "Temperature" is an energy in J (k_B = 1).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace core {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec3i = Eigen::Vector3i;
using Index = std::int64_t;

/// Flow, gradient and vorticity axes of simple shear (physics.md §4).
inline constexpr int kFlowAxis = 0;
inline constexpr int kGradientAxis = 1;
inline constexpr int kVorticityAxis = 2;

/// Species labels of the bidisperse packing (formats.md §5.4: 0 = small, 1 = large).
inline constexpr int kSmall = 0;
inline constexpr int kLarge = 1;

/// Invalid physical input (a bad parameter, an impossible packing). The message names the
/// parameter, its value and what is allowed; applications map it to exit code 2.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A numerical failure during a run (NaN, overlap beyond bound, violated time-step criterion).
/// The message names the step, the particle and the numbers.
class NumericalError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Throws InputError "<key> = <value> is out of range; allowed: <allowed>" unless `ok`: the one
/// wording of every range check, so that messages name the key, the value and the allowed range.
void requireInRange(bool ok, const char* key, double value, const char* allowed);

} // namespace core
