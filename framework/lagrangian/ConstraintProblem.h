#pragma once
/// The constraint problem of one FreeMotionAnimationLoop step, SOFA's
/// Lagrangian route (Duriez et al. 2006): after every system's free motion
/// (its step without the constraints), the rows H_i of the constraints'
/// Jacobian, their violations delta_free at the free positions, and blocks
/// of rows that share a law:
///
///   Bilateral        delta = 0, lambda free (attachments, joints)
///   Unilateral       Signorini: delta >= 0, lambda >= 0, delta lambda = 0
///   FrictionContact  Signorini on the first (normal) row and Coulomb on the
///                    two tangent rows: |lambda_t| <= mu lambda_n, and
///                    lambda_t opposes the tangential motion when it slides
///
/// With the constraint corrections' compliance C (ConstraintCorrection.h),
/// the violation after the correction q = q_free + C H^T lambda is
///     delta = delta_free + W lambda,   W = H C H^T.
/// Units: delta in m (rad on rotation rows), lambda in N (N m), W in m/N.
///
/// A constraint writes its rows on the DOFs of its own states, mapped ones
/// included; FreeMotionAnimationLoop carries them to the independent DOFs.

#include <vector>

#include <Eigen/Dense>

#include "framework/mechanics/StateTypes.h"

namespace flexgraph {

class Component;
class MechanicalState;

enum class ConstraintLaw { Bilateral, Unilateral, FrictionContact };

struct ConstraintBlock {
    int firstRow = 0;
    int size = 0;
    ConstraintLaw law = ConstraintLaw::Bilateral;
    double mu = 0;                    ///< Coulomb's coefficient (FrictionContact)
    const Component* owner = nullptr; ///< the constraint that wrote it, for messages
};

/// One coefficient of a row: on DOF `dof` of `state` (its own numbering:
/// 3 i + k for point i of a Vec3 state, 6 i + k for frame i of a Rigid3 one).
struct ConstraintEntry {
    int row = 0;
    const MechanicalState* state = nullptr;
    int dof = 0;
    double value = 0;
};

class ConstraintProblem {
public:
    /// Empties the problem for a new step (keeps the capacity).
    void clear();

    /// Starts a block of `size` rows with violation 0; returns its first row.
    int addBlock(ConstraintLaw law, int size, double mu, const Component& owner);
    /// H[row] gets `value` on DOF `dof` of `state` (added to what is there).
    void addEntry(int row, const MechanicalState& state, int dof, double value);
    /// H[row] gets `direction` on the translation of point (or frame) `point`.
    void addPointEntry(int row, const MechanicalState& state, Index point, const Vec3& direction);
    void setViolation(int row, double delta) { violation_[row] = delta; }

    int rowCount() const { return static_cast<int>(violation_.size()); }
    const std::vector<ConstraintBlock>& blocks() const { return blocks_; }
    const std::vector<ConstraintEntry>& entries() const { return entries_; }
    const std::vector<double>& violation() const { return violation_; }

    /// W = H C H^T, m x m, set by the loop before the solve.
    Eigen::MatrixXd& compliance() { return compliance_; }
    const Eigen::MatrixXd& compliance() const { return compliance_; }
    /// The multipliers: the solver's start guess on entry (zero, or the last
    /// step's where it warm-starts), its solution on return.
    Eigen::VectorXd& lambda() { return lambda_; }
    const Eigen::VectorXd& lambda() const { return lambda_; }

private:
    std::vector<ConstraintBlock> blocks_;
    std::vector<ConstraintEntry> entries_;
    std::vector<double> violation_;
    Eigen::MatrixXd compliance_;
    Eigen::VectorXd lambda_;
};

} // namespace flexgraph
