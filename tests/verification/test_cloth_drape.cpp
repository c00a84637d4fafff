// A cloth ribbon draped between two supports: TriangularFEMForceField (the
// membrane) with TriangularBendingSprings, under its weight, against the
// elastic catenary (docs/verification.md, "Membranes and bending springs").
//
// The ribbon, of rest length L0 = 2 m and width b = 0.1 m, is pinned along its
// two short ends, a span D = 1.8 m apart at the same height; its weight is
// w = rho b g per unit rest length. A membrane has no bending stiffness, and
// in uniaxial tension with free sides this one's tension is exactly EA (l - 1)
// with EA = E b (test_membrane_closed_forms.cpp), so the ribbon is an elastic
// catenary. Derived here (Irvine's cable): with s the rest arc length, H the
// horizontal tension and V(s) = w (L0/2 - s) the vertical one, T = |(H, V)|,
// dx/ds = H/T + H/EA and dz/ds = -(V/T + V/EA); the span fixes H through
//     D = H L0 / EA + (2 H / w) asinh(w L0 / (2 H)),
// and the sag at mid-span is w L0^2 / (8 EA) + (sqrt(H^2 + (w L0/2)^2) - H) / w.
// The bending springs join corners two cells apart: they resist the fold of
// the drape only like theta^4 but also stiffen the ribbon in its plane, so the
// catenary is their limit k -> 0. Checked: without springs the sag converges
// to the closed form at second order in the cell size; with springs the sag
// departs from it in proportion to k, and less (stiffer) for larger k.

#include <cmath>
#include <cstdio>
#include <sstream>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"

#include "support/TestScene.h"
#include "support/TriangleSheet.h"

namespace flexgraph {
namespace {

constexpr double restLength = 2.0, width = 0.1, span = 1.8;
constexpr double young = 1000, density = 0.5, gravity = 9.81; // N/m, kg/m^2, m/s^2
constexpr double axialStiffness = young * width;              // EA (N)
constexpr double weight = density * width * gravity;          // w (N/m)

double spanOf(double H) {
    return H * restLength / axialStiffness + 2 * H / weight * std::asinh(weight * restLength / (2 * H));
}

double elasticCatenarySag() {
    double lo = 1e-6, hi = 1e3; // the span grows with H: bisection
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (spanOf(mid) < span ? lo : hi) = mid;
    }
    const double H = 0.5 * (lo + hi), V0 = weight * restLength / 2;
    return weight * restLength * restLength / (8 * axialStiffness) + (std::sqrt(H * H + V0 * V0) - H) / weight;
}

/// The start: the inextensible catenary of the same length and span, L0 = 2 a sinh(D / (2 a)).
Vec3 inextensibleCatenary(double s, double y) {
    double lo = 0.05, hi = 100;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (2 * mid * std::sinh(span / (2 * mid)) > restLength ? lo : hi) = mid;
    }
    const double a = 0.5 * (lo + hi), u = s - restLength / 2;
    return Vec3(span / 2 + a * std::asinh(u / a), y, std::sqrt(a * a + u * u) - a * std::cosh(span / (2 * a)));
}

struct Drape {
    double sag;
    long newtonIterations;
};

Drape drape(int cells, const std::string& bending) {
    const test::TriangleSheet ribbon = test::triangleSheet(cells, 2, restLength, width);
    std::vector<Vec3> start;
    for (const Vec3& X : ribbon.points)
        start.push_back(inextensibleCatenary(X.x(), X.y()));
    std::vector<double> lumped(ribbon.points.size(), 0.0); // rho g A / 3 from each triangle's rest area
    for (const auto& t : ribbon.triangles) {
        const auto& p = ribbon.points;
        const double area = 0.5 * (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).norm();
        for (int v : t)
            lumped[v] += density * gravity * area / 3;
    }
    std::ostringstream indices, forces, ends;
    forces.precision(17);
    for (std::size_t v = 0; v < lumped.size(); ++v) {
        indices << v << ' ';
        forces << "0 0 " << -lumped[v] << "  ";
        const double x = ribbon.points[v].x();
        if (x == 0 || x == restLength)
            ends << v << ' ';
    }
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" triangles=")" +
                                    ribbon.trianglesText() +
                                    R"("/>
  <MechanicalObject name="dofs" rest_position=")" +
                                    ribbon.positionText() + "\" position=\"" + test::TriangleSheet::text(start) + R"("/>
  <TriangularFEMForceField name="fem" youngModulus="1000" poissonRatio="0.3"/>
  )" + bending + R"(
  <FixedProjectiveConstraint indices=")" +
                                    ends.str() +
                                    R"("/>
  <ConstantForceField indices=")" + indices.str() +
                                    "\" forces=\"" + forces.str() +
                                    R"("/>
</Node>)");
    sim->step();
    const auto& x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
    double sag = 0;
    for (int j = 0; j <= ribbon.ny; ++j)
        sag -= x[ribbon.node(cells / 2, j)].z() / (ribbon.ny + 1);
    return {sag, sim->statistics().newtonIterations};
}

TEST(ClothDrape, RibbonWithoutSpringsConvergesToTheElasticCatenary) {
    const double closedForm = elasticCatenarySag();
    double previous = 0;
    for (const int cells : {20, 40, 80}) {
        const Drape d = drape(cells, "");
        const double error = std::abs(d.sag - closedForm) / closedForm;
        std::printf("ribbon, %d cells along: sag %.9f m (elastic catenary %.9f), error %.2e, %ld Newton iterations\n",
                    cells, d.sag, closedForm, error, d.newtonIterations);
        if (cells == 80) {
            EXPECT_LT(error, 2e-4);
        }
        if (previous > 0) {
            EXPECT_LT(error, previous / 3); // second order in the cell size
        }
        previous = error;
    }
}

TEST(ClothDrape, BendingSpringsDepartFromTheCatenaryInProportionToTheirStiffness) {
    const double closedForm = elasticCatenarySag();
    const double without = drape(40, "").sag;
    double previousDeparture = 0;
    for (const double k : {0.1, 1.0, 10.0}) {
        std::ostringstream tag;
        tag << R"(<TriangularBendingSprings name="bend" damping="0" stiffness=")" << k << R"("/>)";
        const Drape d = drape(40, tag.str());
        const double departure = (without - d.sag) / without;
        std::printf("ribbon, 40 cells, bending springs k = %.1f N/m: sag %.9f m (without %.9f, elastic catenary "
                    "%.9f), departure %.3e, %ld Newton iterations\n",
                    k, d.sag, without, closedForm, departure, d.newtonIterations);
        EXPECT_GT(departure, 0.0); // the springs stiffen the ribbon
        if (previousDeparture > 0) {
            EXPECT_NEAR(departure / previousDeparture, 10.0, 1.0); // linear in k while small
        }
        previousDeparture = departure;
    }
}

} // namespace
} // namespace flexgraph
