#include "components/beam/BeamElement.h"

#include <cmath>
#include <numbers>

#include "framework/core/Error.h"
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

/// Geometry of an element at a configuration: triads, chord and strains.
struct Kinematics {
    Mat3 a, b; ///< triad axes as columns
    Vec3 n;    ///< unit chord
    double length = 0;
    double strain[6];
    bool valid = false;
};

Kinematics kinematics(const Element& e, const Rigid3& xa, const Rigid3& xb) {
    Kinematics k;
    k.a = xa.orientation.toRotationMatrix() * e.offsetA;
    k.b = xb.orientation.toRotationMatrix() * e.offsetB;
    const Vec3 d = xb.center - xa.center;
    k.length = d.norm();
    k.n = k.length > 0 ? Vec3(d / k.length) : Vec3(k.a.col(0));
    k.strain[0] = k.length - e.restLength;
    k.strain[1] = 0.5 * (k.a.col(2).dot(k.b.col(1)) - k.a.col(1).dot(k.b.col(2)));
    k.strain[2] = k.n.dot(k.a.col(1));
    k.strain[3] = k.n.dot(k.a.col(2));
    k.strain[4] = k.n.dot(k.b.col(1));
    k.strain[5] = k.n.dot(k.b.col(2));
    k.valid = k.length > 0 && k.n.dot(k.a.col(0)) > 0 && k.n.dot(k.b.col(0)) > 0 &&
              k.a.col(1).dot(k.b.col(1)) + k.a.col(2).dot(k.b.col(2)) > 0;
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

/// Rows of ds/d(dx_a, dphi_a, dx_b, dphi_b).
using Jacobian = Eigen::Matrix<double, 6, 12>;

Jacobian strainJacobian(const Kinematics& k) {
    Jacobian j = Jacobian::Zero();
    j.block<1, 3>(0, 0) = -k.n.transpose();
    j.block<1, 3>(0, 6) = k.n.transpose();
    const Vec3 twist = 0.5 * (k.a.col(2).cross(k.b.col(1)) - k.a.col(1).cross(k.b.col(2)));
    j.block<1, 3>(1, 3) = twist.transpose();
    j.block<1, 3>(1, 9) = -twist.transpose();
    for (int r = 2; r < 6; ++r) {
        const bool atA = r < 4;
        const Vec3 w = atA ? k.a.col(r - 1) : k.b.col(r - 3);
        const Vec3 p = (w - k.n.dot(w) * k.n) / k.length; // d(n . w)/dd
        j.block<1, 3>(r, 0) = -p.transpose();
        j.block<1, 3>(r, 6) = p.transpose();
        j.block<1, 3>(r, atA ? 3 : 9) = w.cross(k.n).transpose();
    }
    return j;
}

/// Hessian of u . v along left rotations of the triad u turns with (and v with its own):
/// sym(u v^T) - (u . v) I on either diagonal block.
Mat3 dotRotationHessian(const Vec3& u, const Vec3& v) {
    return 0.5 * (u * v.transpose() + v * u.transpose()) - u.dot(v) * Mat3::Identity();
}

/// Adds sum_i sigma_i d2 s_i to h: the stress-dependent (geometric) part of the Hessian.
void addGeometricHessian(const Kinematics& k, const double* sigma, Mat12& h) {
    const Vec3 &n = k.n, a2 = k.a.col(1), a3 = k.a.col(2), b2 = k.b.col(1), b3 = k.b.col(2);
    const double l = k.length;
    const Mat3 p = Mat3::Identity() - n * n.transpose();
    const Mat3 eye = Mat3::Identity();

    // Twist: 1/2 (a3 . b2 - a2 . b3).
    const Mat3 twistDiagonal = 0.5 * sigma[1] * (dotRotationHessian(a3, b2) - dotRotationHessian(a2, b3));
    const Mat3 twistCross =
        0.5 * sigma[1] * ((a3.dot(b2) * eye - b2 * a3.transpose()) - (a2.dot(b3) * eye - b3 * a2.transpose()));
    Mat3 chord = sigma[0] * p / l; // d2 l / dd2
    Mat3 rotA = twistDiagonal, rotB = twistDiagonal, mixA = Mat3::Zero(), mixB = Mat3::Zero();
    const Vec3 axes[4] = {a2, a3, b2, b3};
    for (int i = 0; i < 4; ++i) {
        const Vec3& w = axes[i];
        const double s = sigma[2 + i];
        const Vec3 pw = p * w / l;
        chord -= s * ((n * pw.transpose() + pw * n.transpose()) / l + n.dot(w) * p / (l * l));
        Mat3& rot = i < 2 ? rotA : rotB;
        Mat3& mix = i < 2 ? mixA : mixB;
        rot += s * dotRotationHessian(w, n);
        mix += s * rotation::skew(w) * p / l; // rows: rotation, columns: chord
    }
    h.block<3, 3>(0, 0) += chord;
    h.block<3, 3>(6, 6) += chord;
    h.block<3, 3>(0, 6) -= chord;
    h.block<3, 3>(6, 0) -= chord;
    h.block<3, 3>(3, 3) += rotA;
    h.block<3, 3>(9, 9) += rotB;
    h.block<3, 3>(3, 9) += twistCross;
    h.block<3, 3>(9, 3) += twistCross.transpose();
    h.block<3, 3>(3, 6) += mixA;
    h.block<3, 3>(3, 0) -= mixA;
    h.block<3, 3>(6, 3) += mixA.transpose();
    h.block<3, 3>(0, 3) -= mixA.transpose();
    h.block<3, 3>(9, 6) += mixB;
    h.block<3, 3>(9, 0) -= mixB;
    h.block<3, 3>(6, 9) += mixB.transpose();
    h.block<3, 3>(0, 9) -= mixB.transpose();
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

double evaluate(const Element& e, const Rigid3& xa, const Rigid3& xb, Vec12& gradient, Mat12* hessian) {
    const Kinematics k = kinematics(e, xa, xb);
    double sigma[6];
    stresses(e, k.strain, sigma);
    const Jacobian j = strainJacobian(k);
    gradient.noalias() = j.transpose() * Eigen::Map<const Eigen::Matrix<double, 6, 1>>(sigma);
    if (hessian != nullptr) {
        const Jacobian cj = constitutive(e) * j;
        hessian->noalias() = j.transpose() * cj;
        addGeometricHessian(k, sigma, *hessian);
    }
    double energy = 0;
    for (int i = 0; i < 6; ++i)
        energy += 0.5 * sigma[i] * k.strain[i];
    return k.valid ? energy : ForceField::invalidEnergy;
}

} // namespace flexgraph::beam
