#pragma once
/// The one interface of everything that produces force: elastic force fields,
/// loads, contact penalties, hand springs, and (for gravity) masses.
///
/// The three parts must be consistent, and the finite-difference harness
/// (framework/testing/ForceFieldChecker.h) checks that they are:
///   energy(q)                 E, the potential energy (J)
///   addForce(q, f)            f -= dE/dq          (N, and N m on rotations)
///   addStiffness(q, K, s)     K += s * d2E/dq2    (N/m, symmetric)
/// Derivatives are with respect to the DOF increments of StateTypes.h: point
/// displacements, and world-frame rotation vectors on Rigid3 frames.
///
/// Implementations are const and keep no per-configuration cache, so they can
/// be evaluated at any configuration, in any order, from several threads (the
/// TrajectoryOptimizer evaluates one sample per thread). For that, evaluation
/// reads no Data field: reading one is not thread safe (a linked field copies
/// its source into itself on the first read after the source changed, see
/// BaseData::pullFromSource). Copy every parameter evaluation needs into a
/// plain member in init, or where it changes (setTime); the same holds for a
/// ProjectiveConstraint's slave hooks and an ObstacleContact's measure.
/// tests/unit/test_evaluation_reads_no_data.cpp checks every shipped scene.

#include <limits>
#include <string>
#include <vector>

#include "framework/core/Component.h"
#include "framework/linalg/MatrixAccumulator.h"
#include "framework/mechanics/Configuration.h"

namespace flexgraph {

class MechanicalState;

class ForceField : public Component {
public:
    /// Internal forces depend on the configuration only; external loads are
    /// scaled by the static solver's load factor when it steps the load.
    enum class LoadKind { Internal, External };

    virtual double energy(const Configuration& q) const = 0;
    virtual void addForce(const Configuration& q, DofVector& f) const = 0;
    virtual void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const = 0;

    /// energy(q) and addForce(q, f) in one pass, for force fields whose two
    /// share most of their work (element kinematics, distance queries); the
    /// Newton line search needs both at each trial. The result must equal
    /// the two calls (the harness checks it). When the energy is
    /// invalidEnergy, f is unspecified.
    virtual double energyAndForce(const Configuration& q, DofVector& f) const {
        addForce(q, f);
        return energy(q);
    }
    /// addForce(q, f) and addStiffness(q, K, scale) in one pass, for the
    /// same reason: Newton needs both at the start of each solve. The result
    /// must equal the two calls (the harness checks it).
    virtual void addForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K, double scale) const {
        addForce(q, f);
        addStiffness(q, K, scale);
    }
    /// energy(q) with addForceAndStiffness(q, f, K, scale) in one pass: a
    /// Newton solve's first evaluation. The result must equal the separate
    /// calls (the harness checks it); f and K are unspecified when the energy
    /// is invalidEnergy.
    virtual double energyForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K,
                                           double scale) const {
        addForceAndStiffness(q, f, K, scale);
        return energy(q);
    }

    /// Linear viscous damping C (N s/m) at q, added as K += scale * C: the
    /// dissipation potential 1/2 v^T C v. Most force fields have none.
    virtual void addDamping(const Configuration& q, MatrixAccumulator& C, double scale) const {
        (void)q, (void)C, (void)scale;
    }
    virtual bool hasDamping() const { return false; }

    virtual LoadKind loadKind() const { return LoadKind::Internal; }

    /// Why energy(q) is not finite ("element 12 (nodes 3 4 9 10) is inverted,
    /// det F = -0.2"), for failure reports; "" when it is, or when unknown.
    virtual std::string explainInvalid(const Configuration& q) const {
        (void)q;
        return {};
    }

    /// The states this force field reads and writes.
    virtual std::vector<const MechanicalState*> states() const = 0;

    void compileInto(SystemBuilder& builder) override;

    /// Energy returned for a configuration the model cannot evaluate (an
    /// inverted element): line searches back off from it.
    static constexpr double invalidEnergy = std::numeric_limits<double>::infinity();
};

/// A mass: the inertia of the states it acts on, and the weight of gravity as
/// its potential energy (E = -sum m g . x, an external load).
class Mass : public ForceField {
public:
    /// M (kg, and kg m^2 on rotations), added as K += scale * M.
    virtual void addMassMatrix(const Configuration& q, MatrixAccumulator& M, double scale) const = 0;
    /// 1/2 v^T M v.
    virtual double kineticEnergy(const Configuration& q, const DofVector& v) const = 0;
    /// Velocity-dependent inertial forces (gyroscopic torque -w x (I w) on
    /// rigid frames), added to f. Zero for points.
    virtual void addInertialForce(const Configuration& q, const DofVector& v, DofVector& f) const {
        (void)q, (void)v, (void)f;
    }

    LoadKind loadKind() const override { return LoadKind::External; }
    void compileInto(SystemBuilder& builder) override;
};

} // namespace flexgraph
