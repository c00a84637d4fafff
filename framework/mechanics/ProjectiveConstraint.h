#pragma once
/// A constraint imposed by elimination (SOFA's projective constraints): it
/// removes DOFs from the solve. Two kinds, declared through the DofMap:
///   fixed DOFs keep their value (FixedProjectiveConstraint);
///   slave DOFs follow other DOFs through a kinematic map x_s = r(x_m), the
///   Dirichlet condition of a grasp (GraspConstraint; the paper's Eq. (9)).
/// A constraint with slaves implements the four slave hooks below; the
/// solvers call them through MechanicalSystem.

#include <cstdint>
#include <vector>

#include "framework/core/Component.h"
#include "framework/linalg/MatrixAccumulator.h"
#include "framework/mechanics/Configuration.h"
#include "framework/mechanics/DofMap.h"

namespace flexgraph {

class MechanicalState;

class ProjectiveConstraint : public Component {
public:
    /// The states whose DOFs this constraint declares or reads.
    virtual std::vector<const MechanicalState*> states() const = 0;

    /// Declares the DOFs this constraint fixes (map.fix) or slaves
    /// (map.makeSlave), in a fixed order.
    virtual void declareDofs(DofMap& map) = 0;
    /// Changes whenever the set of DOFs declareDofs would declare changes (a
    /// grasp switched on or off); the system then rebuilds its map.
    virtual std::uint64_t structureVersion() const { return 0; }

    /// Writes the slave terms' coefficients, the linearisation of r at q.
    virtual void updateCoefficients(const Configuration& q, DofMap& map) const { (void)q, (void)map; }
    /// Sets the slave coordinates of q from their masters: x_s = r(x_m).
    virtual void enforce(Configuration& q) const { (void)q; }
    /// Adds the curvature of r weighted by the slaves' gradient,
    /// sum_s g_s . d2 r_s / dx_m2, to the masters' block of the Hessian.
    virtual void addMapStiffness(const Configuration& q, const DofVector& gradient, MatrixAccumulator& H) const {
        (void)q, (void)gradient, (void)H;
    }
    /// At a converged solution: `gradient` is the full (unreduced) gradient,
    /// whose slave entries are the forces the constraint applies.
    virtual void recordReactions(const Configuration& q, const DofVector& gradient) { (void)q, (void)gradient; }

    void compileInto(SystemBuilder& builder) override;
};

} // namespace flexgraph
