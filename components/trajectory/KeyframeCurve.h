#pragma once
/// A hand's pose as a function of time, interpolated between keyframes.
///
/// Interpolations (on each segment [t_i, t_i+1], h = t_i+1 - t_i, u = (t - t_i)/h):
///  * linear: p = p_i + u (p_i+1 - p_i); R = exp(u theta_i) R_i with theta_i =
///    log(R_i+1 R_i^T) (slerp). Continuous pose, velocity jumps at keyframes.
///  * cubic: C1 cubic Hermite spline. Knot velocities are Bessel's (the
///    derivative of the parabola through the knot and its two neighbours),
///    zero at the first and last keyframe so that the velocity is continuous
///    into the holds. Rotations: r(u) = log(R R_i^T) is the Hermite cubic with
///    r(0) = 0, r(1) = theta_i, r'(0) = h w_i, r'(1) = h J_l^-1(theta_i) w_i+1,
///    so the world angular velocity w = J_l(r) r'/h is continuous (C1 on SO(3)).
///    Not C2: the acceleration jumps at interior keyframes.
///  * minimumJerk: p = p_i + s(u) (p_i+1 - p_i), R = exp(s(u) theta_i) R_i with
///    s = 10u^3 - 15u^4 + 6u^5, the minimum-jerk profile of a rest-to-rest move:
///    velocity and acceleration are zero at every keyframe (C2, the hand stops
///    at each keyframe).
/// Rotations go the shorter way (|theta_i| <= pi). Before the first and after
/// the last keyframe the pose holds, with zero velocity.
///
/// Units: s, m, m/s, m/s^2; rad/s and rad/s^2 for world-frame angular
/// velocities and accelerations.

#include <optional>
#include <string_view>
#include <vector>

#include "components/trajectory/Keyframes.h"

namespace flexgraph {

enum class Interpolation { Linear, Cubic, MinimumJerk };

/// "linear", "cubic", "minimumJerk"; nullopt otherwise.
std::optional<Interpolation> parseInterpolation(std::string_view name);
const char* interpolationName(Interpolation mode);

/// The pose and its derivatives at one time.
struct TrajectorySample {
    Rigid3 pose;
    Vec3 velocity = Vec3::Zero();            ///< m/s
    Vec3 angularVelocity = Vec3::Zero();     ///< rad/s, world frame: dR/dt = [w]x R
    Vec3 acceleration = Vec3::Zero();        ///< m/s^2
    Vec3 angularAcceleration = Vec3::Zero(); ///< rad/s^2, dw/dt in the world frame
};

class KeyframeCurve {
public:
    KeyframeCurve() = default;
    /// Throws std::invalid_argument with keyframeProblem()'s text on bad keyframes.
    KeyframeCurve(Keyframes keyframes, Interpolation mode);

    /// The pose and its derivatives at t (s). Allocation-free.
    TrajectorySample evaluate(double t) const;

    const Keyframes& keyframes() const { return k_; }
    Interpolation interpolation() const { return mode_; }
    double startTime() const { return k_.times.front(); }
    double endTime() const { return k_.times.back(); }

private:
    TrajectorySample linear(std::size_t i, double u, double h) const;
    TrajectorySample minimumJerk(std::size_t i, double u, double h) const;
    TrajectorySample cubic(std::size_t i, double u, double h) const;
    void computeKnotVelocities();

    Keyframes k_;
    Interpolation mode_ = Interpolation::Linear;
    std::vector<Vec3> steps_;        ///< theta_i = log(R_i+1 R_i^T), per segment
    std::vector<Vec3> knotVelocity_; ///< cubic: m_i (m/s)
    std::vector<Vec3> knotAngular_;  ///< cubic: w_i (rad/s)
    std::vector<Vec3> endTangent_;   ///< cubic: J_l^-1(theta_i) w_i+1, per segment
};

/// The left Jacobian of SO(3): d/dt exp(r) = [J_l(r) r']x exp(r).
Mat3 leftJacobian(const Vec3& r);
/// d/dt (J_l(r)) applied to v, for r moving at rate dr: (dJ_l/dr [dr]) v.
Vec3 leftJacobianRate(const Vec3& r, const Vec3& dr, const Vec3& v);

} // namespace flexgraph
