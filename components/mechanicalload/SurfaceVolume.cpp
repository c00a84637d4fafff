#include "components/mechanicalload/SurfaceVolume.h"

#include <algorithm>
#include <map>

namespace flexgraph {

namespace {

Mat3 crossMatrix(const Vec3& y) {
    Mat3 m;
    m << 0, -y.z(), y.y(), y.z(), 0, -y.x(), -y.y(), y.x(), 0;
    return m;
}

} // namespace

SurfaceVolume::SurfaceVolume(const StateLayout* layout, std::vector<Triangle> triangles, const Vec3& apex)
    : layout_(layout)
    , triangles_(std::move(triangles))
    , apex_(apex) {
    for (const Triangle& t : triangles_)
        points_.insert(points_.end(), t.begin(), t.end());
    std::sort(points_.begin(), points_.end());
    points_.erase(std::unique(points_.begin(), points_.end()), points_.end());
    for (const Triangle& t : triangles_) {
        std::array<int, 3> local;
        for (int c = 0; c < 3; ++c)
            local[c] = static_cast<int>(std::lower_bound(points_.begin(), points_.end(), t[c]) - points_.begin());
        localIndex_.push_back(local);
    }
}

bool SurfaceVolume::isClosed(const std::vector<Triangle>& triangles) {
    std::map<std::pair<Index, Index>, int> balance; // +1 walked low to high, -1 high to low
    for (const Triangle& t : triangles)
        for (int c = 0; c < 3; ++c) {
            const Index a = t[c], b = t[(c + 1) % 3];
            balance[{std::min(a, b), std::max(a, b)}] += a < b ? 1 : -1;
        }
    return std::all_of(balance.begin(), balance.end(), [](const auto& e) { return e.second == 0; });
}

double SurfaceVolume::volume(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles,
                             const Vec3& apex) {
    double v = 0;
    for (const Triangle& t : triangles)
        v += (points[t[0]] - apex).dot((points[t[1]] - apex).cross(points[t[2]] - apex));
    return v / 6;
}

Vec3 SurfaceVolume::centroid(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles) {
    std::vector<Index> used;
    for (const Triangle& t : triangles)
        used.insert(used.end(), t.begin(), t.end());
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    Vec3 sum = Vec3::Zero();
    for (Index i : used)
        sum += points[i];
    return used.empty() ? sum : Vec3(sum / static_cast<double>(used.size()));
}

int SurfaceVolume::dof(Index point) const {
    return dofIndex<Vec3Types>(*layout_, point);
}

std::array<Vec3, 3> SurfaceVolume::corners(const Configuration& q, const Triangle& t) const {
    return {q.point(*layout_, t[0]) - apex_, q.point(*layout_, t[1]) - apex_, q.point(*layout_, t[2]) - apex_};
}

double SurfaceVolume::volume(const Configuration& q) const {
    double v = 0;
    for (const Triangle& t : triangles_) {
        const auto [a, b, c] = corners(q, t);
        v += a.dot(b.cross(c));
    }
    return v / 6;
}

void SurfaceVolume::addGradient(const Configuration& q, double scale, DofVector& g) const {
    const double s = scale / 6;
    for (const Triangle& t : triangles_) {
        const auto [a, b, c] = corners(q, t);
        g.segment<3>(dof(t[0])) += s * b.cross(c);
        g.segment<3>(dof(t[1])) += s * c.cross(a);
        g.segment<3>(dof(t[2])) += s * a.cross(b);
    }
}

void SurfaceVolume::addHessian(const Configuration& q, double scale, MatrixAccumulator& K) const {
    const double s = scale / 6;
    for (const Triangle& t : triangles_) {
        const std::array<Vec3, 3> y = corners(q, t);
        // d2V/dy_i dy_j = -[y_k]x / 6 for (i, j, k) cyclic, its transpose for j, i.
        for (int i = 0; i < 3; ++i) {
            const int j = (i + 1) % 3, k = (i + 2) % 3;
            const Mat3 block = -s * crossMatrix(y[k]);
            K.addBlock(dof(t[i]), dof(t[j]), block);
            K.addBlock(dof(t[j]), dof(t[i]), block.transpose());
        }
    }
}

void SurfaceVolume::addGradientOuterProduct(const Configuration& q, double scale, MatrixAccumulator& K) const {
    // A per-thread workspace: force fields are evaluated from several threads,
    // and after a thread's first call this allocates nothing.
    thread_local std::vector<Vec3> gradient;
    gradient.assign(points_.size(), Vec3::Zero());
    for (std::size_t e = 0; e < triangles_.size(); ++e) {
        const auto [a, b, c] = corners(q, triangles_[e]);
        gradient[localIndex_[e][0]] += b.cross(c) / 6;
        gradient[localIndex_[e][1]] += c.cross(a) / 6;
        gradient[localIndex_[e][2]] += a.cross(b) / 6;
    }
    for (std::size_t i = 0; i < points_.size(); ++i)
        for (std::size_t j = 0; j < points_.size(); ++j)
            K.addBlock(dof(points_[i]), dof(points_[j]), scale * gradient[i] * gradient[j].transpose());
}

} // namespace flexgraph
