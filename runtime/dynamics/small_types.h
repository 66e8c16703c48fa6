#pragma once
// Fixed-capacity Eigen types for the allocation-free evaluation of learned
// dynamics: dynamic sizes up to a compile-time maximum, stored inline (no
// heap), so a control-loop step never allocates.

#include <Eigen/Core>

namespace kg {

// Largest state dimension a learned dynamical system may have.
inline constexpr int kMaxDsDim = 6;
// Largest number of mixture components the runtime evaluates.
inline constexpr int kMaxDsComponents = 64;

using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDsDim, 1>;
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDsDim, kMaxDsDim>;
using ComponentVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDsComponents, 1>;

}  // namespace kg
