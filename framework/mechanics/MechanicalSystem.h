#pragma once
/// The compiled, flat form of the part of a scene that one ODE solver
/// advances: its states at their offsets in q and in the DOF vectors, and flat
/// lists of the force fields, masses and projective constraints acting on
/// them. Solvers loop over these lists; they never walk the graph.
///
/// The system is the model (what acts on what); the configuration and DOF
/// vectors are the data. Operations below take the data explicitly.

#include <cstdint>
#include <string>
#include <vector>

#include "framework/linalg/MatrixAccumulator.h"
#include "framework/mechanics/Configuration.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/ProjectiveConstraint.h"
#include "framework/mechanics/StepDependent.h"
#include "framework/mechanics/TimeDependent.h"

namespace flexgraph {

class OdeSolver;

class MechanicalSystem {
public:
    OdeSolver* solver = nullptr;
    std::vector<MechanicalState*> states;
    std::vector<const ForceField*> forceFields; ///< every energy term, masses included
    std::vector<const Mass*> masses;
    std::vector<const ProjectiveConstraint*> constraints;
    std::vector<TimeDependent*> timeDependent; ///< told the time before each solve
    std::vector<StepDependent*> stepDependent; ///< told each dynamic step's start (StepDependent.h)

    /// Sets the time (s) the next solve is for on every time-dependent part.
    void setTime(double t) const;
    /// Tells every step-dependent part that a step from q0 over h (s) begins.
    void beginStep(const Configuration& q0, double h) const;

    /// Assigns each state its offsets and builds the fixed-DOF mask.
    void finalize();

    int coordCount() const { return coordCount_; }
    int dofCount() const { return dofCount_; }
    const std::vector<std::uint8_t>& fixedDofs() const { return fixedDofs_; }
    int freeDofCount() const;

    /// The states' current values (their Data fields) into q and v, and back.
    void gather(Configuration& q, DofVector& v) const;
    void publish(const Configuration& q, const DofVector& v) const;
    void restConfiguration(Configuration& q) const;

    /// out = q (+) alpha * dx: displacements add, rotations are left-multiplied by exp.
    void retract(const Configuration& q, const DofVector& dx, double alpha, Configuration& out) const;
    /// The per-DOF difference a (-) b: displacements, and world-frame rotation
    /// vectors log(Ra Rb^T) on rigid frames. `jacobians`, if given, receives for
    /// each rigid frame the inverse left Jacobian at that rotation vector.
    void difference(const Configuration& a, const Configuration& b, DofVector& d,
                    std::vector<Mat3>* jacobians = nullptr) const;

    /// Potential energy: internal terms plus loadFactor times external loads.
    double potentialEnergy(const Configuration& q, double loadFactor = 1.0) const;
    void addForce(const Configuration& q, DofVector& f, double loadFactor = 1.0) const;
    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale, double loadFactor = 1.0) const;
    void addDamping(const Configuration& q, MatrixAccumulator& C, double scale) const;
    bool hasDamping() const;
    void addMassMatrix(const Configuration& q, MatrixAccumulator& M, double scale) const;
    double kineticEnergy(const Configuration& q, const DofVector& v) const;
    void addInertialForce(const Configuration& q, const DofVector& v, DofVector& f) const;

    /// Zeroes the fixed DOFs of a DOF vector.
    void projectToFree(DofVector& v) const;

    /// "/root/chain/dofs point 4, z" for a global DOF index.
    std::string describeDof(int dof) const;
    const MechanicalState* stateOfDof(int dof) const;

private:
    int coordCount_ = 0;
    int dofCount_ = 0;
    std::vector<std::uint8_t> fixedDofs_;
};

} // namespace flexgraph
