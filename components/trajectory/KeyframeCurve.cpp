#include "components/trajectory/KeyframeCurve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flexgraph {

std::optional<Interpolation> parseInterpolation(std::string_view name) {
    if (name == "linear")
        return Interpolation::Linear;
    if (name == "cubic")
        return Interpolation::Cubic;
    if (name == "minimumJerk")
        return Interpolation::MinimumJerk;
    return std::nullopt;
}

const char* interpolationName(Interpolation mode) {
    switch (mode) {
    case Interpolation::Linear:
        return "linear";
    case Interpolation::Cubic:
        return "cubic";
    case Interpolation::MinimumJerk:
        return "minimumJerk";
    }
    return "";
}

Mat3 leftJacobian(const Vec3& r) {
    const double a = r.norm();
    const Mat3 s = rotation::skew(r);
    // J_l = I + (1 - cos a)/a^2 S + (a - sin a)/a^3 S^2; series below 1e-4 rad.
    double b, c;
    if (a < 1e-4) {
        b = 0.5 - a * a / 24.0;
        c = 1.0 / 6.0 - a * a / 120.0;
    } else {
        b = (1.0 - std::cos(a)) / (a * a);
        c = (a - std::sin(a)) / (a * a * a);
    }
    return Mat3::Identity() + b * s + c * s * s;
}

Vec3 leftJacobianRate(const Vec3& r, const Vec3& dr, const Vec3& v) {
    // J_l = I + b S + c S^2 (S = [r]x): d/dt J_l v = (r.dr)(b'/a [r]x + c'/a S^2) v + b [dr]x v + c ([dr]x S + S [dr]x)
    // v.
    const double a = r.norm(), a2 = a * a;
    double b, c, dbOverA, dcOverA;
    if (a < 0.05) {
        b = 0.5 - a2 / 24.0 + a2 * a2 / 720.0;
        c = 1.0 / 6.0 - a2 / 120.0 + a2 * a2 / 5040.0;
        dbOverA = -1.0 / 12.0 + a2 / 180.0 - a2 * a2 / 6720.0;
        dcOverA = -1.0 / 60.0 + a2 / 1260.0 - a2 * a2 / 60480.0;
    } else {
        const double sa = std::sin(a), ca = std::cos(a);
        b = (1.0 - ca) / a2;
        c = (a - sa) / (a2 * a);
        dbOverA = (a * sa - 2.0 * (1.0 - ca)) / (a2 * a2);
        dcOverA = ((1.0 - ca) * a - 3.0 * (a - sa)) / (a2 * a2 * a);
    }
    const Vec3 rv = r.cross(v), dv = dr.cross(v);
    return r.dot(dr) * (dbOverA * rv + dcOverA * r.cross(rv)) + b * dv + c * (dr.cross(rv) + r.cross(dv));
}

KeyframeCurve::KeyframeCurve(Keyframes keyframes, Interpolation mode)
    : k_(std::move(keyframes))
    , mode_(mode) {
    if (const std::string problem = keyframeProblem(k_); !problem.empty())
        throw std::invalid_argument(problem);
    for (Rigid3& pose : k_.poses) // files keep quaternions as written; the curve needs unit ones
        pose.orientation = k_.kind == StateKind::Vec3 ? Quat::Identity() : pose.orientation.normalized();
    const std::size_t n = k_.times.size();
    steps_.assign(n > 0 ? n - 1 : 0, Vec3::Zero());
    for (std::size_t i = 0; i + 1 < n; ++i)
        steps_[i] = rotation::logMap(k_.poses[i + 1].orientation * k_.poses[i].orientation.conjugate());
    if (mode_ == Interpolation::Cubic)
        computeKnotVelocities();
}

void KeyframeCurve::computeKnotVelocities() {
    const std::size_t n = k_.times.size();
    knotVelocity_.assign(n, Vec3::Zero());
    knotAngular_.assign(n, Vec3::Zero());
    // Bessel tangents: the slope at t_i of the parabola through knots i-1, i, i+1.
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double h0 = k_.times[i] - k_.times[i - 1], h1 = k_.times[i + 1] - k_.times[i];
        const Vec3 d0 = (k_.poses[i].center - k_.poses[i - 1].center) / h0;
        const Vec3 d1 = (k_.poses[i + 1].center - k_.poses[i].center) / h1;
        knotVelocity_[i] = (h1 * d0 + h0 * d1) / (h0 + h1);
        knotAngular_[i] = (h1 * steps_[i - 1] / h0 + h0 * steps_[i] / h1) / (h0 + h1);
    }
    endTangent_.assign(steps_.size(), Vec3::Zero());
    for (std::size_t i = 0; i < steps_.size(); ++i)
        endTangent_[i] = rotation::invLeftJacobian(steps_[i]) * knotAngular_[i + 1];
}

TrajectorySample KeyframeCurve::evaluate(double t) const {
    const std::vector<double>& ts = k_.times;
    TrajectorySample s;
    if (!(t > ts.front())) { // also NaN: hold the start
        s.pose = k_.poses.front();
        return s;
    }
    if (t >= ts.back()) {
        s.pose = k_.poses.back();
        return s;
    }
    // Segment i with t_i <= t < t_i+1.
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin()) - 1;
    const double h = ts[i + 1] - ts[i];
    const double u = (t - ts[i]) / h;
    switch (mode_) {
    case Interpolation::Linear:
        return linear(i, u, h);
    case Interpolation::MinimumJerk:
        return minimumJerk(i, u, h);
    case Interpolation::Cubic:
        return cubic(i, u, h);
    }
    return s;
}

TrajectorySample KeyframeCurve::linear(std::size_t i, double u, double h) const {
    TrajectorySample s;
    const Vec3 dp = k_.poses[i + 1].center - k_.poses[i].center;
    s.pose.center = k_.poses[i].center + u * dp;
    s.pose.orientation = (rotation::expMap(u * steps_[i]) * k_.poses[i].orientation).normalized();
    s.velocity = dp / h;
    s.angularVelocity = steps_[i] / h;
    return s;
}

TrajectorySample KeyframeCurve::minimumJerk(std::size_t i, double u, double h) const {
    const double u2 = u * u, u3 = u2 * u;
    const double p = u3 * (10.0 - 15.0 * u + 6.0 * u2);
    const double dp = 30.0 * u2 * (1.0 - 2.0 * u + u2) / h;
    const double ddp = 60.0 * u * (1.0 - 3.0 * u + 2.0 * u2) / (h * h);
    TrajectorySample s;
    const Vec3 delta = k_.poses[i + 1].center - k_.poses[i].center;
    s.pose.center = k_.poses[i].center + p * delta;
    s.pose.orientation = (rotation::expMap(p * steps_[i]) * k_.poses[i].orientation).normalized();
    s.velocity = dp * delta;
    s.acceleration = ddp * delta;
    s.angularVelocity = dp * steps_[i]; // a fixed axis: w = s' theta, dw/dt = s'' theta
    s.angularAcceleration = ddp * steps_[i];
    return s;
}

TrajectorySample KeyframeCurve::cubic(std::size_t i, double u, double h) const {
    const double u2 = u * u, u3 = u2 * u;
    // Hermite basis (value, first and second derivative in u) for p0, h m0, p1, h m1.
    const double b00 = 2 * u3 - 3 * u2 + 1, b10 = u3 - 2 * u2 + u, b01 = -2 * u3 + 3 * u2, b11 = u3 - u2;
    const double d00 = 6 * u2 - 6 * u, d10 = 3 * u2 - 4 * u + 1, d01 = -d00, d11 = 3 * u2 - 2 * u;
    const double e00 = 12 * u - 6, e10 = 6 * u - 4, e01 = -e00, e11 = 6 * u - 2;
    const Vec3& p0 = k_.poses[i].center;
    const Vec3& p1 = k_.poses[i + 1].center;
    const Vec3 m0 = h * knotVelocity_[i], m1 = h * knotVelocity_[i + 1];
    TrajectorySample s;
    s.pose.center = b00 * p0 + b10 * m0 + b01 * p1 + b11 * m1;
    s.velocity = (d00 * p0 + d10 * m0 + d01 * p1 + d11 * m1) / h;
    s.acceleration = (e00 * p0 + e10 * m0 + e01 * p1 + e11 * m1) / (h * h);
    // Rotation in the log coordinates of the segment's start: r(0) = 0.
    const Vec3 w0 = h * knotAngular_[i], w1 = h * endTangent_[i];
    const Vec3 r = b10 * w0 + b01 * steps_[i] + b11 * w1;
    const Vec3 dr = (d10 * w0 + d01 * steps_[i] + d11 * w1) / h;
    const Vec3 ddr = (e10 * w0 + e01 * steps_[i] + e11 * w1) / (h * h);
    s.pose.orientation = (rotation::expMap(r) * k_.poses[i].orientation).normalized();
    const Mat3 jl = leftJacobian(r);
    s.angularVelocity = jl * dr;
    s.angularAcceleration = jl * ddr + leftJacobianRate(r, dr, dr);
    return s;
}

} // namespace flexgraph
