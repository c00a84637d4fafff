// BeamFEMForceField solved by the StaticSolver from rest, against references:
//  * a cantilever under a small end load: PL^3/(3EI) (+ PL/(kappa G A) with shear);
//  * the same cantilever under large end loads PL^2/EI = 1, 2, 5, 10: the
//    inextensible elastica, computed here by shooting on theta'' = -alpha cos(theta)
//    (independent of the beam code) and cross-checked against the values
//    tabulated by Bisshopp & Drucker (1945) / Mattiasson (1981);
//  * the paper's ring (R = 26.05 mm, 40 frames) pinched by two opposite forces:
//    (pi/4 - 2/pi) P R^3 / (E I), plus (pi/4) P R (1/(E A) + 1/(kappa G A)).
// Each case prints its value, reference and Newton iteration count.

#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "components/beam/BeamFEMForceField.h"
#include "components/state/MechanicalObject.h"

#include "support/BeamScenes.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double pi = std::numbers::pi;

struct Cantilever {
    int elements = 40;
    double length = 1, radius = 0.01, youngModulus = 0, poisson = 0.3;
    bool shear = false;
    double inertia() const { return pi * std::pow(radius, 4) / 4; }
};

/// The beam along x, clamped at frame 0, loaded at its tip by `load` along -y.
std::string cantileverScene(const Cantilever& c, double load) {
    std::vector<Rigid3> frames(c.elements + 1);
    std::string lines;
    for (int i = 0; i <= c.elements; ++i) {
        frames[i].center = Vec3(c.length * i / c.elements, 0, 0);
        if (i < c.elements)
            lines += std::to_string(i) + " " + std::to_string(i + 1) + "  ";
    }
    char attributes[256];
    std::snprintf(attributes, sizeof attributes,
                  R"(youngModulus="%.17g" poissonRatio="%.17g" radius="%.17g" shearDeformation="%s")", c.youngModulus,
                  c.poisson, c.radius, c.shear ? "true" : "false");
    char force[128];
    std::snprintf(force, sizeof force, "0 %.17g 0 0 0 0", -load);
    return std::string(R"(<Node name="root" gravity="0 0 0">
  <NewtonRaphsonSolver name="newton" absoluteResidualStoppingThreshold="1e-12" maxNbIterationsNewton="2000"/>
  <StaticSolver newtonSolver="@newton"/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames" position=")") +
           test::framesText(frames) + R"("/>
  <MeshTopology lines=")" +
           lines + R"("/>
  <BeamFEMForceField name="beam" )" +
           attributes + R"(/>
  <FixedProjectiveConstraint indices="0"/>
  <ConstantForceField indices=")" +
           std::to_string(c.elements) + R"(" forces=")" + force + R"("/>
</Node>)";
}

struct Solved {
    Vec3 tipDisplacement;
    long newtonIterations, loadIncrements;
};

Solved solveCantilever(const Cantilever& c, double load) {
    auto sim = test::makeSimulation(cantileverScene(c, load));
    sim->step();
    const auto& x = test::componentAt<MechanicalObjectRigid3>(*sim, "/frames").d_position.value();
    return {x.back().center - Vec3(c.length, 0, 0), sim->statistics().newtonIterations,
            sim->statistics().loadIncrements};
}

TEST(BeamStatics, CantileverSmallLoadEulerBernoulli) {
    Cantilever c;
    c.elements = 10;
    c.youngModulus = 2e11;
    const double ei = c.youngModulus * c.inertia(), load = 1e-5 * ei / (c.length * c.length);
    const Solved s = solveCantilever(c, load);
    const double reference = load * std::pow(c.length, 3) / (3 * ei);
    std::printf("[ gold ] cantilever EB small load: tip deflection %.10g m, PL^3/(3EI) %.10g m, %ld Newton "
                "iterations\n",
                -s.tipDisplacement.y(), reference, s.newtonIterations);
    EXPECT_NEAR(-s.tipDisplacement.y(), reference, 1e-3 * reference);
}

TEST(BeamStatics, CantileverSmallLoadTimoshenko) {
    // A stubby beam (L / r = 5), where shear adds about 9% to the deflection.
    Cantilever c;
    c.elements = 10;
    c.radius = 0.2;
    c.youngModulus = 1e7;
    c.shear = true;
    const double ei = c.youngModulus * c.inertia(), load = 1e-5 * ei / (c.length * c.length);
    const double nu = c.poisson, kappa = 6 * (1 + nu) / (7 + 6 * nu), g = c.youngModulus / (2 * (1 + nu));
    const double area = pi * c.radius * c.radius;
    const double bending = load * std::pow(c.length, 3) / (3 * ei), shear = load * c.length / (kappa * g * area);
    const Solved s = solveCantilever(c, load);
    std::printf("[ gold ] cantilever Timoshenko small load: tip deflection %.10g m, PL^3/(3EI) + PL/(kGA) %.10g m "
                "(shear part %.4g), %ld Newton iterations\n",
                -s.tipDisplacement.y(), bending + shear, shear, s.newtonIterations);
    EXPECT_NEAR(-s.tipDisplacement.y(), bending + shear, 1e-2 * (bending + shear));
    EXPECT_GT(shear, 0.05 * bending);
    c.shear = false; // Euler-Bernoulli misses the shear part
    EXPECT_NEAR(-solveCantilever(c, load).tipDisplacement.y(), bending, 1e-3 * bending);
}

/// Tip of the inextensible elastica under a dead end load alpha = PL^2/EI
/// (L = 1): theta'' = -alpha cos(theta), theta(0) = 0, theta'(1) = 0, found by
/// bisection on theta'(0) with RK4. Returns (1 - x_tip, y_tip).
std::pair<double, double> elastica(double alpha) {
    const auto shoot = [alpha](double curvature, double* x, double* y) {
        const int n = 4000;
        const double h = 1.0 / n;
        Eigen::Vector4d s(0, curvature, 0, 0); // theta, theta', x, y
        const auto rate = [alpha](const Eigen::Vector4d& v) {
            return Eigen::Vector4d(v[1], -alpha * std::cos(v[0]), std::cos(v[0]), std::sin(v[0]));
        };
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector4d k1 = rate(s), k2 = rate(s + 0.5 * h * k1), k3 = rate(s + 0.5 * h * k2),
                                  k4 = rate(s + h * k3);
            s += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        }
        *x = s[2];
        *y = s[3];
        return s[1];
    };
    double lo = 0, hi = alpha, x = 0, y = 0;
    for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (shoot(mid, &x, &y) > 0 ? hi : lo) = mid;
    }
    shoot(0.5 * (lo + hi), &x, &y);
    return {1 - x, y};
}

TEST(BeamStatics, ElasticaReferenceMatchesPublishedTable) {
    // (alpha, (L - x)/L, y/L) as tabulated (Mattiasson 1981, after Bisshopp & Drucker 1945).
    const double table[][3] = {
        {1, 0.05643, 0.30172}, {2, 0.16064, 0.49346}, {5, 0.38763, 0.71379}, {10, 0.55500, 0.81061}};
    for (const auto& row : table) {
        const auto [u, v] = elastica(row[0]);
        EXPECT_NEAR(u, row[1], 1e-4) << "alpha " << row[0];
        EXPECT_NEAR(v, row[2], 1e-4) << "alpha " << row[0];
    }
}

TEST(BeamStatics, CantileverLargeLoadsMatchElastica) {
    Cantilever c;                       // slender (L / r = 100): close to the inextensible elastica
    c.youngModulus = 1.0 / c.inertia(); // EI = 1 N m^2
    for (const bool shear : {false, true}) {
        c.shear = shear;
        for (const double alpha : {1.0, 2.0, 5.0, 10.0}) {
            const Solved s = solveCantilever(c, alpha);
            const auto [u, v] = elastica(alpha);
            std::printf("[ gold ] elastica %s PL^2/EI = %g: tip (L-x)/L %.6f (ref %.6f), y/L %.6f (ref %.6f), %ld "
                        "Newton iterations, %ld load increments\n",
                        shear ? "Timoshenko" : "Euler-Bernoulli", alpha, -s.tipDisplacement.x(), u,
                        -s.tipDisplacement.y(), v, s.newtonIterations, s.loadIncrements);
            // The brief asks for 1%; 40 elements give about 0.05%, so 0.2% catches regressions.
            EXPECT_NEAR(-s.tipDisplacement.y(), v, 2e-3 * v) << "alpha " << alpha;
            EXPECT_NEAR(-s.tipDisplacement.x(), u, 2e-3 * u) << "alpha " << alpha;
        }
    }
}

// Pure bending with large rotations: a cantilever whose tip is turned by an
// angle theta (a stiff rotational spring towards a turned target frame, free
// in translation) carries a uniform moment and bends into a circular arc of
// curvature k = theta / L, its tip at (sin(kL)/k, (1 - cos(kL))/k).
TEST(BeamStatics, TurnedTipBendsCantileverIntoCircularArc) {
    Cantilever c;
    c.youngModulus = 1.0 / c.inertia(); // EI = 1 N m^2, L = 1 m
    for (const double target : {0.5 * pi, 0.9 * pi}) {
        std::string xml = cantileverScene(c, 0.0);
        const std::string root = R"(<Node name="root" gravity="0 0 0">)";
        const Quat turned(Eigen::AngleAxisd(target, Vec3::UnitZ()));
        Rigid3 goal;
        goal.center = Vec3(1, 0, 0);
        goal.orientation = turned;
        xml.replace(0, root.size(),
                    root + R"(<Node name="target"><MechanicalObject template="Rigid3d" name="frame" position=")" +
                        test::framesText({goal}) + R"("/></Node><Node name="beam">)");
        xml.replace(xml.rfind("</Node>"), 7,
                    R"(<RestShapeSpringsForceField points="40" stiffness="0" angularStiffness="1e4"
                         external_rest_shape="@/target/frame" external_points="0"/></Node></Node>)");
        auto sim = test::makeSimulation(xml);
        sim->step();
        const Rigid3 tip = test::componentAt<MechanicalObjectRigid3>(*sim, "/beam/frames").d_position.value().back();
        const Eigen::AngleAxisd rotation(tip.orientation);
        const double k = rotation.angle() * rotation.axis().z(); // curvature, L = 1
        const Vec3 expected(std::sin(k) / k, (1 - std::cos(k)) / k, 0);
        std::printf("[ gold ] tip turned %.6f rad: tip (%.6f, %.6f), circular arc (%.6f, %.6f), %ld Newton "
                    "iterations, %ld load increments\n",
                    k, tip.center.x(), tip.center.y(), expected.x(), expected.y(), sim->statistics().newtonIterations,
                    sim->statistics().loadIncrements);
        EXPECT_NEAR(k, target, 1e-3 * target);
        EXPECT_LT((tip.center - expected).norm(), 2e-3);
    }
}

// Torsion and bending together on a curved beam: a quarter-circle arc
// (radius R, clamped at one end) loaded at its tip normal to its plane bends
// by P R sin(phi) and twists by P R (1 - cos(phi)), so (Castigliano)
//   delta = P R^3 (pi / (4 E I) + (3 pi / 4 - 2) / (G J)) + P (pi R / 2) / (kappa G A).
TEST(BeamStatics, QuarterArcUnderOutOfPlaneTipLoad) {
    const double radius = 0.5, r = 0.01, e = 1e8, nu = 0.3;
    for (const bool shear : {false, true}) {
        const double inertia = pi * std::pow(r, 4) / 4, area = pi * r * r, g = e / (2 * (1 + nu));
        const double kappa = 6 * (1 + nu) / (7 + 6 * nu);
        const double flexibility =
            std::pow(radius, 3) * (pi / (4 * e * inertia) + (0.75 * pi - 2) / (g * 2 * inertia)) +
            (shear ? pi * radius / 2 / (kappa * g * area) : 0.0);
        const double load = 1e-5 * radius / flexibility;
        char scene[2048];
        std::snprintf(scene, sizeof scene, R"(<Node name="root" gravity="0 0 0">
  <NewtonRaphsonSolver name="newton" absoluteResidualStoppingThreshold="1e-14"/>
  <StaticSolver newtonSolver="@newton"/> <SparseLDLSolver/>
  <RingGenerator name="arc" radius="%.17g" nbNodes="41" arcAngle="90" axis="0 0 1" startDirection="1 0 0"/>
  <MechanicalObject template="Rigid3d" name="frames" position="@arc.position"/>
  <MeshTopology lines="@arc.lines"/>
  <BeamFEMForceField youngModulus="%.17g" poissonRatio="%.17g" radius="%.17g" shearDeformation="%s"/>
  <FixedProjectiveConstraint indices="40"/>
  <ConstantForceField indices="0" forces="0 0 %.17g 0 0 0"/>
</Node>)",
                      radius, e, nu, r, shear ? "true" : "false", load);
        auto sim = test::makeSimulation(scene);
        sim->step();
        const double tip = test::componentAt<MechanicalObjectRigid3>(*sim, "/frames").d_position.value()[0].center.z();
        std::printf("[ gold ] quarter arc out of plane %s: tip %.8g m, Castigliano %.8g m, %ld Newton iterations\n",
                    shear ? "Timoshenko" : "Euler-Bernoulli", tip, load * flexibility,
                    sim->statistics().newtonIterations);
        EXPECT_NEAR(tip, load * flexibility, 1e-2 * load * flexibility);
    }
}

/// The paper's ring: centre-line radius 26.05 mm, section diameter 3.1 mm,
/// E = 4.1 MPa, 40 frames; frame 0 clamped, frame 20 pushed towards it.
struct PinchedRing {
    double radius = 26.05e-3, section = 1.55e-3, youngModulus = 4.1e6, poisson = 0.49;
    bool shear = false;
};

double pinchedRingShortening(const PinchedRing& r, double load, long* iterations) {
    char scene[2048];
    std::snprintf(scene, sizeof scene, R"(<Node name="root" gravity="0 0 0">
  <NewtonRaphsonSolver name="newton" absoluteResidualStoppingThreshold="1e-16"
                       relativeInitialStoppingThreshold="1e-12"/>
  <StaticSolver newtonSolver="@newton"/> <SparseLDLSolver/>
  <RingGenerator name="ring" radius="%.17g" nbNodes="40" axis="0 0 1" startDirection="1 0 0"/>
  <MechanicalObject template="Rigid3d" name="frames" position="@ring.position"/>
  <MeshTopology lines="@ring.lines"/>
  <BeamFEMForceField youngModulus="%.17g" poissonRatio="%.17g" radius="%.17g" shearDeformation="%s"/>
  <FixedProjectiveConstraint indices="0"/>
  <ConstantForceField indices="20" forces="%.17g 0 0 0 0 0"/>
</Node>)",
                  r.radius, r.youngModulus, r.poisson, r.section, r.shear ? "true" : "false", load);
    auto sim = test::makeSimulation(scene);
    sim->step();
    *iterations = sim->statistics().newtonIterations;
    const auto& x = test::componentAt<MechanicalObjectRigid3>(*sim, "/frames").d_position.value();
    return x[20].center.x() + r.radius; // frame 20 starts at (-R, 0, 0)
}

TEST(BeamStatics, PinchedRingMatchesCurvedBeamTheory) {
    for (const bool shear : {false, true}) {
        PinchedRing r;
        r.shear = shear;
        const double inertia = pi * std::pow(r.section, 4) / 4, area = pi * r.section * r.section;
        const double ei = r.youngModulus * inertia, g = r.youngModulus / (2 * (1 + r.poisson));
        const double kappa = 6 * (1 + r.poisson) / (7 + 6 * r.poisson);
        const double thin = (pi / 4 - 2 / pi) * std::pow(r.radius, 3) / ei; // per newton
        const double axial = pi / 4 * r.radius / (r.youngModulus * area);
        const double shearPart = shear ? pi / 4 * r.radius / (kappa * g * area) : 0.0;
        const double load = 1e-4 * r.radius / thin; // shortens the diameter by about 1e-4 R
        long iterations = 0;
        const double shortening = pinchedRingShortening(r, load, &iterations);
        const double reference = load * (thin + axial + shearPart);
        std::printf("[ gold ] pinched ring %s: shortening %.8g m, (pi/4-2/pi)PR^3/EI %.8g m, with axial%s terms "
                    "%.8g m, %ld Newton iterations\n",
                    shear ? "Timoshenko" : "Euler-Bernoulli", shortening, load * thin, shear ? " and shear" : "",
                    reference, iterations);
        EXPECT_NEAR(shortening, reference, 1e-2 * reference);
        if (!shear) {
            EXPECT_NEAR(shortening, load * thin, 2e-2 * load * thin);
        }
    }
}

} // namespace
} // namespace flexgraph
