/// FastTriangularBendingSprings<Vec3d> (SOFA's tag and fields): the linear
/// bending of Volino and Magnenat-Thalmann (2006), as SOFA defines it. For each
/// edge (C, D) shared by two triangles with opposite corners A and B, the
/// bending vector R = sum_i alpha_i x_i over (A, B, C, D), with weights from the
/// rest shape: alpha_A = |N_B| / (|N_A| + |N_B|), alpha_B = |N_A| / (|N_A| + |N_B|),
/// alpha_C = -|N_D| / (|N_C| + |N_D|), alpha_D = -|N_C| / (|N_C| + |N_D|), where
/// N_A = (A - C) x (A - D), N_B = (B - D) x (B - C), N_C = (C - B) x (C - A),
/// N_D = (D - A) x (D - B), their lengths signed along the pair's mean normal
/// N_A + N_B (where SOFA takes them unsigned: the same for a convex pair of
/// triangles; for a non-convex one SOFA's R is not zero at a flat rest shape,
/// a rest force this component does not have). The weights sum to zero, and
/// R = 0 at a flat rest shape; R is a vector, so |R| does not change under rigid
/// motions. Energy E = sum lambda/2 |R|^2, lambda = 2/3 (h_A + h_B) / (h_A^2
/// h_B^2) l k_b (h_A, h_B the rest distances of A and B from the edge line, l its
/// rest length, k_b = bendingStiffness, J): folding two triangles whose far
/// corners are at h from an edge of length l by a small angle theta stores
/// E = k_b l theta^2 / (6 h) (tests/verification/test_bending_springs.cpp). E is quadratic in the positions: force
/// -lambda alpha_i R, stiffness lambda alpha_i alpha_j I, both exact. As in SOFA, the flat shape is the one without
/// energy: a curved rest shape is not at rest (its rest curvature is not subtracted). Edges whose corners (C, D) or
/// opposite corners (A, B) are closer than minDistValidity at rest get no term, as in SOFA.

#include <array>
#include <cmath>

#include "components/shell/ElementsAroundEdges.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/Configuration.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

struct BendingTerm {
    std::array<Index, 4> nodes; ///< A, B, C, D
    std::array<double, 4> alpha;
    double lambda; ///< N/m
};

class FastTriangularBendingSprings final : public ForceField {
public:
    Data<double> d_bendingStiffness{this, "bendingStiffness", 1.0,
                                    "bending stiffness k_b (J): a fold by theta across an edge of length l between "
                                    "corners at h from it stores k_b l theta^2 / (6 h); SOFA's default 1",
                                    rules::nonNegative<double>()};
    Data<double> d_minDistValidity{this, "minDistValidity", 1e-6,
                                   "edges whose corners, or whose opposite corners, are closer than this at rest get "
                                   "no term (m); SOFA's default 1e-6",
                                   rules::nonNegative<double>()};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology", "the triangles; default: the topology in this node or an ancestor",
                              "Topology"};

    void init(InitContext& ctx) override;

    double energy(const Configuration& q) const override {
        double e = 0;
        for (const BendingTerm& t : terms_)
            e += 0.5 * t.lambda * bendingVector(q, t).squaredNorm();
        return e;
    }
    void addForce(const Configuration& q, DofVector& f) const override {
        for (const BendingTerm& t : terms_) {
            const Vec3 r = bendingVector(q, t);
            for (int i = 0; i < 4; ++i)
                f.segment<3>(dof(t.nodes[i])) -= (t.lambda * t.alpha[i]) * r;
        }
    }
    void addStiffness(const Configuration&, MatrixAccumulator& K, double scale) const override {
        for (const BendingTerm& t : terms_)
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j)
                    K.addBlock(dof(t.nodes[i]), dof(t.nodes[j]),
                               (scale * t.lambda * t.alpha[i] * t.alpha[j]) * Mat3::Identity());
    }
    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    int dof(Index node) const { return dofIndex<Vec3Types>(state_->layout(), node); }
    Vec3 bendingVector(const Configuration& q, const BendingTerm& t) const {
        Vec3 r = Vec3::Zero();
        for (int i = 0; i < 4; ++i)
            r += t.alpha[i] * q.point(state_->layout(), t.nodes[i]);
        return r;
    }
    BendingTerm makeTerm(const std::vector<Vec3>& p, Index a, Index b, Index c, Index d) const;

    const MechanicalState* state_ = nullptr;
    std::vector<BendingTerm> terms_;
};

BendingTerm FastTriangularBendingSprings::makeTerm(const std::vector<Vec3>& p, Index a, Index b, Index c,
                                                   Index d) const {
    // The normals signed along the pair's mean normal: on a flat rest shape the weights are then the
    // affine coordinates of the lines' intersection, so R = 0 there even when the pair of triangles is
    // not convex (SOFA takes the lengths unsigned, which leaves such a pair a rest force).
    const Vec3 NA = (p[a] - p[c]).cross(p[a] - p[d]), NB = (p[b] - p[d]).cross(p[b] - p[c]);
    const Vec3 NC = (p[c] - p[b]).cross(p[c] - p[a]), ND = (p[d] - p[a]).cross(p[d] - p[b]);
    const Vec3 n = (NA + NB).normalized();
    const double nA = NA.dot(n), nB = NB.dot(n), nC = NC.dot(n), nD = ND.dot(n);
    const Vec3 edge = (p[c] - p[d]).normalized();
    const Vec3 ac = p[c] - p[a], bc = p[c] - p[b];
    const double hA = (ac - edge * ac.dot(edge)).norm(), hB = (bc - edge * bc.dot(edge)).norm();
    const double length = (p[c] - p[d]).norm();
    const std::string around = "the triangles around the edge " + std::to_string(c) + " " + std::to_string(d);
    if (!(hA > 0 && hB > 0 && nA > 0 && nB > 0))
        throw ComponentError(around + " are flat at rest (a corner on the edge's line): no bending term");
    // A and B on either side of the edge's line (nA, nB > 0) make the line A B cross it: nC + nD != 0.
    BendingTerm t{{a, b, c, d},
                  {nB / (nA + nB), nA / (nA + nB), -nD / (nC + nD), -nC / (nC + nD)},
                  2.0 / 3.0 * (hA + hB) / (hA * hA * hB * hB) * length * d_bendingStiffness.value()};
    return t;
}

void FastTriangularBendingSprings::init(InitContext& ctx) {
    state_ = &resolveState<Vec3Types>(ctx, *this, l_state);
    const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
    const std::vector<Triangle>& triangles = topology.triangles();
    if (triangles.empty())
        throw ComponentError(topology.path() + " has no triangles");
    const std::vector<Vec3> rest = state_->restCenters();
    const double minDistance = d_minDistValidity.value();
    terms_.clear();
    for (const auto& [edge, sides] : shell::trianglesAroundEdges(triangles, rest.size(), state_->path())) {
        if (sides.size() != 2)
            continue;
        const Index a = sides[0].nearFirst, b = sides[1].nearFirst; // the corners opposite the edge
        if ((rest[b] - rest[a]).norm() <= minDistance || (rest[edge.second] - rest[edge.first]).norm() <= minDistance)
            continue;
        terms_.push_back(makeTerm(rest, a, b, edge.first, edge.second));
    }
    if (terms_.empty())
        throw ComponentError(topology.path() + " has no edge shared by two triangles: no bending term");
}

const bool registered = registerComponent<FastTriangularBendingSprings>(
    {.tag = "FastTriangularBendingSprings",
     .description = "Linear bending across every edge shared by two triangles (Volino and Magnenat-Thalmann 2006, "
                    "SOFA's definition): a quadratic energy of each edge's bending vector",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
