/// TetrahedronHyperelasticityFEMForceField<Vec3d> and
/// StandardTetrahedralFEMForceField<Vec3d> (SOFA's tags, materialName and
/// ParameterSet): linear tetrahedra of a hyperelastic material
/// (components/fem/material/, SOFA's parameter meanings). SOFA's two
/// components build the same material classes from the same ParameterSet
/// (copied as is into the material's parameter array), both default to
/// ArrudaBoyce, and both apply f = -V P grad N per corner (StandardTetrahedral
/// stores its stiffness per edge, the same Hessian); so one element serves
/// both tags. AnisotropyDirections is refused when set: the materials here
/// are isotropic (SOFA's ignore it too), and SOFA's anisotropic Costa,
/// VerondaWestman and Ogden are not provided.
///
/// Element e with rest edge matrix Dm = [X1-X0 X2-X0 X3-X0] and volume
/// V = det(Dm) / 6 has F = Ds Dm^-1 (Ds the same edges now), J = det F, and
/// one of three formulations (`formulation`):
///   displacement   E = sum_e V W(F), the material as is (SOFA's meaning);
///   mixed          P1/P0 u/p: E = sum_e V [W(Fbar) + kappa/2 (J - 1)^2], the
///                  element pressure p_e = kappa (J - 1) condensed exactly
///                  (MixedElement.h holds the uncondensed functional);
///   nodalPressure  averaged nodal pressure (Bonet and Burton 1998), free of
///                  volumetric locking: E = sum_e V W(Fbar) +
///                  sum_n Vbar_n kappa/2 (Jbar_n - 1)^2, Vbar_n = sum_{e∋n} V_e/4,
///                  Jbar_n = sum_{e∋n} (J_e V_e / 4) / Vbar_n (NodePatches.h).
/// W(Fbar), Fbar = J^-1/3 F, is the material's isochoric part
/// (material/Isochoric.h) and kappa its small-strain bulk modulus (Pa).
/// Each has force -dE/dx and its exact Hessian: per element V B^T A B, with
/// B = dvec(F)/dx (9 x 12) and A = dP/dF; mixed adds p d2J/dF2 + kappa dJ dJ^T
/// to A, nodalPressure adds pbar_e d2J/dF2 (pbar_e its corners' mean nodal
/// pressure) and, per node, kappa / Vbar_n w_n w_n^T over the patch, w_n the
/// gradient of sum_{e∋n} v_e / 4 (v_e the current volume).
/// An element with det F <= 0 makes the energy infinite in every formulation,
/// so line searches back off from inversion. projectToPSD clamps each
/// element's 12 x 12 stiffness to positive semi-definite (the nodal terms
/// already are), for robust Newton steps far from equilibrium; the energy and
/// force stay exact. elementPressure (Pa) is each element's mean Cauchy
/// stress tr(sigma)/3 at the configuration last published to the state, and
/// elementEnergyDensity (J/m^3) its share of E per rest volume: W(F) in
/// displacement form, W(Fbar) + U(J) mixed, W(Fbar) + the mean of U(Jbar_n)
/// over its corners nodalPressure, so that sum_e V_e w_e = E in each.

#include <array>
#include <cmath>
#include <stdexcept>
#include <variant>

#include <Eigen/Eigenvalues>

#include "components/fem/MixedElement.h"
#include "components/fem/NodePatches.h"
#include "components/fem/RestTetrahedron.h"
#include "components/fem/material/HyperelasticMaterial.h"
#include "components/fem/material/Isochoric.h"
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

using fem::Mat12;
using fem::Mat9;
using fem::Mat9x12;

struct TetElement {
    std::array<Index, 4> nodes;
    Mat3 restInverse; ///< Dm^-1
    double volume;    ///< V (m^3)
};

enum class Formulation { Displacement, Mixed, NodalPressure };

/// The current volume det(Ds)/6 (m^3) of a tetrahedron and its gradient with
/// respect to its four corners (m^2).
struct CurrentVolume {
    double volume;
    std::array<Vec3, 4> gradient;
};

class TetrahedronHyperelasticityFEMForceField final : public ForceField, public PublishListener {
public:
    Data<std::string> d_materialName{
        this, "materialName", "ArrudaBoyce",
        "ArrudaBoyce [mu k0] (SOFA's default: five-term eight-chain series, N = 8, + k0/2 ln^2 J; small-strain "
        "shear modulus 1.0851 mu), NeoHookean [mu lambda], MooneyRivlin [c1 c2 k0] (W = c1 (J^-2/3 I1 - 3) + "
        "c2 (J^-4/3 I2 - 3) + k0/2 ln^2 J, the energy SOFA's stress and tangent imply) or StVenantKirchhoff "
        "[mu lambda]; SOFA's Costa, VerondaWestman, Ogden and StableNeoHookean are not provided",
        rules::oneOf({"ArrudaBoyce", "NeoHookean", "MooneyRivlin", "StVenantKirchhoff"})};
    Data<std::vector<double>> d_parameters{this, "ParameterSet", {}, "the material's parameters (Pa), SOFA's order"};
    Data<std::vector<Vec3>> d_anisotropy{this,
                                         "AnisotropyDirections",
                                         {},
                                         "SOFA's fibre directions of anisotropic materials: refused when set, as "
                                         "every material here is isotropic"};
    Data<std::string> d_formulation{
        this, "formulation", "displacement",
        "displacement: the material's W(F) as is (SOFA); mixed: P1/P0 u/p, W(J^-1/3 F) + per-element pressure "
        "p = kappa (J - 1), condensed exactly; nodalPressure: W(J^-1/3 F) + averaged nodal volume ratio "
        "(Bonet-Burton), free of volumetric locking on tetrahedra. kappa: the material's bulk modulus "
        "(MooneyRivlin k0, otherwise lambda + 2 mu / 3)",
        rules::oneOf({"displacement", "mixed", "nodalPressure"})};
    Data<bool> d_projectToPSD{this, "projectToPSD", false,
                              "clamp each element stiffness' negative eigenvalues to zero (Newton far from "
                              "equilibrium); energy and force stay exact"};
    Data<std::vector<double>> d_elementPressure{this,
                                                "elementPressure",
                                                {},
                                                "per tetrahedron, the mean Cauchy stress tr(sigma)/3 (Pa, positive "
                                                "in tension) at the positions last solved for: mixed, its pressure "
                                                "unknown; nodalPressure, its corners' mean nodal pressure",
                                                {},
                                                BaseData::Kind::Output};
    Data<std::vector<double>> d_elementEnergyDensity{
        this,
        "elementEnergyDensity",
        {},
        "per tetrahedron, its strain energy per rest volume (J/m^3) at the positions last solved for (the sum over "
        "the elements of volume times density is the energy); e.g. OglModel colorField=\"@fem.elementEnergyDensity\"",
        {},
        BaseData::Kind::Output};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology", "the tetrahedra; default: the topology in this node or an ancestor",
                              "Topology"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Vec3Types>(ctx, *this, l_state);
        const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        if (!d_anisotropy.value().empty())
            throw ComponentError("AnisotropyDirections is set, but " + d_materialName.value() +
                                 " is isotropic (SOFA ignores the directions for it; its anisotropic materials are "
                                 "not provided): remove AnisotropyDirections");
        try {
            material_ = fem::makeHyperelasticMaterial(d_materialName.value(), d_parameters.value());
        } catch (const std::invalid_argument& e) {
            throw ComponentError(e.what());
        }
        kappa_ = std::visit([](const auto& m) { return m.bulkModulus(); }, material_);
        projectToPSD_ = d_projectToPSD.value();
        const std::string& f = d_formulation.value();
        formulation_ = f == "mixed"           ? Formulation::Mixed
                       : f == "nodalPressure" ? Formulation::NodalPressure
                                              : Formulation::Displacement;
        const std::vector<Vec3> rest = state_->restCenters();
        elements_.clear();
        for (std::size_t e = 0; e < topology.tetrahedra().size(); ++e)
            elements_.push_back(restElement(topology.tetrahedra()[e], e, rest));
        if (elements_.empty())
            throw ComponentError(topology.path() + " has no tetrahedra");
        if (formulation_ == Formulation::NodalPressure)
            buildPatches();
        d_elementPressure.setValue(std::vector<double>(elements_.size(), 0.0));
        d_elementEnergyDensity.setValue(std::vector<double>(elements_.size(), 0.0));
    }

    void compileInto(SystemBuilder& builder) override {
        ForceField::compileInto(builder);
        builder.addPublishListener(*this); // elementPressure and elementEnergyDensity follow the solved positions
    }

    double energy(const Configuration& q) const override {
        return std::visit(
            [&](const auto& material) {
                double e = 0;
                if (formulation_ == Formulation::Displacement) {
                    for (const TetElement& el : elements_)
                        e += el.volume * material.energy(deformation(q, el));
                } else {
                    const auto iso = fem::isochoric(material);
                    for (const TetElement& el : elements_) {
                        const Mat3 F = deformation(q, el);
                        e += el.volume * iso.energy(F);
                        if (formulation_ == Formulation::Mixed)
                            e += el.volume * volumetric(F.determinant());
                    }
                    if (formulation_ == Formulation::NodalPressure)
                        e += nodalVolumetricEnergy(q);
                }
                return std::isnan(e) ? invalidEnergy : e;
            },
            material_);
    }

    void addForce(const Configuration& q, DofVector& f) const override {
        std::visit(
            [&](const auto& material) {
                if (formulation_ == Formulation::Displacement) {
                    for (const TetElement& el : elements_)
                        scatterStress(el, material.stress(deformation(q, el)), f);
                    return;
                }
                const auto iso = fem::isochoric(material);
                for (const TetElement& el : elements_) {
                    const Mat3 F = deformation(q, el);
                    Mat3 P = iso.stress(F);
                    if (formulation_ == Formulation::Mixed) {
                        const double J = F.determinant();
                        P += kappa_ * (J - 1) * J * F.inverse().transpose();
                    }
                    scatterStress(el, P, f);
                }
                if (formulation_ == Formulation::NodalPressure)
                    addNodalVolumetricForce(q, f);
            },
            material_);
    }

    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const override {
        std::visit(
            [&](const auto& material) {
                const auto iso = fem::isochoric(material);
                switch (formulation_) {
                case Formulation::Displacement:
                    addElementStiffness(q, K, scale, [&](std::size_t, const Mat3& F) { return material.tangent(F); });
                    break;
                case Formulation::Mixed:
                    addElementStiffness(q, K, scale, [&](std::size_t, const Mat3& F) {
                        const double J = F.determinant();
                        const Mat3 G = F.inverse().transpose();
                        const auto g = fem::vec(G);
                        Mat9 A = iso.tangent(F) + kappa_ * (J - 1) * fem::jacobianHessian(F);
                        A.noalias() += (kappa_ * J * J) * g * g.transpose();
                        return A;
                    });
                    break;
                case Formulation::NodalPressure:
                    addElementStiffness(q, K, scale, [&](std::size_t e, const Mat3& F) {
                        return Mat9(iso.tangent(F) + cornerPressure(q, e) * fem::jacobianHessian(F));
                    });
                    addNodalVolumetricStiffness(q, K, scale);
                    break;
                }
            },
            material_);
    }

    void published(const Configuration& q) override {
        std::vector<double>& out = d_elementPressure.edit(); // sized in init: no allocation
        std::vector<double>& density = d_elementEnergyDensity.edit();
        std::visit(
            [&](const auto& material) {
                const auto iso = fem::isochoric(material);
                for (std::size_t e = 0; e < elements_.size(); ++e) {
                    const Mat3 F = deformation(q, elements_[e]);
                    const double J = F.determinant();
                    if (formulation_ == Formulation::Mixed) {
                        out[e] = kappa_ * (J - 1);
                        density[e] = iso.energy(F) + volumetric(J);
                    } else if (formulation_ == Formulation::NodalPressure) {
                        out[e] = cornerPressure(q, e);
                        density[e] = iso.energy(F) + cornerVolumetricEnergy(q, e);
                    } else { // tr(P F^T) / (3 J)
                        out[e] = F.cwiseProduct(material.stress(F)).sum() / (3 * J);
                        density[e] = material.energy(F);
                    }
                }
            },
            material_);
    }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

    /// The first element that is inverted or flat at q (det F <= 0), or whose
    /// energy density is not finite.
    std::string explainInvalid(const Configuration& q) const override {
        for (std::size_t e = 0; e < elements_.size(); ++e) {
            const TetElement& el = elements_[e];
            const Mat3 F = deformation(q, el);
            const double J = F.determinant();
            const bool finite = std::visit([&](const auto& m) { return std::isfinite(m.energy(F)); }, material_);
            if (J > 0 && finite)
                continue;
            std::string nodes;
            for (Index n : el.nodes)
                nodes += (nodes.empty() ? "" : " ") + std::to_string(n);
            return "tetrahedron " + std::to_string(e) + " (nodes " + nodes + ") is " +
                   (J > 0 ? "outside the material's range" : "inverted or flat") + ", det F = " + text::formatDouble(J);
        }
        return {};
    }

private:
    int dof(Index node) const { return dofIndex<Vec3Types>(state_->layout(), node); }

    /// U(J) = kappa/2 (J - 1)^2 (J/m^3): the volumetric energy of mixed and nodalPressure.
    double volumetric(double J) const { return 0.5 * kappa_ * (J - 1) * (J - 1); }

    Mat3 deformation(const Configuration& q, const TetElement& el) const {
        const Vec3 x0 = q.point(state_->layout(), el.nodes[0]);
        Mat3 ds;
        for (int a = 0; a < 3; ++a)
            ds.col(a) = q.point(state_->layout(), el.nodes[a + 1]) - x0;
        return ds * el.restInverse;
    }

    /// f -= V P Dm^-T on corners 1..3 (columns), and minus their sum on corner 0.
    void scatterStress(const TetElement& el, const Mat3& P, DofVector& f) const {
        const Mat3 h = -el.volume * P * el.restInverse.transpose();
        for (int a = 0; a < 3; ++a)
            f.segment<3>(dof(el.nodes[a + 1])) += h.col(a);
        f.segment<3>(dof(el.nodes[0])) -= h.rowwise().sum();
    }

    /// K += scale V B^T A B per element, A = tangentOf(element index, F).
    /// Elements are evaluated on the worker threads and added here in
    /// element order (OrderedElementLoop.h): tangentOf must be pure.
    template <class TangentOf>
    void addElementStiffness(const Configuration& q, MatrixAccumulator& K, double scale, TangentOf tangentOf) const {
        forEachElementInOrder<Mat12>(
            elements_.size(),
            [&](std::size_t e, Mat12& k) {
                const TetElement& el = elements_[e];
                k = fem::elementStiffness(el.restInverse, tangentOf(e, deformation(q, el)), el.volume);
                if (projectToPSD_)
                    k = positivePart(k);
            },
            [&](std::size_t e, const Mat12& k) {
                const TetElement& el = elements_[e];
                for (int a = 0; a < 4; ++a)
                    for (int c = 0; c < 4; ++c)
                        K.addBlock(dof(el.nodes[a]), dof(el.nodes[c]), scale * k.block<3, 3>(3 * a, 3 * c));
            });
    }

    static Mat12 positivePart(const Mat12& k) {
        const Eigen::SelfAdjointEigenSolver<Mat12> eigen(k);
        const Eigen::Matrix<double, 12, 1> clamped = eigen.eigenvalues().cwiseMax(0.0);
        return eigen.eigenvectors() * clamped.asDiagonal() * eigen.eigenvectors().transpose();
    }

    // nodalPressure: the nodal volumetric energy sum_n Vbar_n U(Jbar_n).

    CurrentVolume currentVolume(const Configuration& q, int e) const {
        const TetElement& el = elements_[e];
        const Vec3 x0 = q.point(state_->layout(), el.nodes[0]);
        const Vec3 d1 = q.point(state_->layout(), el.nodes[1]) - x0;
        const Vec3 d2 = q.point(state_->layout(), el.nodes[2]) - x0;
        const Vec3 d3 = q.point(state_->layout(), el.nodes[3]) - x0;
        CurrentVolume v;
        v.gradient[1] = d2.cross(d3) / 6;
        v.gradient[2] = d3.cross(d1) / 6;
        v.gradient[3] = d1.cross(d2) / 6;
        v.gradient[0] = -(v.gradient[1] + v.gradient[2] + v.gradient[3]);
        v.volume = d1.dot(v.gradient[1]);
        return v;
    }

    /// Jbar_n: the current over the rest nodal volume of node n (with Vbar_n > 0).
    double nodalJacobian(const Configuration& q, int n) const {
        double v = 0;
        for (int e : patches_.elements(n))
            v += currentVolume(q, e).volume / 4;
        return v / patches_.restVolume(n);
    }

    /// pbar_e = the mean of kappa (Jbar_n - 1) over element e's corners (Pa).
    double cornerPressure(const Configuration& q, std::size_t e) const {
        double p = 0;
        for (Index n : elements_[e].nodes)
            p += kappa_ * (nodalJacobian(q, static_cast<int>(n)) - 1) / 4;
        return p;
    }

    /// The mean of U(Jbar_n) over element e's corners (J/m^3): its share of the nodal energy per volume,
    /// as node n's energy Vbar_n U(Jbar_n) is split over its elements by V_e / 4.
    double cornerVolumetricEnergy(const Configuration& q, std::size_t e) const {
        double u = 0;
        for (Index n : elements_[e].nodes)
            u += volumetric(nodalJacobian(q, static_cast<int>(n))) / 4;
        return u;
    }

    double nodalVolumetricEnergy(const Configuration& q) const {
        double e = 0;
        for (int n = 0; n < patches_.nodeCount(); ++n)
            if (patches_.restVolume(n) > 0)
                e += patches_.restVolume(n) * volumetric(nodalJacobian(q, n));
        return e;
    }

    /// f -= sum_n kappa (Jbar_n - 1) w_n, w_n = sum_{e∋n} dv_e/dx / 4.
    void addNodalVolumetricForce(const Configuration& q, DofVector& f) const {
        for (int n = 0; n < patches_.nodeCount(); ++n) {
            if (!(patches_.restVolume(n) > 0))
                continue;
            const double p = kappa_ * (nodalJacobian(q, n) - 1);
            for (int e : patches_.elements(n)) {
                const CurrentVolume v = currentVolume(q, e);
                for (int a = 0; a < 4; ++a)
                    f.segment<3>(dof(elements_[e].nodes[a])) -= (p / 4) * v.gradient[a];
            }
        }
    }

    /// K += scale sum_n kappa / Vbar_n w_n w_n^T (the pbar_e d2v_e part is in the element loop).
    void addNodalVolumetricStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const {
        std::array<Vec3, fem::NodePatches::maxPatchNodes> w;
        for (int n = 0; n < patches_.nodeCount(); ++n) {
            if (!(patches_.restVolume(n) > 0))
                continue;
            const auto nodes = patches_.nodes(n);
            const auto slots = patches_.slots(n);
            const auto around = patches_.elements(n);
            for (std::size_t k = 0; k < nodes.size(); ++k)
                w[k].setZero();
            for (std::size_t k = 0; k < around.size(); ++k) {
                const CurrentVolume v = currentVolume(q, around[k]);
                for (int a = 0; a < 4; ++a)
                    w[slots[4 * k + a]] += v.gradient[a] / 4;
            }
            const double c = scale * kappa_ / patches_.restVolume(n);
            for (std::size_t i = 0; i < nodes.size(); ++i)
                for (std::size_t j = 0; j < nodes.size(); ++j)
                    K.addBlock(dof(nodes[i]), dof(nodes[j]), c * w[i] * w[j].transpose());
        }
    }

    void buildPatches() {
        std::vector<std::array<Index, 4>> corners;
        std::vector<double> volumes;
        for (const TetElement& el : elements_) {
            corners.push_back(el.nodes);
            volumes.push_back(el.volume);
        }
        patches_.build(corners, volumes, state_->size());
    }

    TetElement restElement(const Tetrahedron& t, std::size_t index, const std::vector<Vec3>& rest) const {
        const Mat3 dm = fem::restEdges(t, index, rest, state_->path());
        return {{t[0], t[1], t[2], t[3]}, dm.inverse(), dm.determinant() / 6};
    }

    const MechanicalState* state_ = nullptr;
    fem::HyperelasticMaterial material_;
    Formulation formulation_ = Formulation::Displacement;
    double kappa_ = 0;          ///< the material's bulk modulus (Pa)
    bool projectToPSD_ = false; ///< projectToPSD, copied in init: evaluation reads no Data (ForceField.h)
    std::vector<TetElement> elements_;
    fem::NodePatches patches_; ///< nodalPressure only
};

const bool registered =
    registerComponent<TetrahedronHyperelasticityFEMForceField>(
        {.tag = "TetrahedronHyperelasticityFEMForceField",
         .description = "Hyperelastic linear tetrahedra: ArrudaBoyce, NeoHookean, MooneyRivlin or StVenantKirchhoff "
                        "with SOFA's ParameterSet, in displacement, mixed u/p or nodal-pressure form; exact energy, "
                        "force and stiffness",
         .templateName = "Vec3d",
         .templateAliases = {"Vec3f"}}) &&
    registerComponent<TetrahedronHyperelasticityFEMForceField>(
        {.tag = "StandardTetrahedralFEMForceField",
         .description = "SOFA's StandardTetrahedralFEMForceField: TetrahedronHyperelasticityFEMForceField's element "
                        "(same materials, ParameterSet and default ArrudaBoyce)",
         .templateName = "Vec3d",
         .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
