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

/// The strain gradients, in the three parts each row has: a chord part u (the
/// row reads -u on dx_a and +u on dx_b, since only d = x_b - x_a enters) and
/// rotation parts on dphi_a and dphi_b. Columns are the six strains.
struct StrainGradients {
    Eigen::Matrix<double, 3, 6> chord, rotA, rotB;
};

StrainGradients strainGradients(const Kinematics& k) {
    StrainGradients j;
    j.chord.setZero();
    j.rotA.setZero();
    j.rotB.setZero();
    j.chord.col(0) = k.n;
    const Vec3 twist = 0.5 * (k.a.col(2).cross(k.b.col(1)) - k.a.col(1).cross(k.b.col(2)));
    j.rotA.col(1) = twist;
    j.rotB.col(1) = -twist;
    for (int r = 2; r < 6; ++r) {
        const bool atA = r < 4;
        const Vec3 w = atA ? k.a.col(r - 1) : k.b.col(r - 3);
        j.chord.col(r) = (w - k.n.dot(w) * k.n) / k.length; // d(n . w)/dd
        (atA ? j.rotA : j.rotB).col(r) = w.cross(k.n);
    }
    return j;
}

/// Hessian of u . v along left rotations of the triad u turns with (and v with its own):
/// sym(u v^T) - (u . v) I on either diagonal block.
Mat3 dotRotationHessian(const Vec3& u, const Vec3& v) {
    return 0.5 * (u * v.transpose() + v * u.transpose()) - u.dot(v) * Mat3::Identity();
}

/// Adds sum_i sigma_i d2 s_i to h: the stress-dependent (geometric) part of the Hessian.
void addGeometricHessian(const Kinematics& k, const double* sigma, Hessian& h) {
    const Vec3 &n = k.n, a2 = k.a.col(1), a3 = k.a.col(2), b2 = k.b.col(1), b3 = k.b.col(2);
    const double l = k.length;
    const Mat3 p = Mat3::Identity() - n * n.transpose();
    const Mat3 eye = Mat3::Identity();

    // Twist: 1/2 (a3 . b2 - a2 . b3).
    const Mat3 twistDiagonal = 0.5 * sigma[1] * (dotRotationHessian(a3, b2) - dotRotationHessian(a2, b3));
    h.aa += twistDiagonal;
    h.bb += twistDiagonal;
    h.ab += 0.5 * sigma[1] * ((a3.dot(b2) * eye - b2 * a3.transpose()) - (a2.dot(b3) * eye - b3 * a2.transpose()));
    h.xx += sigma[0] * p / l; // d2 l / dd2
    const Vec3 axes[4] = {a2, a3, b2, b3};
    for (int i = 0; i < 4; ++i) {
        const Vec3& w = axes[i];
        const double s = sigma[2 + i];
        const Vec3 pw = p * w / l;
        h.xx -= s * ((n * pw.transpose() + pw * n.transpose()) / l + n.dot(w) * p / (l * l));
        (i < 2 ? h.aa : h.bb) += s * dotRotationHessian(w, n);
        (i < 2 ? h.ax : h.bx) += s * rotation::skew(w) * p / l; // rows: rotation, columns: chord
    }
}

/// C g for the six columns of g: the constitutive matrix applied to gradients.
Eigen::Matrix<double, 3, 6> constitutive(const Element& e, const Eigen::Matrix<double, 3, 6>& g) {
    Eigen::Matrix<double, 3, 6> c;
    c.col(0) = e.axial * g.col(0);
    c.col(1) = e.torsion * g.col(1);
    c.col(2) = e.bendDiagonal * g.col(2) + e.bendCross * g.col(4);
    c.col(3) = e.bendDiagonal * g.col(3) + e.bendCross * g.col(5);
    c.col(4) = e.bendDiagonal * g.col(4) + e.bendCross * g.col(2);
    c.col(5) = e.bendDiagonal * g.col(5) + e.bendCross * g.col(3);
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

double evaluate(const Element& e, const Rigid3& xa, const Rigid3& xb, Vec12& gradient, Hessian* hessian) {
    const Kinematics k = kinematics(e, xa, xb);
    double sigma[6];
    stresses(e, k.strain, sigma);
    const StrainGradients j = strainGradients(k);
    const Eigen::Map<const Eigen::Matrix<double, 6, 1>> stress(sigma);
    const Vec3 chordForce = j.chord * stress;
    gradient << -chordForce, j.rotA * stress, chordForce, j.rotB * stress;
    if (hessian != nullptr) {
        // Material part J^T C J, block by block (J is sparse: see StrainGradients).
        const Eigen::Matrix<double, 3, 6> cChord = constitutive(e, j.chord), cRotA = constitutive(e, j.rotA),
                                          cRotB = constitutive(e, j.rotB);
        hessian->xx.noalias() = cChord * j.chord.transpose();
        hessian->ax.noalias() = cRotA * j.chord.transpose();
        hessian->bx.noalias() = cRotB * j.chord.transpose();
        hessian->aa.noalias() = cRotA * j.rotA.transpose();
        hessian->bb.noalias() = cRotB * j.rotB.transpose();
        hessian->ab.noalias() = cRotA * j.rotB.transpose();
        addGeometricHessian(k, sigma, *hessian);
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
