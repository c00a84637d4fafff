/// HexahedronCompositeFEMMapping<Vec3d,Vec3d> (SOFA's tag): points embedded
/// in the coarse hexahedra of a HexahedronCompositeFEMForceFieldAndMass move
/// with the condensed fine field, so that a stiff inclusion drawn inside a
/// coarse cell stays rigid and a soft one deforms (SOFA's use).
///
/// Output point p lies, at rest, in hexahedron E (the one whose box holds it,
/// else the nearest: then extrapolated) and in E's sub-cell s at the
/// composite's level, at trilinear weights b_w of s's corners. With E's
/// interpolation P (HarmonicCondensation.h: the lattice nodes' displacements
/// from the corners', in E's rest frame), A = sum_w b_w P_{n_w} (3 x 24), and
/// E's corotated frame Q(x) and centroid c(x) (CorotatedHexahedron.h):
///   phi(x) = c + Q (p^ + A u),   u = Q^T (x_E - c) - p0,
/// p^ = Q0^T (p - c0) the point in E's rest frame, p0 E's centred rest
/// corners. So phi is exact under rigid motions (u = 0: the point turns and
/// moves with E's frame) and, under small motions, is the fine field at p.
/// J and the geometric stiffness g . d2phi/dx2 are exact, Q's first and second
/// derivatives included (HexahedronFrame.h); with method small, Q = I and
/// phi is linear.
///
/// As in SOFA, the output's points are located in the sparse grid's own
/// coordinates: a MechanicalObject's dx, dy, dz moves the grid's state, and
/// the mapped points with it. What differs from SOFA: SOFA averages a fine
/// node over the coarse hexahedra it touches and applies the last forces'
/// rotations; here a point follows the one hexahedron holding it.

#include <limits>

#include "components/fem/HexahedronCompositeFEMForceFieldAndMass.h"
#include "components/mapping/SofaMappingFlags.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/Mapping.h"

namespace flexgraph {

namespace {

using fem::hex::FrameMethod;
using fem::hex::HexahedronMethod;
using fem::hex::Nodes;
using Rows = Eigen::Matrix<double, 3, 24>;

/// One output point: its hexahedron, its rest position in the hexahedron's
/// rest frame, and A (3 x 24), the interpolation rows at it.
struct EmbeddedPoint {
    std::size_t element = 0;
    Vec3 local = Vec3::Zero();    ///< p^
    Rows rows = Rows::Zero();     ///< A
    Vec3 constant = Vec3::Zero(); ///< p^ - A p0
};

/// What J and the geometric stiffness of one point need at x, in the
/// notation of the top, with y_k = x_k - c, M the averaged edges
/// (HexahedronFrame.h: d_m = dQ/dM_m, dd[m + 9 n] = d2Q/dM_m dM_n) and
/// A_k the 3 x 3 block of A on corner k:
///   r = p^ - A p0 + A Q^T y,   Abar = mean of A_k,
///   B_k = (A_k - Abar) Q^T,    w_m = sum_k A_k d_m^T y_k.
/// Input DOF alpha = (corner j, component i) moves M_{i + 3 col} by W(j, col)
/// (W = edgeWeights()), so dQ/dalpha = D_alpha = sum_col W(j, col) d_{i + 3 col}.
struct Linearisation {
    fem::hex::FrameSecondDerivatives frame;
    Nodes y;
    Vec3 r;
    std::array<Mat3, 8> b;
    std::array<Vec3, 9> w;
};

class HexahedronCompositeFEMMapping final : public Mapping {
public:
    bool supports(StateKind in, StateKind out) const override {
        return in == StateKind::Vec3 && out == StateKind::Vec3;
    }
    std::string supportedTemplates() const override { return "Vec3d,Vec3d"; }
    bool constantJacobian() const override { return composite_->method() == HexahedronMethod::Small; }
    bool hasGeometricStiffness() const override { return !constantJacobian(); }

    void apply(Configuration& q) const override;
    void jacobianPattern(std::vector<int>& rowBegin, std::vector<int>& inputDof) const override;
    void jacobianValues(const Configuration& q, double* values) const override;
    void addGeometricStiffness(const Configuration& q, const DofVector& f, MatrixAccumulator& K,
                               double scale) const override;

protected:
    void initMapping(InitContext& ctx) override;

private:
    const Hexahedron& cornersOf(const EmbeddedPoint& p) const {
        return composite_->hexahedra().elements()[p.element].nodes;
    }
    Nodes corners(const Configuration& q, const EmbeddedPoint& p) const {
        Nodes x;
        const Hexahedron& nodes = cornersOf(p);
        for (int b = 0; b < 8; ++b)
            x.col(b) = q.point(input().layout(), nodes[std::size_t(b)]);
        return x;
    }
    Linearisation linearise(const Configuration& q, const EmbeddedPoint& p) const;
    /// D_alpha for every input DOF alpha of a point (24).
    static std::array<Mat3, 24> frameDerivatives(const Linearisation& l);
    EmbeddedPoint embed(const Vec3& p, const std::vector<Vec3>& rest,
                        const std::vector<fem::hex::LatticeInterpolation>& interpolations) const;

    SofaMappingFlags flags_{this};
    const HexahedronCompositeFEMForceFieldAndMass* composite_ = nullptr;
    std::vector<EmbeddedPoint> points_;
};

Linearisation HexahedronCompositeFEMMapping::linearise(const Configuration& q, const EmbeddedPoint& p) const {
    Linearisation l;
    const HexahedronMethod method = composite_->method();
    if (method == HexahedronMethod::Small) { // J is constant: q may be empty, nothing below reads it
        l.y.setZero();
        l.frame.q = Mat3::Identity();
        l.frame.d.fill(Mat3::Zero());
        l.frame.dd.fill(Mat3::Zero());
    } else {
        const Nodes x = corners(q, p);
        l.y = x.colwise() - x.rowwise().mean();
        fem::hex::frame(method == HexahedronMethod::Polar ? FrameMethod::Polar : FrameMethod::Large,
                        fem::hex::edgeMatrix(x), l.frame);
    }
    const Mat3& rotation = l.frame.q;
    fem::hex::Vec24 local;
    for (int k = 0; k < 8; ++k)
        local.segment<3>(3 * k) = rotation.transpose() * l.y.col(k);
    l.r = p.constant + p.rows * local;
    Mat3 mean = Mat3::Zero();
    for (int k = 0; k < 8; ++k)
        mean += p.rows.block<3, 3>(0, 3 * k) / 8;
    for (int k = 0; k < 8; ++k)
        l.b[std::size_t(k)] = (p.rows.block<3, 3>(0, 3 * k) - mean) * rotation.transpose();
    for (int m = 0; m < 9; ++m) {
        l.w[std::size_t(m)].setZero();
        for (int k = 0; k < 8; ++k)
            l.w[std::size_t(m)] += p.rows.block<3, 3>(0, 3 * k) * (l.frame.d[std::size_t(m)].transpose() * l.y.col(k));
    }
    return l;
}

std::array<Mat3, 24> HexahedronCompositeFEMMapping::frameDerivatives(const Linearisation& l) {
    const auto& weights = fem::hex::edgeWeights();
    std::array<Mat3, 24> out;
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 3; ++i) {
            Mat3 d = Mat3::Zero();
            for (int col = 0; col < 3; ++col)
                d += weights(j, col) * l.frame.d[std::size_t(i + 3 * col)];
            out[std::size_t(3 * j + i)] = d;
        }
    return out;
}

void HexahedronCompositeFEMMapping::initMapping(InitContext& ctx) {
    flags_.check(*this);
    auto* composite = findInContext<HexahedronCompositeFEMForceFieldAndMass>(*input().node(),
                                                                             "HexahedronCompositeFEMForceFieldAndMass");
    if (composite == nullptr)
        throw ComponentError("no HexahedronCompositeFEMForceFieldAndMass in the context of the input " +
                             input().path() + ": this mapping follows its condensed hexahedra");
    ctx.require(*composite);
    composite_ = composite;
    if (composite_->states().front() != &input())
        throw ComponentError("the input " + input().path() + " is not the state of " + composite_->path());
    const std::vector<Vec3>& rest = composite_->grid().points(); // SOFA's: the grid's own, without dx
    if (rest.size() != static_cast<std::size_t>(input().size()))
        throw ComponentError("the grid " + composite_->grid().path() + " has " + std::to_string(rest.size()) +
                             " points but the input " + input().path() + " has " + std::to_string(input().size()));
    std::vector<fem::hex::LatticeInterpolation> interpolations;
    for (std::size_t e = 0; e < composite_->hexahedra().elements().size(); ++e)
        interpolations.push_back(composite_->interpolation(e));
    const std::vector<double> out = outputRest();
    points_.clear();
    for (std::size_t k = 0; k < out.size() / 3; ++k)
        points_.push_back(embed(Vec3(out[3 * k], out[3 * k + 1], out[3 * k + 2]), rest, interpolations));
}

/// The hexahedron whose rest box holds p, else the nearest; then the
/// sub-cell and its trilinear weights (extrapolated outside).
EmbeddedPoint
HexahedronCompositeFEMMapping::embed(const Vec3& p, const std::vector<Vec3>& rest,
                                     const std::vector<fem::hex::LatticeInterpolation>& interpolations) const {
    const auto& elements = composite_->hexahedra().elements();
    std::size_t best = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t e = 0; e < elements.size(); ++e) {
        const Vec3 lo = rest[elements[e].nodes[0]], hi = rest[elements[e].nodes[6]]; // corners (-,-,-), (+,+,+)
        const double distance = (p.cwiseMax(lo).cwiseMin(hi) - p).norm();
        if (distance < bestDistance)
            bestDistance = distance, best = e;
    }
    EmbeddedPoint point;
    point.element = best;
    const auto& element = elements[best];
    const Vec3 lo = rest[element.nodes[0]], hi = rest[element.nodes[6]];
    const fem::hex::LatticeInterpolation& lattice = interpolations[best];
    const int side = lattice.side;
    std::array<int, 3> sub{};
    Vec3 within; // in [0, 1] inside the sub-cell
    for (int a = 0; a < 3; ++a) {
        const double t = (p[a] - lo[a]) / (hi[a] - lo[a]) * side;
        sub[a] = std::clamp(static_cast<int>(std::floor(t)), 0, side - 1);
        within[a] = t - sub[a];
    }
    for (int b = 0; b < 8; ++b) {
        const Vec3 s = fem::hex::cornerSign(b);
        double weight = 1;
        for (int a = 0; a < 3; ++a)
            weight *= s[a] > 0 ? within[a] : 1 - within[a];
        point.rows += weight * lattice.rows[std::size_t(lattice.corner(sub, b))];
    }
    Nodes x0;
    for (int b = 0; b < 8; ++b)
        x0.col(b) = rest[element.nodes[b]];
    const Mat3 q0 = element.model.rotation(x0);
    point.local = q0.transpose() * (p - x0.rowwise().mean());
    const Nodes& p0 = element.model.centredRest();
    point.constant = point.local - point.rows * Eigen::Map<const fem::hex::Vec24>(p0.data());
    return point;
}

void HexahedronCompositeFEMMapping::apply(Configuration& q) const {
    const StateLayout& out = outputLayout();
    for (std::size_t k = 0; k < points_.size(); ++k) {
        const EmbeddedPoint& p = points_[k];
        const Nodes x = corners(q, p);
        const Vec3 c = x.rowwise().mean();
        const Mat3 rotation = composite_->hexahedra().elements()[p.element].model.rotation(x);
        fem::hex::Vec24 y; // Q^T (x - c), node-major
        for (int b = 0; b < 8; ++b)
            y.segment<3>(3 * b) = rotation.transpose() * (x.col(b) - c);
        q.set<Vec3Types>(out, static_cast<Index>(k), Vec3(c + rotation * (p.constant + p.rows * y)));
    }
}

void HexahedronCompositeFEMMapping::jacobianPattern(std::vector<int>& rowBegin, std::vector<int>& inputDof) const {
    rowBegin.clear();
    inputDof.clear();
    for (const EmbeddedPoint& p : points_)
        for (int c = 0; c < 3; ++c) {
            rowBegin.push_back(static_cast<int>(inputDof.size()));
            for (Index node : cornersOf(p))
                for (int i = 0; i < 3; ++i)
                    inputDof.push_back(3 * static_cast<int>(node) + i);
        }
    rowBegin.push_back(static_cast<int>(inputDof.size()));
}

// dphi/dalpha = e_i / 8 + D_alpha r + Q (sum_col W(j, col) w_{i + 3 col} + B_j e_i).
void HexahedronCompositeFEMMapping::jacobianValues(const Configuration& q, double* values) const {
    const auto& weights = fem::hex::edgeWeights();
    Eigen::Matrix<double, 3, 24> jacobian;
    for (const EmbeddedPoint& p : points_) {
        const Linearisation l = linearise(q, p);
        const std::array<Mat3, 24> d = frameDerivatives(l);
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 3; ++i) {
                Vec3 inner = l.b[std::size_t(j)].col(i);
                for (int col = 0; col < 3; ++col)
                    inner += weights(j, col) * l.w[std::size_t(i + 3 * col)];
                Vec3 column = d[std::size_t(3 * j + i)] * l.r + l.frame.q * inner;
                column[i] += 1.0 / 8;
                jacobian.col(3 * j + i) = column;
            }
        for (int c = 0; c < 3; ++c) // row c: the 24 DOFs in the pattern's order
            for (int a = 0; a < 24; ++a)
                *values++ = jacobian(c, a);
    }
}

// g . d2phi/dalpha dbeta, alpha = (j, i), beta = (l, h):
//   D_ab : (g r^T + sum_k y_k v_k^T)           v_k = A_k^T Q^T g
//   + (D_a^T g) . (A dyhat_b) + (D_b^T g) . (A dyhat_a)
//   + (D_a a_l)_h + (D_b a_j)_i                 a_k = (A_k - Abar)^T Q^T g
// with D_ab = d2Q/dalpha dbeta and A dyhat_b = sum_col W(l, col) w_{h + 3 col} + B_l e_h.
void HexahedronCompositeFEMMapping::addGeometricStiffness(const Configuration& q, const DofVector& f,
                                                          MatrixAccumulator& K, double scale) const {
    const auto& weights = fem::hex::edgeWeights();
    const int out = outputLayout().dofOffset;
    const int in = input().layout().dofOffset;
    for (std::size_t k = 0; k < points_.size(); ++k) {
        const EmbeddedPoint& p = points_[k];
        const Vec3 g = -f.segment<3>(out + 3 * static_cast<int>(k));
        if (g.isZero(0))
            continue;
        const Linearisation l = linearise(q, p);
        const std::array<Mat3, 24> d = frameDerivatives(l);
        const Vec3 qg = l.frame.q.transpose() * g;
        Mat3 t = g * l.r.transpose();
        std::array<Vec3, 8> a;
        for (int c = 0; c < 8; ++c) {
            t += l.y.col(c) * (p.rows.block<3, 3>(0, 3 * c).transpose() * qg).transpose();
            a[std::size_t(c)] = l.frame.q.transpose() * l.b[std::size_t(c)].transpose() * qg; // (A_c - Abar)^T Q^T g
        }
        Eigen::Matrix<double, 9, 9> s; // dd[m + 9 n] : t
        for (int m = 0; m < 9; ++m)
            for (int n = 0; n < 9; ++n)
                s(m, n) = (l.frame.dd[std::size_t(m + 9 * n)].array() * t.array()).sum();
        std::array<Vec3, 24> dtg, ady; // D_alpha^T g, A dyhat_alpha
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 3; ++i) {
                const std::size_t alpha = std::size_t(3 * j + i);
                dtg[alpha] = d[alpha].transpose() * g;
                Vec3 v = l.b[std::size_t(j)].col(i);
                for (int col = 0; col < 3; ++col)
                    v += weights(j, col) * l.w[std::size_t(i + 3 * col)];
                ady[alpha] = v;
            }
        Eigen::Matrix<double, 24, 24> h;
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 3; ++i)
                for (int m = 0; m < 8; ++m)
                    for (int e = 0; e < 3; ++e) {
                        const std::size_t alpha = std::size_t(3 * j + i), beta = std::size_t(3 * m + e);
                        double value = 0;
                        for (int c1 = 0; c1 < 3; ++c1)
                            for (int c2 = 0; c2 < 3; ++c2)
                                value += weights(j, c1) * weights(m, c2) * s(i + 3 * c1, e + 3 * c2);
                        value += dtg[alpha].dot(ady[beta]) + dtg[beta].dot(ady[alpha]);
                        value += (d[alpha] * a[std::size_t(m)])[e] + (d[beta] * a[std::size_t(j)])[i];
                        h(long(alpha), long(beta)) = value;
                    }
        const Hexahedron& nodes = cornersOf(p);
        for (int j = 0; j < 8; ++j)
            for (int m = 0; m < 8; ++m)
                K.addBlock(in + 3 * static_cast<int>(nodes[std::size_t(j)]),
                           in + 3 * static_cast<int>(nodes[std::size_t(m)]), scale * Mat3(h.block<3, 3>(3 * j, 3 * m)));
    }
}

const bool registered = registerComponent<HexahedronCompositeFEMMapping>(
    {.tag = "HexahedronCompositeFEMMapping",
     .description = "Maps points embedded in HexahedronCompositeFEMForceFieldAndMass's hexahedra through their "
                    "condensed fine field, in each hexahedron's corotated frame (exact J and geometric stiffness)",
     .templateName = "Vec3d,Vec3d",
     .templateAliases = {"Vec3,Vec3"}});

} // namespace
} // namespace flexgraph
