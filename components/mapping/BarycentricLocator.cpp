#include "components/mapping/BarycentricLocator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace flexgraph {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

/// How far coordinates in [0, 1] are exceeded: 0 inside.
double excessOf(const double* c, int n) {
    double e = 0;
    for (int i = 0; i < n; ++i)
        e = std::max({e, -c[i], c[i] - 1.0});
    return e;
}

/// The closest point to p on segment ab.
Vec3 closestOnSegment(const Vec3& a, const Vec3& b, const Vec3& p) {
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return a + t * ab;
}

// SOFA's hexahedron corners in the unit cube: (0,0,0) (1,0,0) (1,1,0) (0,1,0), then z = 1.
constexpr int cornerX[8] = {0, 1, 1, 0, 0, 1, 1, 0};
constexpr int cornerY[8] = {0, 0, 1, 1, 0, 0, 1, 1};
constexpr int cornerZ[8] = {0, 0, 0, 0, 1, 1, 1, 1};

double trilinear(int i, const Vec3& u) {
    const auto f = [](int c, double t) {
        return c ? t : 1.0 - t;
    };
    return f(cornerX[i], u.x()) * f(cornerY[i], u.y()) * f(cornerZ[i], u.z());
}

Vec3 trilinearGradient(int i, const Vec3& u) {
    const auto f = [](int c, double t) {
        return c ? t : 1.0 - t;
    };
    const auto df = [](int c) {
        return c ? 1.0 : -1.0;
    };
    return Vec3(df(cornerX[i]) * f(cornerY[i], u.y()) * f(cornerZ[i], u.z()),
                f(cornerX[i], u.x()) * df(cornerY[i]) * f(cornerZ[i], u.z()),
                f(cornerX[i], u.x()) * f(cornerY[i], u.y()) * df(cornerZ[i]));
}

} // namespace

BarycentricLocator::BarycentricLocator(const std::vector<Vec3>& restPoints, ElementKind kind,
                                       std::vector<Index> elements)
    : points_(restPoints)
    , kind_(kind)
    , perElement_(kind == ElementKind::Hexahedron ? 8
                  : kind == ElementKind::Triangle ? 3
                                                  : 4)
    , elements_(std::move(elements)) {
    buildGrid();
}

BarycentricLocator::Candidate BarycentricLocator::evaluate(std::size_t element, const Vec3& p) const {
    const Index* n = elements_.data() + element * static_cast<std::size_t>(perElement_);
    switch (kind_) {
    case ElementKind::Tetrahedron:
        return tetrahedron(n, p);
    case ElementKind::Hexahedron:
        return hexahedron(n, p);
    case ElementKind::Triangle:
        return triangle(n, p);
    case ElementKind::Quad:
        return quad(n, p);
    }
    return {inf, {}};
}

BarycentricLocator::Candidate BarycentricLocator::tetrahedron(const Index* n, const Vec3& p) const {
    const Vec3& a = points_[n[0]];
    Mat3 edges;
    edges << points_[n[1]] - a, points_[n[2]] - a, points_[n[3]] - a;
    const Eigen::FullPivLU<Mat3> lu(edges);
    if (!lu.isInvertible())
        return {inf, {}};
    const Vec3 l = lu.solve(p - a);
    Candidate c{0, {4, {n[0], n[1], n[2], n[3]}, {1.0 - l.sum(), l.x(), l.y(), l.z()}}};
    c.excess = excessOf(c.weights.weights.data(), 4);
    return c;
}

BarycentricLocator::Candidate BarycentricLocator::hexahedron(const Index* n, const Vec3& p) const {
    // Newton on the trilinear map from the cube's centre.
    Vec3 u(0.5, 0.5, 0.5);
    for (int it = 0; it < 30; ++it) {
        Vec3 x = Vec3::Zero();
        Mat3 jac = Mat3::Zero();
        for (int i = 0; i < 8; ++i) {
            x += trilinear(i, u) * points_[n[i]];
            jac += points_[n[i]] * trilinearGradient(i, u).transpose();
        }
        const Eigen::FullPivLU<Mat3> lu(jac);
        if (!lu.isInvertible())
            return {inf, {}};
        const Vec3 step = lu.solve(p - x);
        u += step;
        if (step.cwiseAbs().maxCoeff() < 1e-14)
            break;
    }
    Candidate c{excessOf(u.data(), 3), {8, {}, {}}};
    for (int i = 0; i < 8; ++i) {
        c.weights.nodes[static_cast<std::size_t>(i)] = n[i];
        c.weights.weights[static_cast<std::size_t>(i)] = trilinear(i, u);
    }
    return c;
}

BarycentricLocator::Candidate BarycentricLocator::triangle(const Index* n, const Vec3& p) const {
    const Vec3 &a = points_[n[0]], &b = points_[n[1]], &c = points_[n[2]];
    const Vec3 e1 = b - a, e2 = c - a, d = p - a;
    Eigen::Matrix2d g;
    g << e1.dot(e1), e1.dot(e2), e1.dot(e2), e2.dot(e2);
    const double det = g.determinant();
    if (!(std::abs(det) > 1e-300))
        return {inf, {}};
    const Eigen::Vector2d l = g.inverse() * Eigen::Vector2d(e1.dot(d), e2.dot(d));
    Candidate out{0, {3, {n[0], n[1], n[2]}, {1.0 - l.sum(), l.x(), l.y()}}};
    const Vec3 projection = a + l.x() * e1 + l.y() * e2;
    if (excessOf(out.weights.weights.data(), 3) == 0) {
        out.excess = (p - projection).norm();
        return out;
    }
    double best = inf;
    for (const auto& [u, v] : {std::pair{&a, &b}, std::pair{&b, &c}, std::pair{&c, &a}})
        best = std::min(best, (p - closestOnSegment(*u, *v, p)).norm());
    out.excess = best;
    return out;
}

BarycentricLocator::Candidate BarycentricLocator::quad(const Index* n, const Vec3& p) const {
    const Vec3 &a = points_[n[0]], &b = points_[n[1]], &c = points_[n[2]], &d = points_[n[3]];
    const auto at = [&](double u, double v) {
        return (1 - u) * (1 - v) * a + u * (1 - v) * b + u * v * c + (1 - u) * v * d;
    };
    // Gauss-Newton on |x(u, v) - p|^2 from the centre.
    double u = 0.5, v = 0.5;
    for (int it = 0; it < 30; ++it) {
        Eigen::Matrix<double, 3, 2> jac;
        jac.col(0) = (1 - v) * (b - a) + v * (c - d);
        jac.col(1) = (1 - u) * (d - a) + u * (c - b);
        const Eigen::Matrix2d normal = jac.transpose() * jac;
        if (!(std::abs(normal.determinant()) > 1e-300))
            return {inf, {}};
        const Eigen::Vector2d step = normal.inverse() * (jac.transpose() * (p - at(u, v)));
        u += step.x();
        v += step.y();
        if (step.cwiseAbs().maxCoeff() < 1e-14)
            break;
    }
    Candidate out{0, {4, {n[0], n[1], n[2], n[3]}, {(1 - u) * (1 - v), u * (1 - v), u * v, (1 - u) * v}}};
    out.excess = (p - at(std::clamp(u, 0.0, 1.0), std::clamp(v, 0.0, 1.0))).norm();
    return out;
}

void BarycentricLocator::buildGrid() {
    const std::size_t count = elements_.size() / static_cast<std::size_t>(perElement_);
    if (count == 0)
        return;
    Vec3 lo = Vec3::Constant(inf), hi = Vec3::Constant(-inf);
    double diagonals = 0;
    std::vector<std::pair<Vec3, Vec3>> boxes(count);
    for (std::size_t e = 0; e < count; ++e) {
        Vec3 a = Vec3::Constant(inf), b = Vec3::Constant(-inf);
        for (int j = 0; j < perElement_; ++j) {
            const Vec3& x = points_[elements_[e * static_cast<std::size_t>(perElement_) + static_cast<std::size_t>(j)]];
            a = a.cwiseMin(x);
            b = b.cwiseMax(x);
        }
        boxes[e] = {a, b};
        diagonals += (b - a).norm();
        lo = lo.cwiseMin(a);
        hi = hi.cwiseMax(b);
    }
    // Surfaces: a point off the surface by up to half an element is found in its cell.
    margin_ = isVolume() ? 0.0 : 0.5 * diagonals / static_cast<double>(count);
    lower_ = lo - Vec3::Constant(margin_);
    const Vec3 extent = (hi - lo + Vec3::Constant(2 * margin_)).cwiseMax(Vec3::Constant(1e-12));
    const int perAxis = std::clamp(static_cast<int>(std::cbrt(static_cast<double>(count))), 1, 64);
    for (int k = 0; k < 3; ++k)
        cells_[static_cast<std::size_t>(k)] = perAxis;
    cellSize_ = extent / perAxis;
    const std::size_t cellCount = static_cast<std::size_t>(perAxis) * perAxis * perAxis;
    std::vector<std::vector<int>> lists(cellCount);
    for (std::size_t e = 0; e < count; ++e) {
        const Vec3 a = boxes[e].first - Vec3::Constant(margin_), b = boxes[e].second + Vec3::Constant(margin_);
        std::array<int, 3> from{}, to{};
        for (int k = 0; k < 3; ++k) {
            from[static_cast<std::size_t>(k)] =
                std::clamp(static_cast<int>((a[k] - lower_[k]) / cellSize_[k]), 0, perAxis - 1);
            to[static_cast<std::size_t>(k)] =
                std::clamp(static_cast<int>((b[k] - lower_[k]) / cellSize_[k]), 0, perAxis - 1);
        }
        for (int z = from[2]; z <= to[2]; ++z)
            for (int y = from[1]; y <= to[1]; ++y)
                for (int x = from[0]; x <= to[0]; ++x)
                    lists[static_cast<std::size_t>(x + perAxis * (y + perAxis * z))].push_back(static_cast<int>(e));
    }
    cellBegin_.assign(cellCount + 1, 0);
    for (std::size_t c = 0; c < cellCount; ++c) {
        cellBegin_[c + 1] = cellBegin_[c] + static_cast<int>(lists[c].size());
        cellElements_.insert(cellElements_.end(), lists[c].begin(), lists[c].end());
    }
}

int BarycentricLocator::cellOf(const Vec3& p) const {
    int index = 0, stride = 1;
    for (int k = 0; k < 3; ++k) {
        const double t = (p[k] - lower_[k]) / cellSize_[k];
        if (!(t >= 0 && t < cells_[static_cast<std::size_t>(k)]))
            return -1;
        index += stride * static_cast<int>(t);
        stride *= cells_[static_cast<std::size_t>(k)];
    }
    return index;
}

BarycentricWeights BarycentricLocator::locate(const Vec3& p) const {
    Candidate best{inf, {}};
    const auto consider = [&](std::size_t e) {
        Candidate c = evaluate(e, p);
        if (c.excess < best.excess)
            best = c;
    };
    // A candidate of the point's cell is the answer when it holds the point
    // (volumes) or lies within the grid's margin (surfaces): every element
    // outside the cell is farther than that.
    if (const int cell = cellOf(p); cell >= 0) {
        for (int k = cellBegin_[static_cast<std::size_t>(cell)]; k < cellBegin_[static_cast<std::size_t>(cell) + 1];
             ++k)
            consider(static_cast<std::size_t>(cellElements_[static_cast<std::size_t>(k)]));
        if (best.excess <= (isVolume() ? 1e-10 : margin_))
            return best.weights;
    }
    best = {inf, {}};
    const std::size_t count = elements_.size() / static_cast<std::size_t>(perElement_);
    for (std::size_t e = 0; e < count; ++e)
        consider(e);
    return best.weights;
}

} // namespace flexgraph
