#pragma once
/// A rotation drawn uniformly from SO(3): a normalised quaternion of four
/// standard normal draws. Deterministic for a given generator state.

#include <random>

#include <Eigen/Geometry>

#include "framework/math/Types.h"

namespace flexgraph::test {

inline Mat3 randomRotation(std::mt19937& rng) {
    std::normal_distribution<double> n(0, 1);
    return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

} // namespace flexgraph::test
