/// TetrahedronFEMForceField<Vec3d> (SOFA's tag and fields), and SOFA's
/// TetrahedralCorotationalFEMForceField and FastTetrahedralCorotationalForceField
/// as the same element with their own method names and defaults
/// (LinearTetrahedronMethod.h): linear tetrahedra of an isotropic linear
/// material, small strain or corotated.
///
/// Element e with rest edges Dm (RestTetrahedron.h) and volume V has F = Ds Dm^-1
/// and the energy V W(F) of its method's material (SmallStrainElastic,
/// CorotatedElastic), with E and nu per element (youngModulus and poissonRatio:
/// one value, or one per tetrahedron), mu = E / (2 (1 + nu)),
/// lambda = E nu / ((1 + nu)(1 - 2 nu)). Force -V P Dm^-T, stiffness V B^T A B
/// with A = dP/dF exact (dR/dF included for the corotated methods), so the
/// stiffness is the Hessian of the energy and Newton is quadratic.
/// vonMisesPerElement (Pa) follows SOFA's computeVonMisesStress: 1 from the
/// corotated strain R^T F - I, 2 from the Green strain (F^T F - I) / 2, each
/// through Hooke's law, at the positions last published.

#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "components/fem/LinearTetrahedronMethod.h"
#include "components/fem/RestTetrahedron.h"
#include "components/fem/material/CorotatedElastic.h"
#include "components/fem/material/SmallStrainElastic.h"
#include "components/topology/HexahedronSplit.h"
#include "components/topology/RegularGridTopology.h"
#include "components/topology/TopologyChoice.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/OrderedElementLoop.h"
#include "framework/mechanics/PublishListener.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/mechanics/SystemBuilder.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

using fem::LinearTetrahedronDialect;
using fem::LinearTetrahedronMethod;
using fem::Mat12;
using fem::Mat9;

struct LinearTetElement {
    std::array<Index, 4> nodes;
    Mat3 restInverse; ///< Dm^-1
    double volume;    ///< V (m^3)
    double mu;        ///< Pa
    double lambda;    ///< Pa
};

/// One element's energy density, stress and (if asked) tangent.
struct ElementState {
    double energy;
    Mat3 stress;
    Mat9 tangent;
};

/// What one element adds: V W, and -V P Dm^-T (nodalForces).
struct EnergyAndForces {
    double energy;
    Mat3 forces;
};

/// What one element adds in a Newton assembly: its forces and scaled
/// stiffness, and V W where the energy is asked for too.
struct ForcesAndStiffness {
    double energy;
    Mat3 forces;
    Mat12 stiffness;
};

Rule<std::vector<double>> youngModulusRule() {
    return {"each > 0 (Pa)", [](const std::vector<double>& v) {
                for (double e : v)
                    if (!(e > 0) || !std::isfinite(e))
                        return std::string("every value must be a finite number > 0 (Pa), got ") +
                               text::formatDouble(e);
                return std::string();
            }};
}

Rule<std::vector<double>> poissonRatioRule() {
    return {"each in [0, 0.5)", [](const std::vector<double>& v) {
                for (double nu : v)
                    if (!(nu >= 0 && nu < 0.5))
                        return "every value must be in [0, 0.5) (SOFA replaces others by 0.45 with a warning; "
                               "flexgraph refuses them), got " +
                               text::formatDouble(nu);
                return std::string();
            }};
}

template <LinearTetrahedronDialect D>
class LinearTetrahedronFEMForceField final : public ForceField, public PublishListener {
public:
    Data<std::string> d_method{this, "method", fem::vocabulary(D).defaultMethod, fem::vocabulary(D).help,
                               rules::oneOf(fem::vocabulary(D).methods)};
    Data<std::vector<double>> d_youngModulus{
        this,
        "youngModulus",
        {},
        "Young's modulus E (Pa): one value, or one per tetrahedron; required (SOFA's default, 5000, is not assumed)",
        youngModulusRule()};
    Data<std::vector<double>> d_poissonRatio{
        this,
        "poissonRatio",
        {},
        "Poisson's ratio nu in [0, 0.5): one value, or one per tetrahedron; required (SOFA's default, 0.45, is not "
        "assumed)",
        poissonRatioRule()};
    Data<bool> d_computeGlobalMatrix{
        this, "computeGlobalMatrix", false,
        "SOFA's choice of assembling the global stiffness while computing forces (alias assembling); no effect "
        "here: flexgraph's solvers always assemble the exact Hessian of the energy"};
    Data<bool> d_updateStiffnessMatrix{
        this, "updateStiffnessMatrix", false,
        "SOFA's option of rebuilding the strain-displacement matrix from the deformed element each step (a "
        "different, non-conservative force); only false is accepted, except with method small, where SOFA ignores it"};
    Data<double> d_plasticMaxThreshold{this, "plasticMaxThreshold", 0.0,
                                       "SOFA's plasticity (Mueller and Gross 2004) is on when this is > 0; flexgraph "
                                       "has no plasticity, so only 0 is accepted"};
    Data<double> d_plasticYieldThreshold{this, "plasticYieldThreshold", 0.0001,
                                         "SOFA's plastic yield strain; used by SOFA only when plasticMaxThreshold > 0, "
                                         "which flexgraph refuses: accepted, without effect"};
    Data<double> d_plasticCreep{this, "plasticCreep", 0.9,
                                "SOFA's plastic creep factor; used by SOFA only when plasticMaxThreshold > 0, which "
                                "flexgraph refuses: accepted, without effect"};
    Data<std::string> d_gatherPt{this, "gatherPt", "",
                                 "SOFA's GPU (CUDA) version's thread layout; accepted, without effect"};
    Data<std::string> d_gatherBsize{this, "gatherBsize", "",
                                    "SOFA's GPU (CUDA) version's block size; accepted, without effect"};
    Data<int> d_computeVonMisesStress{
        this, "computeVonMisesStress", 0,
        "0: none; 1: vonMisesPerElement from the corotated strain R^T F - I (not with method small, as in SOFA); 2: "
        "from the Green strain (F^T F - I) / 2",
        rules::inRange(0, 2)};
    Data<std::vector<double>> d_vonMisesPerElement{
        this,
        "vonMisesPerElement",
        {},
        "per tetrahedron, the von Mises stress (Pa) of computeVonMisesStress "
        "at the positions last solved for; empty when it is 0",
        {},
        BaseData::Kind::Output};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{
        this, "topology",
        "the tetrahedra; default: the topology of the nearest node (this one, then its ancestors) holding any, or, "
        "when it holds several (SOFA's grid and Hexa2Tetra container), the only one with tetrahedra",
        "Topology"};

    LinearTetrahedronFEMForceField() { addAlias(d_computeGlobalMatrix, "assembling"); }

    void init(InitContext& ctx) override {
        state_ = &resolveState<Vec3Types>(ctx, *this, l_state);
        const Topology& topology = linkedOrVolumeTopology(ctx, *this, l_topology); // TopologyChoice.h
        method_ = fem::methodNamed(d_method.value());
        checkOptions();
        noteInertOptions(ctx);
        const std::vector<Vec3> rest = state_->restCenters();
        const std::vector<Tetrahedron> tetrahedra = tetrahedraOf(topology, rest);
        const std::vector<double> young = perElement(d_youngModulus, tetrahedra.size());
        const std::vector<double> poisson = perElement(d_poissonRatio, tetrahedra.size());
        elements_.clear();
        elements_.reserve(tetrahedra.size());
        for (std::size_t e = 0; e < tetrahedra.size(); ++e) {
            const Tetrahedron& t = tetrahedra[e];
            const Mat3 dm = fem::restEdges(t, e, rest, state_->path());
            const double E = young[e], nu = poisson[e];
            elements_.push_back({{t[0], t[1], t[2], t[3]},
                                 dm.inverse(),
                                 dm.determinant() / 6,
                                 E / (2 * (1 + nu)),
                                 E * nu / ((1 + nu) * (1 - 2 * nu))});
        }
        vonMises_ = d_computeVonMisesStress.value();
        d_vonMisesPerElement.setValue(std::vector<double>(vonMises_ == 0 ? 0 : elements_.size(), 0.0));
    }

    void compileInto(SystemBuilder& builder) override {
        ForceField::compileInto(builder);
        if (vonMises_ != 0)
            builder.addPublishListener(*this);
    }

    // Every loop runs through forEachElementInOrder: elements are evaluated
    // on the worker threads and summed here in element order, so the numbers
    // do not depend on the thread count (OrderedElementLoop.h).

    double energy(const Configuration& q) const override {
        double e = 0;
        forEachElementInOrder<double>(
            elements_.size(),
            [&](std::size_t k, double& w) {
                const LinearTetElement& el = elements_[k];
                w = el.volume * evaluate(el, deformation(q, el), false).energy;
            },
            [&](std::size_t, double w) { e += w; });
        return std::isnan(e) ? invalidEnergy : e;
    }

    void addForce(const Configuration& q, DofVector& f) const override {
        forEachElementInOrder<Mat3>(
            elements_.size(),
            [&](std::size_t k, Mat3& h) {
                const LinearTetElement& el = elements_[k];
                h = nodalForces(el, evaluate(el, deformation(q, el), false).stress);
            },
            [&](std::size_t k, const Mat3& h) { scatterForces(elements_[k], h, f); });
    }

    double energyAndForce(const Configuration& q, DofVector& f) const override {
        double e = 0;
        forEachElementInOrder<EnergyAndForces>(
            elements_.size(),
            [&](std::size_t k, EnergyAndForces& r) {
                const LinearTetElement& el = elements_[k];
                const ElementState s = evaluate(el, deformation(q, el), false);
                r.energy = el.volume * s.energy;
                r.forces = nodalForces(el, s.stress);
            },
            [&](std::size_t k, const EnergyAndForces& r) {
                e += r.energy;
                scatterForces(elements_[k], r.forces, f);
            });
        return std::isnan(e) ? invalidEnergy : e;
    }

    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const override {
        forEachElementInOrder<Mat12>(
            elements_.size(),
            [&](std::size_t k, Mat12& stiffness) {
                const LinearTetElement& el = elements_[k];
                stiffness = scale * elementStiffness(el, evaluate(el, deformation(q, el), true).tangent);
            },
            [&](std::size_t k, const Mat12& stiffness) { addElementStiffness(elements_[k], stiffness, K); });
    }

    void addForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K, double scale) const override {
        forcesAndStiffness(q, f, K, scale);
    }

    double energyForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K,
                                   double scale) const override {
        const double e = forcesAndStiffness(q, f, K, scale);
        return std::isnan(e) ? invalidEnergy : e;
    }

    void published(const Configuration& q) override {
        std::vector<double>& out = d_vonMisesPerElement.edit(); // sized in init: no allocation
        for (std::size_t e = 0; e < elements_.size(); ++e)
            out[e] = vonMisesStress(elements_[e], deformation(q, elements_[e]));
    }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

    /// polar and large: the first element that is inverted or flat at q.
    std::string explainInvalid(const Configuration& q) const override {
        if (method_ == LinearTetrahedronMethod::Small || method_ == LinearTetrahedronMethod::Svd)
            return {};
        for (std::size_t e = 0; e < elements_.size(); ++e) {
            const double J = deformation(q, elements_[e]).determinant();
            if (J > 0)
                continue;
            std::string nodes;
            for (Index n : elements_[e].nodes)
                nodes += (nodes.empty() ? "" : " ") + std::to_string(n);
            return "tetrahedron " + std::to_string(e) + " (nodes " + nodes +
                   ") is inverted or flat, det F = " + text::formatDouble(J) + ": method " + d_method.value() +
                   " needs det F > 0 (TetrahedronFEMForceField method=\"svd\" handles inverted elements)";
        }
        return {};
    }

private:
    int dof(Index node) const { return dofIndex<Vec3Types>(state_->layout(), node); }

    void checkOptions() const {
        if (!d_youngModulus.isSet() || d_youngModulus.value().empty())
            throw ComponentError("set youngModulus (Pa): SOFA's default, 5000, is not assumed");
        if (!d_poissonRatio.isSet() || d_poissonRatio.value().empty())
            throw ComponentError("set poissonRatio: SOFA's default, 0.45, is not assumed");
        if (d_plasticMaxThreshold.value() != 0)
            throw ComponentError("plasticMaxThreshold=" + text::formatDouble(d_plasticMaxThreshold.value()) +
                                 " turns on SOFA's plasticity, which flexgraph does not provide: remove it or set 0");
        if (d_updateStiffnessMatrix.value() && method_ != LinearTetrahedronMethod::Small)
            throw ComponentError("updateStiffnessMatrix=true makes SOFA's force non-conservative (the "
                                 "strain-displacement matrix of the deformed element); flexgraph's element has an "
                                 "energy and accepts only false");
        if (d_computeVonMisesStress.value() == 1 && method_ == LinearTetrahedronMethod::Small)
            throw ComponentError("computeVonMisesStress=1 (corotated strain) needs a corotated method; with method "
                                 "small use 2 (Green strain), as SOFA requires");
    }

    void noteInertOptions(InitContext& ctx) const {
        for (const BaseData* field : std::initializer_list<const BaseData*>{
                 &d_computeGlobalMatrix, &d_updateStiffnessMatrix, &d_plasticYieldThreshold, &d_plasticCreep,
                 &d_gatherPt, &d_gatherBsize})
            if (field->isSet())
                ctx.diagnostics().notice(location(), path(),
                                         "'" + field->name() +
                                             "' is one of SOFA's options without effect here; "
                                             "accepted (see flexgraph doc " +
                                             tag() + ")");
    }

    /// The topology's tetrahedra; a RegularGridTopology without any is split as SOFA's
    /// TetrahedronFEMForceField splits it (six per cell, cells mirrored by parity:
    /// Hexa2TetraTopologicalMapping with swapping), each ordered to a positive volume.
    static std::vector<Tetrahedron> tetrahedraOf(const Topology& topology, const std::vector<Vec3>& rest) {
        if (!topology.tetrahedra().empty())
            return topology.tetrahedra();
        const auto* grid = dynamic_cast<const RegularGridTopology*>(&topology);
        if (grid == nullptr || grid->hexahedra().empty())
            throw ComponentError(topology.path() + " has no tetrahedra" +
                                 (topology.hexahedra().empty()
                                      ? std::string()
                                      : " (its hexahedra are split only on a RegularGridTopology, as SOFA does; "
                                        "use Hexa2TetraTopologicalMapping)"));
        const auto& n = grid->nodesPerAxis();
        const Index cx = n[0] - 1, cy = n[1] - 1;
        std::vector<Tetrahedron> out;
        out.reserve(6 * grid->hexahedra().size());
        for (std::size_t h = 0; h < grid->hexahedra().size(); ++h)
            for (Tetrahedron t : hexsplit::split(grid->hexahedra()[h],
                                                 hexsplit::swappingMirrors(h % cx, (h / cx) % cy, h / (cx * cy)))) {
                const auto at = [&](int a) {
                    return rest.at(t[a]);
                };
                if ((at(1) - at(0)).dot((at(2) - at(0)).cross(at(3) - at(0))) < 0)
                    std::swap(t[2], t[3]);
                out.push_back(t);
            }
        return out;
    }

    /// One value per element from a field holding one value or one per element.
    std::vector<double> perElement(const Data<std::vector<double>>& field, std::size_t count) const {
        const std::vector<double>& v = field.value();
        if (v.size() == count)
            return v;
        if (v.size() == 1)
            return std::vector<double>(count, v[0]);
        throw ComponentError(field.name() + " has " + std::to_string(v.size()) +
                             " values: give one, or one per tetrahedron (" + std::to_string(count) + ")");
    }

    /// Adds the forces and scale K; returns the energy (NaN where an element's is).
    double forcesAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K, double scale) const {
        double e = 0;
        forEachElementInOrder<ForcesAndStiffness>(
            elements_.size(),
            [&](std::size_t k, ForcesAndStiffness& r) {
                const LinearTetElement& el = elements_[k];
                const ElementState s = evaluate(el, deformation(q, el), true);
                r.energy = el.volume * s.energy;
                r.forces = nodalForces(el, s.stress);
                r.stiffness = scale * elementStiffness(el, s.tangent);
            },
            [&](std::size_t k, const ForcesAndStiffness& r) {
                e += r.energy;
                scatterForces(elements_[k], r.forces, f);
                addElementStiffness(elements_[k], r.stiffness, K);
            });
        return e;
    }

    ElementState evaluate(const LinearTetElement& el, const Mat3& F, bool withTangent) const {
        if (method_ == LinearTetrahedronMethod::Small) {
            const fem::SmallStrainElastic m{el.mu, el.lambda};
            return {m.energy(F), m.stress(F), withTangent ? m.tangent() : Mat9()};
        }
        const fem::CorotatedElastic m{el.mu, el.lambda, method_ == LinearTetrahedronMethod::Svd};
        const fem::CorotatedElastic::Evaluation r = m.evaluate(F, withTangent);
        return {r.energy, r.stress, r.tangent};
    }

    double vonMisesStress(const LinearTetElement& el, const Mat3& F) const {
        const Mat3 strain = vonMises_ == 1 ? fem::CorotatedElastic::corotatedStrain(F)
                                           : Mat3(0.5 * (F.transpose() * F - Mat3::Identity()));
        const Mat3 s = 2 * el.mu * strain + el.lambda * strain.trace() * Mat3::Identity();
        const double normal = (s(0, 0) - s(1, 1)) * (s(0, 0) - s(1, 1)) + (s(1, 1) - s(2, 2)) * (s(1, 1) - s(2, 2)) +
                              (s(2, 2) - s(0, 0)) * (s(2, 2) - s(0, 0));
        const double shear = s(0, 1) * s(0, 1) + s(1, 2) * s(1, 2) + s(2, 0) * s(2, 0);
        return std::sqrt(0.5 * normal + 3 * shear);
    }

    Mat3 deformation(const Configuration& q, const LinearTetElement& el) const {
        const Vec3 x0 = q.point(state_->layout(), el.nodes[0]);
        Mat3 ds;
        for (int a = 0; a < 3; ++a)
            ds.col(a) = q.point(state_->layout(), el.nodes[a + 1]) - x0;
        return ds * el.restInverse;
    }

    /// -V P Dm^-T: the forces on corners 1..3 (columns); corner 0 takes minus their sum.
    static Mat3 nodalForces(const LinearTetElement& el, const Mat3& P) {
        return -el.volume * P * el.restInverse.transpose();
    }

    void scatterForces(const LinearTetElement& el, const Mat3& h, DofVector& f) const {
        for (int a = 0; a < 3; ++a)
            f.segment<3>(dof(el.nodes[a + 1])) += h.col(a);
        f.segment<3>(dof(el.nodes[0])) -= h.rowwise().sum();
    }

    static Mat12 elementStiffness(const LinearTetElement& el, const Mat9& tangent) {
        return fem::elementStiffness(el.restInverse, tangent, el.volume);
    }

    /// Adds the (scaled) element stiffness, block by block.
    void addElementStiffness(const LinearTetElement& el, const Mat12& k, MatrixAccumulator& K) const {
        for (int a = 0; a < 4; ++a)
            for (int c = 0; c < 4; ++c)
                K.addBlock(dof(el.nodes[a]), dof(el.nodes[c]), k.block<3, 3>(3 * a, 3 * c));
    }

    const MechanicalState* state_ = nullptr;
    LinearTetrahedronMethod method_ = LinearTetrahedronMethod::Large;
    int vonMises_ = 0; ///< computeVonMisesStress, copied in init: evaluation reads no Data (ForceField.h)
    std::vector<LinearTetElement> elements_;
};

const bool registered =
    registerComponent<LinearTetrahedronFEMForceField<LinearTetrahedronDialect::TetrahedronFEM>>(
        {.tag = "TetrahedronFEMForceField",
         .description = "SOFA's linear tetrahedron: method small (linear elasticity), polar and svd (the exact "
                        "corotated energy; svd also for inverted elements), large (evaluated as polar); exact "
                        "energy, force and stiffness",
         .templateName = "Vec3d",
         .templateAliases = {"Vec3f"}}) &&
    registerComponent<LinearTetrahedronFEMForceField<LinearTetrahedronDialect::TetrahedralCorotational>>(
        {.tag = "TetrahedralCorotationalFEMForceField",
         .description = "SOFA's TetrahedralCorotationalFEMForceField: TetrahedronFEMForceField's element with its "
                        "methods small, large, polar",
         .templateName = "Vec3d",
         .templateAliases = {"Vec3f"}}) &&
    registerComponent<LinearTetrahedronFEMForceField<LinearTetrahedronDialect::FastTetrahedralCorotational>>(
        {.tag = "FastTetrahedralCorotationalForceField",
         .description = "SOFA's FastTetrahedralCorotationalForceField: TetrahedronFEMForceField's element with its "
                        "methods qr (default), polar, polar2, none",
         .templateName = "Vec3d",
         .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
