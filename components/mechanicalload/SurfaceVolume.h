#pragma once
/// The volume (m^3) enclosed by an oriented triangulated surface, as a
/// function of its points, with its exact gradient and Hessian: the
/// potential of a pressure load (SurfacePressureForceField).
///
/// With an apex o, V(x) = 1/6 sum_t (a - o) . ((b - o) x (c - o)) over the
/// triangles (a, b, c): the signed volume of the cones from o to each
/// triangle, positive for a surface oriented outward (counter-clockwise seen
/// from outside). dV/da = (b - o) x (c - o) / 6, and the Hessian couples the
/// corners of a triangle only: d2V/da db = -[c - o]x / 6, d2V/da dc = [b - o]x / 6
/// (cyclically; [y]x is the cross-product matrix), with zero diagonal blocks.
///
/// On a closed surface (every edge walked once in each direction) V does not
/// depend on o and p dV/dx_i is exactly the follower pressure load SOFA
/// applies, p A_t n_t / 3 per corner of each triangle t: around a closed
/// one-ring the o-terms telescope away. On an open surface the two differ at
/// the boundary vertices only, by terms along the normals of the cone faces
/// (o, boundary edge) that close it; they vanish where the boundary is fixed,
/// and they have no component in a plane through o in which the boundary
/// slides (a symmetry plane), so the energy is exact for those models.

#include <vector>

#include "framework/linalg/MatrixAccumulator.h"
#include "framework/math/Types.h"
#include "framework/mechanics/Configuration.h"

namespace flexgraph {

class SurfaceVolume {
public:
    SurfaceVolume() = default;
    /// `triangles` index the points of `layout`'s state; o is the apex (m).
    SurfaceVolume(const StateLayout* layout, std::vector<Triangle> triangles, const Vec3& apex);

    /// True when every edge is walked as often in one direction as in the other.
    static bool isClosed(const std::vector<Triangle>& triangles);

    double volume(const Configuration& q) const;
    /// g += scale dV/dx, in the system's DOF numbering.
    void addGradient(const Configuration& q, double scale, DofVector& g) const;
    /// K += scale d2V/dx2.
    void addHessian(const Configuration& q, double scale, MatrixAccumulator& K) const;
    /// K += scale g g^T over every pair of the surface's points (dense: n^2
    /// blocks for n points), g = dV/dx: the volume-dependent pressure's term.
    void addGradientOuterProduct(const Configuration& q, double scale, MatrixAccumulator& K) const;

    /// The same volume of points given directly (the rest positions, say).
    static double volume(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles, const Vec3& apex);
    /// The mean of the points the triangles use.
    static Vec3 centroid(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles);

    const std::vector<Triangle>& triangles() const { return triangles_; }
    const Vec3& apex() const { return apex_; }
    std::size_t pointCount() const { return points_.size(); }

private:
    /// The corners of triangle t relative to the apex.
    std::array<Vec3, 3> corners(const Configuration& q, const Triangle& t) const;
    int dof(Index point) const;

    const StateLayout* layout_ = nullptr;
    std::vector<Triangle> triangles_;
    std::vector<Index> points_;                  ///< the surface's points, ascending
    std::vector<std::array<int, 3>> localIndex_; ///< per triangle, its corners' positions in points_
    Vec3 apex_ = Vec3::Zero();
};

} // namespace flexgraph
