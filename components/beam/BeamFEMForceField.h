#pragma once
/// BeamFEMForceField<Rigid3d>: corotational 3D beams of round (optionally
/// hollow) section on the lines of a topology, SOFA's tag and fields
/// (radius, radiusInner, youngModulus, poissonRatio, listSegment). Each line
/// is a two-node element whose rest shape is the rest position of its frames
/// (a curved ring is stress-free at rest); large rotations are exact. Physics
/// and strain measures: BeamElement.h and docs/beam.md.
///
/// Differences from SOFA, on purpose: the energy is defined and the
/// stiffness is its exact symmetric Hessian (SOFA has no energy and uses the
/// linear element's matrix rotated by one node's frame); node frames may have
/// any orientation at rest (SOFA assumes their x axis lies along the beam);
/// `shearDeformation` adds Timoshenko shear (SOFA's shear areas are zero, so
/// the default, false, is SOFA's Euler-Bernoulli element). Units: Pa, m, N.
/// elementEnergyDensity (J/m) is each element's energy per rest length at the
/// positions last solved for (e.g. BeamTubeModel colorField="@beam.elementEnergyDensity").

#include <vector>

#include "components/beam/BeamElement.h"
#include "framework/core/Data.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/PublishListener.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

class BeamFEMForceField final : public ForceField, public PublishListener {
public:
    Data<double> d_youngModulus{this, "youngModulus", 0.0, "Young's modulus E (Pa); required",
                                rules::positive<double>()};
    Data<double> d_poissonRatio{this,
                                "poissonRatio",
                                0.49,
                                "Poisson's ratio nu, in (-1, 0.5); sets G = E / (2 (1 + nu)). Default 0.49, "
                                "as in SOFA",
                                {"in (-1, 0.5)", [](const double& nu) {
                                     return nu > -1 && nu < 0.5 ? std::string() : std::string("must be in (-1, 0.5)");
                                 }}};
    Data<double> d_radius{this, "radius", 0.0, "outer radius of the round section (m); required",
                          rules::positive<double>()};
    Data<double> d_radiusInner{this, "radiusInner", 0.0, "inner radius of a hollow section (m), < radius",
                               rules::nonNegative<double>()};
    Data<bool> d_shear{this, "shearDeformation", false,
                       "Timoshenko beam (shear-deformable, Cowper's shear coefficient of an annulus) when true; "
                       "Euler-Bernoulli when false, which is what SOFA's BeamFEMForceField computes"};
    Data<std::vector<Index>> d_listSegment{
        this, "listSegment", {}, "indices of the topology's lines that are beams; default: all"};
    Data<bool> d_useSymmetricAssembly{this, "useSymmetricAssembly", false,
                                      "SOFA's option; accepted, and without effect: the stiffness is always "
                                      "the symmetric Hessian of the energy"};
    Data<std::vector<double>> d_elementEnergyDensity{
        this,
        "elementEnergyDensity",
        {},
        "per beam element (in the order of the lines it uses), its energy per rest length (J/m) at the positions "
        "last solved for; e.g. BeamTubeModel colorField=\"@beam.elementEnergyDensity\"",
        {},
        BaseData::Kind::Output};
    Link<MechanicalState> l_state{this, "mstate", "the Rigid3d state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology",
                              "the topology whose lines are the beams; default: the one in this node or an ancestor",
                              "Topology"};

    void init(InitContext& ctx) override;
    void compileInto(SystemBuilder& builder) override;
    /// Refreshes elementEnergyDensity.
    void published(const Configuration& q) override;

    double energy(const Configuration& q) const override;
    void addForce(const Configuration& q, DofVector& f) const override;
    /// One kinematics evaluation per element for both.
    double energyAndForce(const Configuration& q, DofVector& f) const override;
    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const override;
    /// One element evaluation for both.
    void addForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K, double scale) const override;
    std::vector<const MechanicalState*> states() const override { return {state_}; }

    const std::vector<beam::Element>& elements() const { return elements_; }
    const beam::Section& section() const { return section_; }

private:
    void checkSection() const;
    /// The section's area and moments are positive normal numbers (no underflow, no overflow).
    void checkSectionProperties() const;
    std::vector<Edge> selectedLines(const Topology& topology) const;
    /// Writes scale times one element's Hessian into K.
    void addElementHessian(const beam::Element& el, const beam::Hessian& h, MatrixAccumulator& K, double scale) const;

    const MechanicalState* state_ = nullptr;
    beam::Section section_;
    std::vector<beam::Element> elements_;
};

} // namespace flexgraph
