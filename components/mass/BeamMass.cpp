/// BeamMass<Rigid3d>: the lumped mass of the beams of a BeamFEMForceField,
/// from a density and the beams' own section and rest lengths. Each element
/// of rest length L gives each of its two frames half of its mass,
/// rho A L / 2 (kg), and half of its section's rotary inertia,
/// rho L / 2 (J e1 e1^T + I (1 - e1 e1^T)) (kg m^2, e1 along the element, J = 2 I
/// the polar moment), the nodal rule for the rod's kinetic energy
/// 1/2 int rho A |v|^2 + w . (rho I_section w) ds. The weight is the
/// potential E = -sum m_i g . x_i (an external load). SOFA's UniformMass on
/// Rigid3d with totalMass takes an inertia of 1 m^2 per kg, far too large for a
/// thin rod; this component has no SOFA counterpart (BeamAdapter computes
/// its mass inside its force field). Units: kg/m^3, kg, kg m^2.

#include <cmath>

#include <Eigen/Eigenvalues>

#include "components/beam/BeamFEMForceField.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/StateComponent.h"

namespace flexgraph {

namespace {

class BeamMass final : public Mass {
public:
    Data<double> d_massDensity{this, "massDensity", 0.0, "density of the beam's material (kg/m^3); required",
                               rules::positive<double>()};
    Link<BeamFEMForceField> l_beam{this, "beam",
                                   "the BeamFEMForceField giving the section and the elements; default: the one "
                                   "in this node or an ancestor",
                                   "BeamFEMForceField"};

    void init(InitContext& ctx) override {
        if (!d_massDensity.isSet())
            throw ComponentError("massDensity is not set: give the beam material's density (kg/m^3)");
        const BeamFEMForceField& beam = resolveDependency(ctx, *this, l_beam, "beam force field");
        state_ = beam.states().front();
        const double rho = d_massDensity.value();
        const beam::Section& s = beam.section();
        mass_.assign(state_->size(), 0.0);
        inertia_.assign(state_->size(), Mat3::Zero());
        for (const beam::Element& e : beam.elements()) {
            const double half = 0.5 * e.restLength;
            // Section inertia in the element's rest frame (first axis along the beam).
            const Eigen::Vector3d diagonal(rho * s.polarMoment() * half, rho * s.secondMoment() * half,
                                           rho * s.secondMoment() * half);
            for (const auto& [node, offset] : {std::pair{e.a, e.offsetA}, std::pair{e.b, e.offsetB}}) {
                mass_[node] += rho * s.area() * half;
                inertia_[node] += offset * diagonal.asDiagonal() * offset.transpose(); // in the frame's body axes
            }
        }
        std::vector<bool> onBeam(mass_.size(), false);
        for (const beam::Element& e : beam.elements())
            onBeam[e.a] = onBeam[e.b] = true;
        for (int i = 0; i < state_->size(); ++i) {
            if (!onBeam[i])
                throw ComponentError("frame " + std::to_string(i) + " of " + state_->path() + " is on no beam of " +
                                     beam.path() + ", so it has no mass");
            // rho A L / 2 can underflow or overflow though each factor is valid.
            if (!std::isnormal(mass_[i]))
                throw ComponentError("frame " + std::to_string(i) + " of " + state_->path() + " gets the mass " +
                                     printValue(mass_[i]) + " kg (massDensity " + printValue(rho) +
                                     " kg/m^3 x section area " + printValue(s.area()) +
                                     " m^2 x half its beams' length), which is not a positive normal double");
        }
        gravity_ = node()->gravity();
    }

    double energy(const Configuration& q) const override {
        double e = 0;
        for (int i = 0; i < static_cast<int>(mass_.size()); ++i)
            e -= mass_[i] * gravity_.dot(q.frame(state_->layout(), static_cast<Index>(i)).center);
        return e;
    }

    void addForce(const Configuration&, DofVector& f) const override {
        for (int i = 0; i < static_cast<int>(mass_.size()); ++i)
            f.segment<3>(dofIndex<Rigid3Types>(state_->layout(), static_cast<Index>(i))) += mass_[i] * gravity_;
    }

    void addStiffness(const Configuration&, MatrixAccumulator&, double) const override {}

    void addMassMatrix(const Configuration& q, MatrixAccumulator& m, double scale) const override {
        for (int i = 0; i < static_cast<int>(mass_.size()); ++i) {
            const int d = dofIndex<Rigid3Types>(state_->layout(), static_cast<Index>(i));
            m.addBlock(d, d, scale * mass_[i] * Mat3::Identity());
            m.addBlock(d + 3, d + 3, scale * worldInertia(q, i));
        }
    }

    double kineticEnergy(const Configuration& q, const DofVector& v) const override {
        double e = 0;
        for (int i = 0; i < static_cast<int>(mass_.size()); ++i) {
            const int d = dofIndex<Rigid3Types>(state_->layout(), static_cast<Index>(i));
            const Vec3 w = v.segment<3>(d + 3);
            e += 0.5 * mass_[i] * v.segment<3>(d).squaredNorm() + 0.5 * w.dot(worldInertia(q, i) * w);
        }
        return e;
    }

    /// The gyroscopic torque -w x (I w) of each frame.
    void addInertialForce(const Configuration& q, const DofVector& v, DofVector& f) const override {
        for (int i = 0; i < static_cast<int>(mass_.size()); ++i) {
            const int d = dofIndex<Rigid3Types>(state_->layout(), static_cast<Index>(i)) + 3;
            const Vec3 w = v.segment<3>(d);
            f.segment<3>(d) -= w.cross(worldInertia(q, i) * w);
        }
    }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    Mat3 worldInertia(const Configuration& q, int i) const {
        const Mat3 r = q.frame(state_->layout(), static_cast<Index>(i)).orientation.toRotationMatrix();
        return r * inertia_[i] * r.transpose();
    }

    const MechanicalState* state_ = nullptr;
    std::vector<double> mass_;  ///< kg per frame
    std::vector<Mat3> inertia_; ///< body-frame rotary inertia per frame (kg m^2)
    Vec3 gravity_ = Vec3::Zero();
};

const bool registered = registerComponent<BeamMass>(
    {.tag = "BeamMass",
     .description = "Lumped mass and section rotary inertia of the beams of a BeamFEMForceField, from a density",
     .templateName = "Rigid3d"});

} // namespace
} // namespace flexgraph
