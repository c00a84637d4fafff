#include "components/fem/HexahedronFEMForceFieldAndMass.h"

#include "components/topology/SparseGridTopology.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/SystemBuilder.h"

namespace flexgraph {

using fem::hex::Mat24;
using fem::hex::Mat8;
using fem::hex::Nodes;

void HexahedronFEMForceFieldAndMass::init(InitContext& ctx) {
    const Topology& topology = initFields(ctx);
    if (!d_density.isSet())
        throw ComponentError("set density (kg/m^3): flexgraph does not fall back to SOFA's default");
    density_ = d_density.value();
    lumped_ = d_lumpedMass.value();
    elementCount_ = topology.hexahedra().size();
    const auto* grid = dynamic_cast<const SparseGridTopology*>(&topology);
    stiffness_ = grid != nullptr ? grid->stiffnessCoefficients() : std::vector<double>{};
    mass_ = grid != nullptr ? grid->massCoefficients() : std::vector<double>{};
    prepare(ctx, topology);
    masses_.assign(elementCount_, Mat8::Zero());
    buildElements(topology, [&](std::size_t e, const Nodes& p0) {
        Mat24 k;
        elementMatrices(e, p0, k, masses_[e]);
        return k;
    });
    buildMasses();
    points_.gravity = node()->gravity();
}

void HexahedronFEMForceFieldAndMass::prepare(InitContext&, const Topology&) {
}

void HexahedronFEMForceFieldAndMass::elementMatrices(std::size_t e, const Nodes& p0, Mat24& stiffness,
                                                     Mat8& mass) const {
    stiffness = stiffnessCoefficient(e) * fem::hex::linearStiffness(p0, youngModulus(e), poissonRatio(e));
    mass = massCoefficient(e) * fem::hex::consistentMass(p0, density_);
}

/// The row sums per point: gravity's weights, and the lumped diagonal.
void HexahedronFEMForceFieldAndMass::buildMasses() {
    points_.mass.assign(state_->restCenters().size(), 0.0);
    for (std::size_t e = 0; e < masses_.size(); ++e) {
        const Hexahedron& h = elements_.elements()[e].nodes;
        const fem::hex::Vec8 rows = masses_[e].rowwise().sum();
        for (int a = 0; a < 8; ++a)
            points_.mass[h[a]] += rows[a];
    }
}

void HexahedronFEMForceFieldAndMass::compileInto(SystemBuilder& builder) {
    Mass::compileInto(builder);
    elasticity_.setLocation(location());
    builder.addOwnedForceField(elasticity_);
}

double HexahedronFEMForceFieldAndMass::energy(const Configuration& q) const {
    return points_.energy(q, state_->layout());
}

void HexahedronFEMForceFieldAndMass::addForce(const Configuration&, DofVector& f) const {
    points_.addForce(state_->layout(), f);
}

void HexahedronFEMForceFieldAndMass::addMassMatrix(const Configuration&, MatrixAccumulator& M, double scale) const {
    const StateLayout& l = state_->layout();
    if (lumped_) {
        points_.addMassMatrix(l, M, scale);
        return;
    }
    for (std::size_t e = 0; e < masses_.size(); ++e) {
        const Hexahedron& h = elements_.elements()[e].nodes;
        for (int a = 0; a < 8; ++a)
            for (int b = 0; b < 8; ++b)
                M.addBlock(dofIndex<Vec3Types>(l, h[a]), dofIndex<Vec3Types>(l, h[b]),
                           (scale * masses_[e](a, b)) * Mat3::Identity());
    }
}

double HexahedronFEMForceFieldAndMass::kineticEnergy(const Configuration&, const DofVector& v) const {
    const StateLayout& l = state_->layout();
    if (lumped_)
        return points_.kineticEnergy(l, v);
    double e = 0;
    Eigen::Matrix<double, 8, 3> velocity;
    for (std::size_t k = 0; k < masses_.size(); ++k) {
        const Hexahedron& h = elements_.elements()[k].nodes;
        for (int a = 0; a < 8; ++a)
            velocity.row(a) = v.segment<3>(dofIndex<Vec3Types>(l, h[a])).transpose();
        e += 0.5 * (velocity.transpose() * masses_[k] * velocity).trace();
    }
    return e;
}

namespace {

/// SOFA's HexahedralFEMForceFieldAndMass: the same on axis-aligned boxes,
/// large or polar (HexahedralFEMForceField's restrictions).
class HexahedralFEMForceFieldAndMass final : public HexahedronFEMForceFieldAndMass {
public:
    HexahedralFEMForceFieldAndMass() { requireAxisAlignedBoxes("HexahedronFEMForceFieldAndMass"); }
};

const bool registered =
    registerComponent<HexahedronFEMForceFieldAndMass>(
        {.tag = "HexahedronFEMForceFieldAndMass",
         .description = "HexahedronFEMForceField's corotated hexahedra and their consistent (or lumped) mass "
                        "from a density, as one component: the elastic energy, the inertia and gravity's potential",
         .templateName = "Vec3d",
         .templateAliases = {"Vec3f"}}) &&
    registerComponent<HexahedralFEMForceFieldAndMass>(
        {.tag = "HexahedralFEMForceFieldAndMass",
         .description = "SOFA's HexahedralFEMForceFieldAndMass: HexahedronFEMForceFieldAndMass (large, polar) on "
                        "axis-aligned boxes, as HexahedralFEMForceField",
         .templateName = "Vec3d",
         .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
