#pragma once
/// The compiled, flat form of the part of a scene that one ODE solver
/// advances: its states at their offsets in q and in the DOF vectors, and flat
/// lists of the force fields, masses and projective constraints acting on
/// them. Solvers loop over these lists; they never walk the graph.
///
/// The system is the model (what acts on what); the configuration and DOF
/// vectors are the data. Operations below take the data explicitly.
///
/// The unknowns are the independent states' DOFs. States that are outputs of
/// mappings (Mapping.h) are not unknowns: finalize moves them from `states`
/// to the mapped space, and lists each force field and mass acting on them
/// through an adapter (MappedForceField.h) that evaluates it at phi(q) and
/// pulls its results back, so that every list below acts on independent DOFs.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "framework/linalg/MatrixAccumulator.h"
#include "framework/mechanics/Configuration.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/MappedSpace.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/ProjectiveConstraint.h"
#include "framework/mechanics/PublishListener.h"
#include "framework/mechanics/StepDependent.h"
#include "framework/mechanics/StepLimiter.h"
#include "framework/mechanics/TimeDependent.h"

namespace flexgraph {

class OdeSolver;
class ConstraintCorrection;

class MechanicalSystem {
public:
    OdeSolver* solver = nullptr;
    /// SOFA's Lagrangian route (ConstraintCorrection.h): one for the whole
    /// system, or one per independent state (the uncoupled ones).
    std::vector<ConstraintCorrection*> corrections;
    std::vector<MechanicalState*> states;       ///< independent states (after finalize)
    std::vector<Mapping*> mappings;             ///< every mapping whose input this system animates
    std::vector<const ForceField*> forceFields; ///< every energy term, masses included
    std::vector<const Mass*> masses;
    std::vector<ProjectiveConstraint*> constraints;
    std::vector<TimeDependent*> timeDependent;      ///< told the time before each solve
    std::vector<StepDependent*> stepDependent;      ///< told each dynamic step's start (StepDependent.h)
    std::vector<PublishListener*> publishListeners; ///< told each published configuration (PublishListener.h)
    std::vector<const StepLimiter*> stepLimiters;   ///< bound each step's length (StepLimiter.h)

    /// Sets the time (s) the next solve is for on every time-dependent part,
    /// and rebuilds the DOF map when a constraint switched.
    void setTime(double t);
    /// Tells every step-dependent part that a step from q0 over h (s) begins.
    void beginStep(const Configuration& q0, double h) const;

    /// Separates the mapped states, assigns each state its offsets, compiles
    /// the mapped space, lists mapped force fields through adapters and
    /// builds the DOF map. Throws SceneError on a mapping or constraint the
    /// system cannot take.
    void finalize();
    const MappedSpace& mappedSpace() const { return mappedSpace_; }
    /// The mapped states and visual models from (q, v) (publish does it too).
    void publishMapped(const Configuration& q, const DofVector& v) const { mappedSpace_.publish(q, v); }

    int coordCount() const { return coordCount_; }
    int dofCount() const { return dofCount_; }
    /// Which DOFs are free, fixed or slaves. Its coefficients are those of the
    /// last configuration given to reduce, expand or linearizeConstraints.
    const DofMap& dofMap() const { return dofMap_; }
    /// 1 for every DOF that is not free (fixed or slave).
    const std::vector<std::uint8_t>& fixedDofs() const { return dofMap_.notFreeMask(); }
    int freeDofCount() const { return dofMap_.freeCount(); }

    /// The states' current values (their Data fields) into q and v, and back.
    void gather(Configuration& q, DofVector& v) const;
    /// publish also tells every PublishListener.
    void publish(const Configuration& q, const DofVector& v) const;
    void restConfiguration(Configuration& q) const;

    /// out = q (+) alpha * dx: displacements add, rotations are left-multiplied by exp.
    void retract(const Configuration& q, const DofVector& dx, double alpha, Configuration& out) const;
    /// The per-DOF difference a (-) b: displacements, and world-frame rotation
    /// vectors log(Ra Rb^T) on rigid frames. `jacobians`, if given, receives for
    /// each rigid frame the inverse left Jacobian at that rotation vector.
    void difference(const Configuration& a, const Configuration& b, DofVector& d,
                    std::vector<Mat3>* jacobians = nullptr) const;

    /// The largest step length alpha' <= alpha such that moving from q to
    /// retract(q, dx, alpha') is safe for every step limiter (no surface
    /// passes through another, StepLimiter.h); alpha when there is none.
    double safeStepLength(const Configuration& q, const DofVector& dx, double alpha) const;

    /// Potential energy: internal terms plus loadFactor times external loads.
    double potentialEnergy(const Configuration& q, double loadFactor = 1.0) const;
    void addForce(const Configuration& q, DofVector& f, double loadFactor = 1.0) const;
    /// potentialEnergy(q) and addForce(q, f) in one pass over the force fields
    /// (ForceField::energyAndForce), load factor 1. f is unspecified when the
    /// energy is infinite.
    double energyAndForce(const Configuration& q, DofVector& f) const;
    /// addForce(q, f) and addStiffness(q, K, scale) in one pass over the force
    /// fields (ForceField::addForceAndStiffness), load factor 1.
    void addForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K, double scale) const;
    /// energyAndForce(q, f) and the stiffness in one pass over the force
    /// fields (ForceField::energyForceAndStiffness), load factor 1.
    double energyForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K, double scale) const;
    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale, double loadFactor = 1.0) const;
    void addDamping(const Configuration& q, MatrixAccumulator& C, double scale) const;
    bool hasDamping() const;
    void addMassMatrix(const Configuration& q, MatrixAccumulator& M, double scale) const;
    double kineticEnergy(const Configuration& q, const DofVector& v) const;
    void addInertialForce(const Configuration& q, const DofVector& v, DofVector& f) const;

    // Constraints by elimination (see DofMap.h). The linearisation is
    // refreshed at q by each call that takes q.

    /// Evaluates the slave terms' coefficients at q.
    void linearizeConstraints(const Configuration& q) const;
    /// g <- P^T g at q, for forces and gradients: slave entries go to their
    /// masters; fixed and slave entries end zero.
    void reduce(const Configuration& q, DofVector& g) const;
    /// dx <- P dx at q, for increments: slaves follow their masters, fixed DOFs are zero.
    void expand(const Configuration& q, DofVector& dx) const;
    /// Zeroes the fixed DOFs of a DOF vector (velocities).
    void zeroFixed(DofVector& v) const;
    /// Moves the slave coordinates onto their constraint: x_s = r(x_m).
    void enforceConstraints(Configuration& q) const;
    /// The constraints' map curvature (see ProjectiveConstraint::addMapStiffness).
    void addMapStiffness(const Configuration& q, const DofVector& gradient, MatrixAccumulator& H) const;
    /// Tells the constraints the converged full gradient (their reactions).
    void recordReactions(const Configuration& q, const DofVector& gradient) const;

    /// Why the potential energy at q is not finite, from each force field that
    /// can tell ("/root/fem: element 12 ... is inverted"); "" if none can.
    std::string explainInvalidEnergy(const Configuration& q) const;

    /// "/root/chain/dofs point 4, z" for a global DOF index.
    std::string describeDof(int dof) const;
    const MechanicalState* stateOfDof(int dof) const;

private:
    int coordCount_ = 0;
    int dofCount_ = 0;
    void rebuildDofMap();
    void separateMappedStates();
    void mapComponents();
    bool actsOnMappedState(const ProjectiveConstraint& c) const;
    void declareThroughMappings(ProjectiveConstraint& c);

    MappedSpace mappedSpace_;
    std::vector<std::unique_ptr<ForceField>> adapters_; ///< force fields and masses on mapped states, as seen from q
    std::vector<std::vector<int>> limiterChains_;       ///< per step limiter, the mappings it reads through
    std::vector<std::vector<int>> stepDependentChains_; ///< per step-dependent part, likewise
    mutable Configuration stepEnd_, stepStartExtended_; ///< safeStepLength's buffers (sized once)

    /// Roles and masters are the model; the coefficients are a linearisation
    /// at the last configuration given, refreshed before every use.
    mutable DofMap dofMap_;
    std::vector<std::uint64_t> constraintVersions_;
};

} // namespace flexgraph
