/// DistanceMapping: the lengths of a topology's edges, as 1-D points (SOFA's
/// tag and fields; Vec3d,Vec1d and Rigid3d,Vec1d, where a frame gives its
/// origin). Output point i, for edge e_i = (a, b):
///     d_i = |x_b - x_a| - L_i,
/// with rest lengths L_i from restLengths, else 0 (computeDistance: the
/// output is the distance itself), else the edge's initial length (the
/// output is the elongation), as SOFA's.
///
/// With u = (x_b - x_a) / l, l = |x_b - x_a|, the Jacobian row is
/// [-u^T, u^T] on the translations of a and b, and the second derivative of
/// d_i is H = (I - u u^T) / l in the pattern [H -H; -H H]: the geometric
/// stiffness g_i H for the energy gradient g_i = -f_i at the output, exact,
/// so Newton converges quadratically through the mapping
/// (tests/verification/test_mappings.cpp measures it). At l below 1e-8 the
/// direction is undefined: SOFA's (1, 1, 1)/sqrt(3) is used, with no
/// geometric stiffness.

#include <cmath>

#include "components/mapping/SofaMappingFlags.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/Mapping.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

/// Below this length an edge has no direction (SOFA's s_null_distance_epsilon).
constexpr double nullLength = 1e-8;

class DistanceMapping final : public Mapping {
public:
    Data<std::vector<double>> d_restLengths{this,
                                            "restLengths",
                                            {},
                                            "rest length of each edge (m), subtracted from its length; default: "
                                            "the edge's initial length (0 with computeDistance)"};
    Data<bool> d_computeDistance{this, "computeDistance", false,
                                 "rest lengths 0: the output is each edge's length, not its elongation"};
    GeometricStiffnessChoice geometricStiffness_{this, "Stabilized"};
    Data<bool> d_applyRestPosition{
        this, "applyRestPosition", false,
        "the output's rest positions are the mapping of the input's, as flexgraph always sizes an empty output; "
        "SOFA's false leaves them 0, which differs with computeDistance (refused there)"};
    Link<Topology> l_topology{this, "topology", "the edges to measure; default: the topology in this node's context",
                              "Topology"};

    bool supports(StateKind in, StateKind out) const override {
        return out == StateKind::Vec1 && (in == StateKind::Vec3 || in == StateKind::Rigid3);
    }
    std::string supportedTemplates() const override { return "Vec3d,Vec1d or Rigid3d,Vec1d"; }
    bool constantJacobian() const override { return false; }
    bool hasGeometricStiffness() const override { return geometric_; }

    bool initialOutput(InitContext& ctx, StateKind kind, std::vector<double>& coords) override;
    void apply(Configuration& q) const override;
    void jacobianPattern(std::vector<int>& rowBegin, std::vector<int>& inputDof) const override;
    void jacobianValues(const Configuration& q, double* values) const override;
    void addGeometricStiffness(const Configuration& q, const DofVector& f, MatrixAccumulator& K,
                               double scale) const override;

protected:
    void initMapping(InitContext& ctx) override;

private:
    /// The edges, checked against the input's size.
    std::vector<Edge> resolveEdges(InitContext& ctx, const MechanicalState& input) const;
    /// Rest lengths from the fields, or from the input's initial positions (as SOFA: its current ones).
    std::vector<double> restLengths(const MechanicalState& input, const std::vector<Edge>& edges) const;
    /// x_b - x_a of edge k at q.
    Vec3 gap(const Configuration& q, std::size_t k) const;
    /// The unit direction of a gap (SOFA's fallback when it has no length).
    static Vec3 direction(const Vec3& gap);

    SofaMappingFlags flags_{this};
    std::vector<Edge> edges_;
    std::vector<double> rest_;
    bool geometric_ = true;
};

std::vector<Edge> DistanceMapping::resolveEdges(InitContext& ctx, const MechanicalState& input) const {
    Topology* topology = l_topology.get();
    if (topology == nullptr)
        topology = findInContext<Topology>(*node(), "topology");
    if (topology == nullptr)
        throw ComponentError("no topology in this node's context to take the edges from; add one (e.g. an "
                             "EdgeSetTopologyContainer) or set topology=\"@...\"");
    ctx.require(*topology);
    const std::vector<Edge>& edges = topology->edges();
    if (edges.empty())
        throw ComponentError("the topology " + topology->path() + " has no edges to measure");
    for (const Edge& e : edges) {
        for (Index i : e)
            requireIndexBelow(i, static_cast<std::size_t>(input.size()), input.path(), "edge point");
        if (e[0] == e[1])
            throw ComponentError("edge " + std::to_string(e[0]) + " " + std::to_string(e[1]) + " of " +
                                 topology->path() + " joins a point to itself: it has no direction");
    }
    return edges;
}

std::vector<double> DistanceMapping::restLengths(const MechanicalState& input, const std::vector<Edge>& edges) const {
    if (d_restLengths.isSet()) {
        if (d_computeDistance.value())
            throw ComponentError("give restLengths or computeDistance, not both");
        if (d_restLengths.value().size() != edges.size())
            throw ComponentError("restLengths has " + std::to_string(d_restLengths.value().size()) + " values for " +
                                 std::to_string(edges.size()) + " edges; give one per edge");
        return d_restLengths.value();
    }
    if (d_computeDistance.value())
        return std::vector<double>(edges.size(), 0.0);
    std::vector<double> q(static_cast<std::size_t>(input.coordCount()));
    input.writePositions(q.data());
    const int per = coordSize(input.kind());
    std::vector<double> lengths;
    for (const Edge& e : edges) {
        // Vec3 points and Rigid3 frames both start with x y z.
        const Vec3 a = Eigen::Map<const Vec3>(q.data() + per * e[0]);
        const Vec3 b = Eigen::Map<const Vec3>(q.data() + per * e[1]);
        lengths.push_back((b - a).norm());
    }
    return lengths;
}

bool DistanceMapping::initialOutput(InitContext& ctx, StateKind kind, std::vector<double>& coords) {
    MechanicalState* in = inputForSizing(ctx);
    if (in == nullptr || !supports(in->kind(), kind))
        return false;
    std::vector<Edge> edges;
    std::vector<double> rest;
    try {
        edges = resolveEdges(ctx, *in);
        rest = restLengths(*in, edges);
    } catch (const ComponentError& e) { // reported at the output being sized: name the mapping
        throw ComponentError(path() + " (sizing this state): " + e.what());
    }
    std::vector<double> q(static_cast<std::size_t>(in->coordCount()));
    in->writeRestPositions(q.data());
    const int per = coordSize(in->kind());
    coords.clear();
    for (std::size_t k = 0; k < edges.size(); ++k) {
        const Vec3 a = Eigen::Map<const Vec3>(q.data() + per * edges[k][0]);
        const Vec3 b = Eigen::Map<const Vec3>(q.data() + per * edges[k][1]);
        coords.push_back((b - a).norm() - rest[k]);
    }
    return true;
}

void DistanceMapping::initMapping(InitContext& ctx) {
    flags_.check(*this);
    // SOFA resizes the output without mapping its rest positions: they stay 0,
    // the rest distances, where flexgraph's are the distances at rest.
    if (d_computeDistance.value() && !d_applyRestPosition.value() && outputIsMechanical())
        throw ComponentError("computeDistance without applyRestPosition=\"true\": SOFA leaves the output's rest "
                             "distances at 0, flexgraph maps them from the input's rest positions; write "
                             "applyRestPosition=\"true\" (flexgraph's behaviour) or give restLengths");
    geometric_ = geometricStiffness_.on();
    edges_ = resolveEdges(ctx, input());
    rest_ = restLengths(input(), edges_);
    if (static_cast<int>(edges_.size()) != output().mappedSize())
        throw ComponentError("measures " + std::to_string(edges_.size()) + " edges but the output " +
                             output().mappedComponent().path() + " has " + std::to_string(output().mappedSize()) +
                             " points; leave it empty to size it from the edges");
}

Vec3 DistanceMapping::gap(const Configuration& q, std::size_t k) const {
    const StateLayout& in = input().layout();
    const int per = coordSize(input().kind());
    const double* x = q.q.data() + in.coordOffset;
    return Eigen::Map<const Vec3>(x + per * edges_[k][1]) - Eigen::Map<const Vec3>(x + per * edges_[k][0]);
}

Vec3 DistanceMapping::direction(const Vec3& gap) {
    const double l = gap.norm();
    return l > nullLength ? Vec3(gap / l) : Vec3(Vec3::Constant(1.0 / std::sqrt(3.0)));
}

void DistanceMapping::apply(Configuration& q) const {
    double* out = q.q.data() + outputLayout().coordOffset;
    for (std::size_t k = 0; k < edges_.size(); ++k)
        out[k] = gap(q, k).norm() - rest_[k];
}

void DistanceMapping::jacobianPattern(std::vector<int>& rowBegin, std::vector<int>& inputDof) const {
    rowBegin.clear();
    inputDof.clear();
    const int per = dofSize(input().kind());
    for (const Edge& e : edges_) {
        rowBegin.push_back(static_cast<int>(inputDof.size()));
        for (Index p : e) // translations of a, then of b
            for (int c = 0; c < 3; ++c)
                inputDof.push_back(per * static_cast<int>(p) + c);
    }
    rowBegin.push_back(static_cast<int>(inputDof.size()));
}

void DistanceMapping::jacobianValues(const Configuration& q, double* values) const {
    for (std::size_t k = 0; k < edges_.size(); ++k) {
        const Vec3 u = direction(gap(q, k));
        for (int c = 0; c < 3; ++c)
            *values++ = -u[c];
        for (int c = 0; c < 3; ++c)
            *values++ = u[c];
    }
}

void DistanceMapping::addGeometricStiffness(const Configuration& q, const DofVector& f, MatrixAccumulator& K,
                                            double scale) const {
    const StateLayout& in = input().layout();
    const int per = dofSize(input().kind());
    const int out = outputLayout().dofOffset;
    for (std::size_t k = 0; k < edges_.size(); ++k) {
        const Vec3 r = gap(q, k);
        const double l = r.norm();
        if (!(l > nullLength))
            continue;
        const Vec3 u = r / l;
        const double g = -f[out + static_cast<int>(k)];
        const Mat3 h = (scale * g / l) * (Mat3::Identity() - u * u.transpose());
        K.addPairBlock(in.dofOffset + per * static_cast<int>(edges_[k][0]),
                       in.dofOffset + per * static_cast<int>(edges_[k][1]), h);
    }
}

const bool registered = registerComponent<DistanceMapping>(
    {.tag = "DistanceMapping",
     .description = "Maps the edges of a topology to their lengths minus rest lengths (Vec1d output), with the "
                    "exact geometric stiffness",
     .templateName = "Vec3d,Vec1d",
     .templateAliases = {"Vec3,Vec1", "Rigid3d,Vec1d", "Rigid3,Vec1", "Rigid,Vec1"}});

} // namespace
} // namespace flexgraph
