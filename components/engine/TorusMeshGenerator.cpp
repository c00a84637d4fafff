/// TorusMeshGenerator: the tetrahedral O-ring of the paper's Section IV. The
/// torus is cut into nbSlices cross-sections around `axis`; each section is
/// a centre node on the centre-line circle (radius `radius`) plus
/// nbCircleNodes nodes on the section circle (radius `crossSectionRadius`).
/// The paper's ring: 64 slices x (1 + 16) nodes = 1088 nodes, and each of the
/// 64 x 16 wedges between two sections splits into 3 tetrahedra = 3072.
///
/// Node numbering: slice s holds node 17 s (its centre) and 17 s + 1 + k, the
/// k-th circle node at angle 2 pi k / nbCircleNodes from the outward radial
/// direction towards `axis`. Slices turn counter-clockwise about `axis` from
/// `startDirection`.
///
/// The wedge between sections s and s + 1 over the fan triangle
/// (C, P_k, P_k+1) splits as
///     (C, P_k, P_k+1, C'),  (C', P_k, P_k+1, P'_k+1),  (C', P_k, P'_k+1, P'_k)
/// (primes: section s + 1). Every inner quad face (C, P_k, P'_k, C') is cut
/// along C'-P_k by both wedges sharing it, so the mesh is conforming; each
/// tetrahedron is ordered to have a positive volume.

#include <cmath>
#include <numbers>

#include "components/engine/AxisBasis.h"
#include "framework/core/ObjectFactory.h"
#include "framework/math/Types.h"

namespace flexgraph {

namespace {

class TorusMeshGenerator final : public Component {
public:
    Data<Vec3> d_center{this, "center", Vec3::Zero(), "centre of the torus (m)"};
    Data<Vec3> d_axis{this, "axis", Vec3(0, 0, 1), "the torus' axis of revolution (any length but zero)"};
    Data<double> d_radius{this, "radius", 0.0, "radius of the centre line (m); required; the paper: 26.05 mm",
                          rules::positive<double>()};
    Data<double> d_crossSectionRadius{this, "crossSectionRadius", 0.0,
                                      "radius of the cross-section (m); required, below radius; the paper: 1.55 mm",
                                      rules::positive<double>()};
    Data<int> d_nbSlices{this, "nbSlices", 64, "number of cross-sections around the axis (the paper: 64)",
                         rules::inRange(3, 1'000'000)};
    Data<int> d_nbCircleNodes{this, "nbCircleNodes", 16,
                              "nodes on each cross-section's circle, besides its centre (the paper: 16)",
                              rules::inRange(3, 1'000'000)};
    Data<Vec3> d_startDirection{this, "startDirection", Vec3::Zero(),
                                "direction from the centre to slice 0; default: the world axis least aligned "
                                "with `axis`"};

    Data<std::vector<Vec3>> d_position{this, "position", {}, "the nodes (m)", {}, BaseData::Kind::Output};
    Data<std::vector<Tetrahedron>> d_tetrahedra{
        this, "tetrahedra", {}, "the tetrahedra, each with a positive volume", {}, BaseData::Kind::Output};

    void init(InitContext&) override {
        if (!d_radius.isSet() || !d_crossSectionRadius.isSet())
            throw ComponentError("set radius and crossSectionRadius (m)");
        if (!(d_crossSectionRadius.value() < d_radius.value()))
            throw ComponentError("crossSectionRadius " + printValue(d_crossSectionRadius.value()) +
                                 " m must be below radius " + printValue(d_radius.value()) + " m");
        const long slices = d_nbSlices.value(), perCircle = d_nbCircleNodes.value();
        if ((perCircle + 1) * slices > 10'000'000L)
            throw ComponentError("more than 10 million nodes");
        d_position.setValue(nodes());
        d_tetrahedra.setValue(tetrahedra());
    }

private:
    int perSlice() const { return d_nbCircleNodes.value() + 1; }

    std::vector<Vec3> nodes() const {
        const auto [axis, start] = axes();
        const int slices = d_nbSlices.value(), circle = d_nbCircleNodes.value();
        std::vector<Vec3> points;
        points.reserve(static_cast<std::size_t>(slices * perSlice()));
        for (int s = 0; s < slices; ++s) {
            const double phi = 2 * std::numbers::pi * s / slices;
            const Vec3 radial = std::cos(phi) * start + std::sin(phi) * axis.cross(start);
            const Vec3 centre = d_center.value() + d_radius.value() * radial;
            points.push_back(centre);
            for (int k = 0; k < circle; ++k) {
                const double theta = 2 * std::numbers::pi * k / circle;
                points.push_back(centre +
                                 d_crossSectionRadius.value() * (std::cos(theta) * radial + std::sin(theta) * axis));
            }
        }
        return points;
    }

    std::vector<Tetrahedron> tetrahedra() const {
        const std::vector<Vec3>& x = d_position.value();
        const int slices = d_nbSlices.value(), circle = d_nbCircleNodes.value();
        std::vector<Tetrahedron> tets;
        tets.reserve(static_cast<std::size_t>(3 * slices * circle));
        const auto node = [&](int s, int k) { // k = -1: the centre
            return static_cast<Index>((s % slices) * perSlice() + 1 + k);
        };
        const auto add = [&](Tetrahedron t) {
            const Vec3 a = x[t[1]] - x[t[0]], b = x[t[2]] - x[t[0]], c = x[t[3]] - x[t[0]];
            if (a.dot(b.cross(c)) < 0)
                std::swap(t[2], t[3]);
            tets.push_back(t);
        };
        for (int s = 0; s < slices; ++s)
            for (int k = 0; k < circle; ++k) {
                const Index c = node(s, -1), p = node(s, k), q = node(s, (k + 1) % circle);
                const Index c1 = node(s + 1, -1), p1 = node(s + 1, k), q1 = node(s + 1, (k + 1) % circle);
                add({c, p, q, c1});
                add({c1, p, q, q1});
                add({c1, p, q1, p1});
            }
        return tets;
    }

    /// The unit axis and the unit direction of slice 0, normal to it.
    std::pair<Vec3, Vec3> axes() const {
        return axisBasis(d_axis.value(), d_startDirection.value(), d_startDirection.isSet(),
                         "the torus' axis of revolution");
    }
};

const bool registered = registerComponent<TorusMeshGenerator>(
    {.tag = "TorusMeshGenerator",
     .description = "Tetrahedral torus of the paper's Section IV: slices of a centre node plus a circle of "
                    "nodes, each wedge split into 3 positively oriented tetrahedra (64 x 17 nodes, 3072 tets)"});

} // namespace
} // namespace flexgraph
