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
///
/// The loop hands the compliance over in one of two forms: W itself (dense,
/// 8 m^2 bytes), or unbuilt (ComplianceColumns): per system s, its rows'
/// H_i and columns c_i = C_s H_i^T (n_s m_s doubles), from which any entry
/// of W, or W lambda, follows without forming W.

#include <utility>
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

/// W without forming it: W_ij = sum_s H_i^s . c_j^s + d_i delta_ij, with
/// c_j^s = C_s H_j^s^T (expanded onto the system's DOFs) and d the rows'
/// regularisation (m/N). `dq` of a system holds sum_j c_j lambda_j, kept up
/// to date by whoever changes lambda (the unbuilt Gauss-Seidel): it is then
/// the system's correction.
struct ComplianceColumns {
    using SparseRow = std::vector<std::pair<int, double>>; ///< (system DOF, coefficient)
    struct System {
        std::vector<int> rows;    ///< the problem's rows on this system, ascending
        std::vector<SparseRow> h; ///< each one's H on the system's DOFs
        Eigen::MatrixXd columns;  ///< n_s x rows.size(): c_i in column i (m/N)
        Eigen::VectorXd dq;       ///< sum_i c_i lambda_rows[i] (m)
    };
    /// A row's place in a system: (system, its column there).
    struct Slot {
        int system = 0, column = 0;
    };
    std::vector<System> systems;
    std::vector<int> slotStart; ///< row r's slots are slots[slotStart[r] .. slotStart[r + 1])
    std::vector<Slot> slots;
    Eigen::VectorXd diagonal; ///< d: added to W's diagonal (m/N)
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
    /// Whether the compliance is unbuilt: `columns()` holds it, `compliance()` is empty.
    bool unbuilt() const { return unbuilt_; }
    void setUnbuilt(bool unbuilt) { unbuilt_ = unbuilt; }
    ComplianceColumns& columns() { return columns_; }
    const ComplianceColumns& columns() const { return columns_; }
    /// The multipliers: the solver's start guess on entry (zero, or the last
    /// step's where it warm-starts), its solution on return.
    Eigen::VectorXd& lambda() { return lambda_; }
    const Eigen::VectorXd& lambda() const { return lambda_; }

private:
    std::vector<ConstraintBlock> blocks_;
    std::vector<ConstraintEntry> entries_;
    std::vector<double> violation_;
    Eigen::MatrixXd compliance_;
    ComplianceColumns columns_;
    bool unbuilt_ = false;
    Eigen::VectorXd lambda_;
};

} // namespace flexgraph
