#include "components/beam/BeamElement.h"

#include <cmath>
#include <numbers>

#include "framework/core/Error.h"
#include "framework/core/ValueTraits.h"
#include "framework/math/Rotation.h"
#include "framework/mechanics/ForceField.h"

namespace flexgraph::beam {

double Section::area() const {
    return std::numbers::pi * (radius * radius - radiusInner * radiusInner);
}

double Section::secondMoment() const {
    const double r2 = radius * radius, i2 = radiusInner * radiusInner;
    return std::numbers::pi * (r2 * r2 - i2 * i2) / 4;
}

double Section::polarMoment() const {
    return 2 * secondMoment();
}

double Section::shearModulus() const {
    return youngModulus / (2 * (1 + poissonRatio));
}

double Section::shearCoefficient() const {
    const double m = radiusInner / radius, m2 = m * m, nu = poissonRatio;
    const double q = (1 + m2) * (1 + m2);
    return 6 * (1 + nu) * q / ((7 + 6 * nu) * q + (20 + 12 * nu) * m2);
}

namespace {

/// The element's rest frame: first axis along the chord; the other two are
/// arbitrary (the section is round, so the energy does not depend on them)
/// and chosen from the world axis least aligned with the chord.
Mat3 restFrame(const Vec3& chord) {
    const Vec3 e1 = chord.normalized();
    Eigen::Index least = 0;
    e1.cwiseAbs().minCoeff(&least);
    Vec3 helper = Vec3::Zero();
    helper[least] = 1;
    const Vec3 e2 = (helper - helper.dot(e1) * e1).normalized();
    Mat3 frame;
    frame << e1, e2, e1.cross(e2);
    return frame;
}

/// Gradients of K scalars along (dx_a, dphi_a, dx_b, dphi_b), column k for
/// scalar k: only d = x_b - x_a enters, so the gradient reads -chord on dx_a,
/// rotA on dphi_a, +chord on dx_b and rotB on dphi_b.
template <int K>
struct Gradients {
    Eigen::Matrix<double, 3, K> chord, rotA, rotB;
    void setZero() {
        chord.setZero();
        rotA.setZero();
        rotB.setZero();
    }
};

/// h += G W G^T for gradients G and a symmetric K x K weight W.
template <int K>
void addGram(Hessian& h, const Gradients<K>& g, const Eigen::Matrix<double, K, K>& w) {
    const Eigen::Matrix<double, 3, K> chord = g.chord * w, rotA = g.rotA * w, rotB = g.rotB * w;
    h.xx.noalias() += chord * g.chord.transpose();
    h.ax.noalias() += rotA * g.chord.transpose();
    h.bx.noalias() += rotB * g.chord.transpose();
    h.aa.noalias() += rotA * g.rotA.transpose();
    h.bb.noalias() += rotB * g.rotB.transpose();
    h.ab.noalias() += rotA * g.rotB.transpose();
}

/// The primitive scalars the strains are made of:
///   0 l = |d|;  1-3 c_k = n . a_k;  4-6 e_k = n . b_k;
///   7 u = a3 . b2 - a2 . b3;  8 t = sum_k a_k . b_k = tr(Lambda_a^T Lambda_b).
constexpr int primitiveCount = 9;
using Primitives = Eigen::Matrix<double, primitiveCount, 1>;

/// Geometry of an element at a configuration: triads, chord, primitives, strains.
struct Kinematics {
    Mat3 a, b; ///< triad axes as columns
    Vec3 n;    ///< unit chord
    double length = 0;
    Primitives p;
    double strain[6];
    bool valid = false;
};

/// s0 = l - L0, s1 = 2 u / (1 + t), s2,3 = 2 c2,3 / (1 + c1), s4,5 = 2 e2,3 / (1 + e1).
Kinematics kinematics(const Element& e, const Rigid3& xa, const Rigid3& xb) {
    Kinematics k;
    k.a = xa.orientation.toRotationMatrix() * e.offsetA;
    k.b = xb.orientation.toRotationMatrix() * e.offsetB;
    const Vec3 d = xb.center - xa.center;
    k.length = d.norm();
    k.n = k.length > 0 ? Vec3(d / k.length) : Vec3(k.a.col(0));
    k.p[0] = k.length;
    for (int i = 0; i < 3; ++i) {
        k.p[1 + i] = k.n.dot(k.a.col(i));
        k.p[4 + i] = k.n.dot(k.b.col(i));
    }
    k.p[7] = k.a.col(2).dot(k.b.col(1)) - k.a.col(1).dot(k.b.col(2));
    k.p[8] = (k.a.transpose() * k.b).trace();
    k.valid = k.length > 0 && 1 + k.p[1] > 0 && 1 + k.p[4] > 0 && 1 + k.p[8] > 0;
    k.strain[0] = k.length - e.restLength;
    k.strain[1] = 2 * k.p[7] / (1 + k.p[8]);
    k.strain[2] = 2 * k.p[2] / (1 + k.p[1]);
    k.strain[3] = 2 * k.p[3] / (1 + k.p[1]);
    k.strain[4] = 2 * k.p[5] / (1 + k.p[4]);
    k.strain[5] = 2 * k.p[6] / (1 + k.p[4]);
    return k;
}

/// sigma = C s, the generalised stresses conjugate to the strains.
void stresses(const Element& e, const double* s, double* sigma) {
    sigma[0] = e.axial * s[0];
    sigma[1] = e.torsion * s[1];
    sigma[2] = e.bendDiagonal * s[2] + e.bendCross * s[4];
    sigma[3] = e.bendDiagonal * s[3] + e.bendCross * s[5];
    sigma[4] = e.bendDiagonal * s[4] + e.bendCross * s[2];
    sigma[5] = e.bendDiagonal * s[5] + e.bendCross * s[3];
}

Gradients<primitiveCount> primitiveGradients(const Kinematics& k) {
    Gradients<primitiveCount> g;
    g.setZero();
    g.chord.col(0) = k.n;
    for (int i = 0; i < 3; ++i) {
        const Vec3 a = k.a.col(i), b = k.b.col(i);
        g.chord.col(1 + i) = (a - k.n.dot(a) * k.n) / k.length; // d(n . a)/dd
        g.rotA.col(1 + i) = a.cross(k.n);
        g.chord.col(4 + i) = (b - k.n.dot(b) * k.n) / k.length;
        g.rotB.col(4 + i) = b.cross(k.n);
        g.rotA.col(8) += a.cross(b); // d(a . b) = (a x b) . dphi_a + (b x a) . dphi_b
    }
    g.rotA.col(7) = k.a.col(2).cross(k.b.col(1)) - k.a.col(1).cross(k.b.col(2));
    g.rotB.col(7) = -g.rotA.col(7);
    g.rotB.col(8) = -g.rotA.col(8);
    return g;
}

/// ds/dp: the strains' derivatives with respect to the primitives.
Eigen::Matrix<double, 6, primitiveCount> strainJacobian(const Kinematics& k) {
    Eigen::Matrix<double, 6, primitiveCount> f = Eigen::Matrix<double, 6, primitiveCount>::Zero();
    const Primitives& p = k.p;
    f(0, 0) = 1;
    const double twist = 1 + p[8], endA = 1 + p[1], endB = 1 + p[4];
    f(1, 7) = 2 / twist;
    f(1, 8) = -2 * p[7] / (twist * twist);
    for (int i = 0; i < 2; ++i) {
        f(2 + i, 2 + i) = 2 / endA;
        f(2 + i, 1) = -2 * p[2 + i] / (endA * endA);
        f(4 + i, 5 + i) = 2 / endB;
        f(4 + i, 4) = -2 * p[5 + i] / (endB * endB);
    }
    return f;
}

/// h += sum_i sigma_i (dp/dq)^T (d2 s_i / dp2) (dp/dq): the curvature of the
/// strain maps 2 y / (1 + x) (d2/dx2 = 4 y / (1 + x)^3, d2/dxdy = -2 / (1 + x)^2),
/// group by group: end a (c1, c2, c3), end b (e1, e2, e3), twist (u, t).
void addStrainCurvature(const Kinematics& k, const double* sigma, const Gradients<primitiveCount>& g, Hessian& h) {
    const Primitives& p = k.p;
    const auto endWeights = [](double x, double y2, double y3, double s2, double s3) {
        const double q = 1 / (1 + x);
        Mat3 w = Mat3::Zero();
        w(0, 0) = 4 * (s2 * y2 + s3 * y3) * q * q * q;
        w(0, 1) = w(1, 0) = -2 * s2 * q * q;
        w(0, 2) = w(2, 0) = -2 * s3 * q * q;
        return w;
    };
    const Mat3 wa = endWeights(p[1], p[2], p[3], sigma[2], sigma[3]);
    const Mat3 wb = endWeights(p[4], p[5], p[6], sigma[4], sigma[5]);
    const auto chordA = g.chord.middleCols<3>(1), rotA = g.rotA.middleCols<3>(1);
    const auto chordB = g.chord.middleCols<3>(4), rotB = g.rotB.middleCols<3>(4);
    const Mat3 chordWa = chordA * wa, rotWa = rotA * wa, chordWb = chordB * wb, rotWb = rotB * wb;
    h.xx.noalias() += chordWa * chordA.transpose() + chordWb * chordB.transpose();
    h.ax.noalias() += rotWa * chordA.transpose();
    h.aa.noalias() += rotWa * rotA.transpose();
    h.bx.noalias() += rotWb * chordB.transpose();
    h.bb.noalias() += rotWb * rotB.transpose();
    // Twist: only rotations enter u and t.
    const double q = 1 / (1 + p[8]);
    Eigen::Matrix2d wt;
    wt << 0, -2 * sigma[1] * q * q, -2 * sigma[1] * q * q, 4 * sigma[1] * p[7] * q * q * q;
    const auto twistA = g.rotA.middleCols<2>(7), twistB = g.rotB.middleCols<2>(7);
    const Eigen::Matrix<double, 3, 2> twistWa = twistA * wt;
    h.aa.noalias() += twistWa * twistA.transpose();
    h.bb.noalias() += twistB * wt * twistB.transpose();
    h.ab.noalias() += twistWa * twistB.transpose();
}

/// The strains' gradients (dp/dq)(ds/dp)^T, from the sparse ds/dp.
Gradients<6> strainGradients(const Gradients<primitiveCount>& g, const Eigen::Matrix<double, 6, primitiveCount>& f) {
    Gradients<6> s;
    s.setZero();
    s.chord.col(0) = g.chord.col(0);
    s.rotA.col(1) = f(1, 7) * g.rotA.col(7) + f(1, 8) * g.rotA.col(8);
    s.rotB.col(1) = f(1, 7) * g.rotB.col(7) + f(1, 8) * g.rotB.col(8);
    for (int i = 0; i < 2; ++i) {
        s.chord.col(2 + i) = f(2 + i, 2 + i) * g.chord.col(2 + i) + f(2 + i, 1) * g.chord.col(1);
        s.rotA.col(2 + i) = f(2 + i, 2 + i) * g.rotA.col(2 + i) + f(2 + i, 1) * g.rotA.col(1);
        s.chord.col(4 + i) = f(4 + i, 5 + i) * g.chord.col(5 + i) + f(4 + i, 4) * g.chord.col(4);
        s.rotB.col(4 + i) = f(4 + i, 5 + i) * g.rotB.col(5 + i) + f(4 + i, 4) * g.rotB.col(4);
    }
    return s;
}

/// Hessian of u . v along left rotations of the triad u turns with (and v with its own):
/// sym(u v^T) - (u . v) I on either diagonal block.
Mat3 dotRotationHessian(const Vec3& u, const Vec3& v) {
    return 0.5 * (u * v.transpose() + v * u.transpose()) - u.dot(v) * Mat3::Identity();
}

/// h += sum_m tau_m d2 p_m: the primitives' own second derivatives, weighted.
void addPrimitiveHessians(const Kinematics& k, const Primitives& tau, Hessian& h) {
    const Vec3& n = k.n;
    const double l = k.length;
    const Mat3 p = Mat3::Identity() - n * n.transpose(), eye = Mat3::Identity();
    h.xx += tau[0] * p / l; // d2 l / dd2
    // The n . w terms are linear in w, so their weighted sum is that of one
    // vector per end: wa = sum_k tau_k a_k, wb = sum_k tau_k b_k.
    const Vec3 wa = k.a * tau.segment<3>(1), wb = k.b * tau.segment<3>(4), w = wa + wb;
    const Vec3 pw = p * w / l;
    h.xx -= (n * pw.transpose() + pw * n.transpose()) / l + n.dot(w) * p / (l * l);
    h.aa += dotRotationHessian(wa, n);
    h.bb += dotRotationHessian(wb, n);
    h.ax += rotation::skew(wa) * p / l; // rows: rotation, columns: chord
    h.bx += rotation::skew(wb) * p / l;
    const Vec3 a2 = k.a.col(1), a3 = k.a.col(2), b2 = k.b.col(1), b3 = k.b.col(2);
    const Mat3 twist = tau[7] * (dotRotationHessian(a3, b2) - dotRotationHessian(a2, b3));
    const Mat3 ab = k.a * k.b.transpose(); // sum_k a_k b_k^T
    const Mat3 trace = tau[8] * (0.5 * (ab + ab.transpose()) - k.p[8] * eye);
    h.aa += twist + trace;
    h.bb += twist + trace;
    h.ab += tau[7] * ((a3.dot(b2) * eye - b2 * a3.transpose()) - (a2.dot(b3) * eye - b3 * a2.transpose())) +
            tau[8] * (k.p[8] * eye - ab.transpose());
}

/// tau = (ds/dp)^T sigma, from strainJacobian's few non-zero entries.
Primitives primitiveStresses(const Kinematics& k, const double* sigma) {
    const Primitives& p = k.p;
    const double twist = 1 + p[8], endA = 1 + p[1], endB = 1 + p[4];
    Primitives tau;
    tau[0] = sigma[0];
    tau[1] = -2 * (p[2] * sigma[2] + p[3] * sigma[3]) / (endA * endA);
    tau[2] = 2 * sigma[2] / endA;
    tau[3] = 2 * sigma[3] / endA;
    tau[4] = -2 * (p[5] * sigma[4] + p[6] * sigma[5]) / (endB * endB);
    tau[5] = 2 * sigma[4] / endB;
    tau[6] = 2 * sigma[5] / endB;
    tau[7] = 2 * sigma[1] / twist;
    tau[8] = -2 * p[7] * sigma[1] / (twist * twist);
    return tau;
}

/// g = (dp/dq)^T tau without the 3 x 9 gradient blocks: the n . a_k and
/// n . b_k columns are linear in a_k, b_k, so they sum to one vector per end
/// (wa = sum_k tau_k a_k, wb = sum_k tau_k b_k), as in addPrimitiveHessians.
void primitiveForce(const Kinematics& k, const Primitives& tau, Vec12& gradient) {
    const Vec3& n = k.n;
    const Vec3 wa = k.a * tau.segment<3>(1), wb = k.b * tau.segment<3>(4), w = wa + wb;
    const Vec3 chordForce = tau[0] * n + (w - n.dot(w) * n) / k.length;
    Vec3 twist = k.a.col(2).cross(k.b.col(1)) - k.a.col(1).cross(k.b.col(2)), trace = Vec3::Zero();
    for (int i = 0; i < 3; ++i)
        trace += k.a.col(i).cross(k.b.col(i));
    const Vec3 shared = tau[7] * twist + tau[8] * trace;
    gradient << -chordForce, wa.cross(n) + shared, chordForce, wb.cross(n) - shared;
}

Eigen::Matrix<double, 6, 6> constitutive(const Element& e) {
    Eigen::Matrix<double, 6, 6> c = Eigen::Matrix<double, 6, 6>::Zero();
    c(0, 0) = e.axial;
    c(1, 1) = e.torsion;
    for (int i = 2; i < 6; ++i)
        c(i, i) = e.bendDiagonal;
    c(2, 4) = c(4, 2) = c(3, 5) = c(5, 3) = e.bendCross;
    return c;
}

} // namespace

namespace {

/// The element's stiffness coefficients are finite, and those that must be
/// positive are normal numbers: E, the section and the length may be valid
/// one by one and still overflow or underflow together.
void checkStiffness(const Element& e) {
    const struct {
        const char* what;
        double value;
        bool positive;
    } coefficients[] = {{"axial stiffness E A / L (N/m)", e.axial, true},
                        {"torsional stiffness G J / L (N m)", e.torsion, true},
                        {"bending stiffness (4 + phi) E I / (L (1 + phi)) (N m)", e.bendDiagonal, true},
                        {"bending coupling (2 - phi) E I / (L (1 + phi)) (N m)", e.bendCross, false}};
    for (const auto& c : coefficients)
        if (!std::isfinite(c.value) || (c.positive && !(std::isnormal(c.value) && c.value > 0)))
            throw ComponentError("the beam between frames " + std::to_string(e.a) + " and " + std::to_string(e.b) +
                                 " (rest length " + printValue(e.restLength) + " m) has the " + c.what + " " +
                                 printValue(c.value) +
                                 ": youngModulus, the section and the length overflow or underflow together");
}

} // namespace

Element makeElement(Index a, Index b, const Rigid3& restA, const Rigid3& restB, const Section& section) {
    Element e;
    e.a = a;
    e.b = b;
    const Vec3 chord = restB.center - restA.center;
    e.restLength = chord.norm();
    if (!(e.restLength > 0))
        throw ComponentError("frames " + std::to_string(a) + " and " + std::to_string(b) +
                             " coincide at rest: the beam between them has no length");
    const Mat3 frame = restFrame(chord);
    e.offsetA = restA.orientation.toRotationMatrix().transpose() * frame;
    e.offsetB = restB.orientation.toRotationMatrix().transpose() * frame;
    const double ei = section.youngModulus * section.secondMoment(), l = e.restLength;
    const double phi =
        section.shear ? 12 * ei / (section.shearCoefficient() * section.shearModulus() * section.area() * l * l) : 0.0;
    e.axial = section.youngModulus * section.area() / l;
    e.torsion = section.shearModulus() * section.polarMoment() / l;
    e.bendDiagonal = (4 + phi) * ei / (l * (1 + phi));
    e.bendCross = (2 - phi) * ei / (l * (1 + phi));
    checkStiffness(e);
    return e;
}

double energy(const Element& e, const Rigid3& xa, const Rigid3& xb) {
    const Kinematics k = kinematics(e, xa, xb);
    if (!k.valid)
        return ForceField::invalidEnergy;
    double sigma[6];
    stresses(e, k.strain, sigma);
    double energy = 0;
    for (int i = 0; i < 6; ++i)
        energy += 0.5 * sigma[i] * k.strain[i];
    return energy;
}

double evaluate(const Element& e, const Rigid3& xa, const Rigid3& xb, Vec12& gradient, Hessian* hessian) {
    const Kinematics k = kinematics(e, xa, xb);
    double sigma[6];
    stresses(e, k.strain, sigma);
    const Primitives tau = primitiveStresses(k, sigma);
    primitiveForce(k, tau, gradient);
    if (hessian != nullptr) {
        // J^T C J with J = (ds/dp)(dp/dq), then the curvature of s(p) and of p(q).
        const Gradients<primitiveCount> gp = primitiveGradients(k);
        const Eigen::Matrix<double, 6, primitiveCount> f = strainJacobian(k);
        *hessian = {Mat3::Zero(), Mat3::Zero(), Mat3::Zero(), Mat3::Zero(), Mat3::Zero(), Mat3::Zero()};
        addGram(*hessian, strainGradients(gp, f), constitutive(e));
        addStrainCurvature(k, sigma, gp, *hessian);
        addPrimitiveHessians(k, tau, *hessian);
    }
    double energy = 0;
    for (int i = 0; i < 6; ++i)
        energy += 0.5 * sigma[i] * k.strain[i];
    return k.valid ? energy : ForceField::invalidEnergy;
}

Mat12 Hessian::full() const {
    Mat12 h;
    const Mat3 blocks[4][4] = {{xx, -ax.transpose(), -xx, -bx.transpose()},
                               {-ax, aa, ax, ab},
                               {-xx, ax.transpose(), xx, bx.transpose()},
                               {-bx, ab.transpose(), bx, bb}};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            h.block<3, 3>(3 * r, 3 * c) = blocks[r][c];
    return h;
}

} // namespace flexgraph::beam
