#include "components/spring/SpringNetwork.h"

#include <cmath>

namespace flexgraph {

namespace detail {

void Tuple<LinearSpring>::set(LinearSpring& s, int k, std::string_view tok) {
    constexpr std::int64_t maxIndex = std::numeric_limits<Index>::max() - 1;
    switch (k) {
    case 0:
        s.a = static_cast<Index>(parseIntegerToken(tok, 0, maxIndex));
        break;
    case 1:
        s.b = static_cast<Index>(parseIntegerToken(tok, 0, maxIndex));
        break;
    case 2:
        s.stiffness = parseNumber(tok);
        break;
    case 3:
        s.damping = parseNumber(tok);
        break;
    default:
        s.restLength = parseNumber(tok);
    }
}

void Tuple<LinearSpring>::print(const LinearSpring& s, std::string& out) {
    out += std::to_string(s.a) + ' ' + std::to_string(s.b) + ' ';
    text::appendDouble(out, s.stiffness);
    out += ' ';
    text::appendDouble(out, s.damping);
    out += ' ';
    text::appendDouble(out, s.restLength);
}

void Tuple<LinearSpring>::finish(LinearSpring& s) {
    if (s.stiffness < 0 || s.damping < 0 || s.restLength < 0)
        throw ParseError("a spring's stiffness, damping and rest length must be >= 0");
}

} // namespace detail

namespace {

/// Geometry of one spring at q: direction, length, and whether it is slack.
struct SpringState {
    Vec3 u;
    double length;
    bool active;
};

template <class S>
SpringState springState(const S& s, const Vec3& xa, const Vec3& xb) {
    const Vec3 delta = xb - xa;
    const double d = delta.norm();
    SpringState st{d > 0 ? Vec3(delta / d) : Vec3::UnitX(), d, true};
    if (s.elongationOnly && d <= s.restLength)
        st.active = false;
    return st;
}

} // namespace

Vec3 SpringNetwork::point(const Configuration& q, const StateLayout& l, Index i) const {
    if (dimension_ == 3)
        return q.point(l, i);
    Vec3 p = Vec3::Zero();
    for (int c = 0; c < dimension_; ++c)
        p[c] = q.q[static_cast<std::size_t>(l.coordOffset + dimension_ * static_cast<int>(i) + c)];
    return p;
}

void SpringNetwork::addSpringBlock(MatrixAccumulator& K, const Spring& s, const Mat3& block) const {
    const int a = dof(*first_, s.a), b = dof(*second_, s.b);
    if (dimension_ == 3) {
        K.addPairBlock(a, b, block);
        return;
    }
    // The Hessian on the point's own coordinates: the block's leading part.
    for (int r = 0; r < dimension_; ++r)
        for (int c = 0; c < dimension_; ++c) {
            K.add(a + r, a + c, block(r, c));
            K.add(b + r, b + c, block(r, c));
            K.add(a + r, b + c, -block(r, c));
            K.add(b + r, a + c, -block(r, c));
        }
}

double SpringNetwork::energy(const Configuration& q) const {
    double e = 0;
    for (const Spring& s : springs_) {
        const SpringState st = springState(s, point(q, *first_, s.a), point(q, *second_, s.b));
        if (st.active)
            e += 0.5 * s.stiffness * (st.length - s.restLength) * (st.length - s.restLength);
    }
    return e;
}

void SpringNetwork::addForce(const Configuration& q, DofVector& f) const {
    for (const Spring& s : springs_) {
        const SpringState st = springState(s, point(q, *first_, s.a), point(q, *second_, s.b));
        if (!st.active)
            continue;
        // Tension pulls a towards b.
        const Vec3 tension = s.stiffness * (st.length - s.restLength) * st.u;
        const int a = dof(*first_, s.a), b = dof(*second_, s.b);
        for (int c = 0; c < dimension_; ++c) {
            f[a + c] += tension[c];
            f[b + c] -= tension[c];
        }
    }
}

void SpringNetwork::addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const {
    for (const Spring& s : springs_) {
        const SpringState st = springState(s, point(q, *first_, s.a), point(q, *second_, s.b));
        if (!st.active)
            continue;
        const Mat3 uu = st.u * st.u.transpose();
        Mat3 block = s.stiffness * uu;
        if (st.length > 0)
            block += s.stiffness * (1.0 - s.restLength / st.length) * (Mat3::Identity() - uu);
        addSpringBlock(K, s, scale * block);
    }
}

void SpringNetwork::addDamping(const Configuration& q, MatrixAccumulator& C, double scale) const {
    for (const Spring& s : springs_) {
        if (s.damping == 0)
            continue;
        const SpringState st = springState(s, point(q, *first_, s.a), point(q, *second_, s.b));
        if (!st.active)
            continue;
        addSpringBlock(C, s, scale * s.damping * st.u * st.u.transpose());
    }
}

bool SpringNetwork::hasDamping() const {
    for (const Spring& s : springs_)
        if (s.damping != 0)
            return true;
    return false;
}

} // namespace flexgraph
