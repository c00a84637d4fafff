#pragma once
/// Which DOFs a Newton solve moves, and how the others follow: the linear map
/// P from the independent ("free") DOFs to all DOFs, dx = P dz, at the
/// current configuration.
///
/// Each DOF is
///   free    an unknown of the linear systems;
///   fixed   held (FixedProjectiveConstraint): dx = 0;
///   slave   a linear combination of free DOFs (a grasp's Dirichlet condition
///           d = r(x_hand) of the paper's Eq. (9), linearised):
///           dx_s = sum_k c_k dx_(m_k).
/// Solvers assemble P^T H P and P^T g without forming P: the SparseAssembler
/// redirects each entry through the slave terms, and reduce() sums slave
/// gradients into their masters. The terms' structure (which masters) is
/// fixed between rebuilds; their coefficients change with the configuration.

#include <cstdint>
#include <vector>

#include "framework/math/Types.h"

namespace flexgraph {

class DofMap {
public:
    enum class Role : std::uint8_t { Free, Fixed, Slave };

    /// One term of a slave DOF: dx_slave += coefficient * dx_master.
    struct Term {
        int master;
        double coefficient;
    };

    /// All DOFs free.
    void reset(int dofCount);
    void fix(int dof);
    /// Makes `dof` a slave of `masters` (coefficients 0 until set) and
    /// returns the index of its first term, for setCoefficient.
    int makeSlave(int dof, std::initializer_list<int> masters);
    /// Checks the structure (no slave of a slave) and gives it a new version.
    /// Call after the fix / makeSlave calls; throws std::logic_error on a
    /// slave whose master is itself a slave.
    void seal();

    void setCoefficient(int term, double c) { terms_[static_cast<std::size_t>(term)].coefficient = c; }
    double coefficient(int term) const { return terms_[static_cast<std::size_t>(term)].coefficient; }
    /// The index of a term from termsBegin / termsEnd, for coefficient().
    int termIndex(const Term* t) const { return static_cast<int>(t - terms_.data()); }

    int size() const { return static_cast<int>(roles_.size()); }
    Role role(int dof) const { return roles_[static_cast<std::size_t>(dof)]; }
    bool isFree(int dof) const { return role(dof) == Role::Free; }
    bool hasSlaves() const { return slaveCount_ > 0; }
    int freeCount() const { return freeCount_; }
    /// 1 for every DOF that is not free: the mask the solvers' norms skip.
    const std::vector<std::uint8_t>& notFreeMask() const { return notFree_; }

    /// The terms of a slave DOF (empty for other roles).
    const Term* termsBegin(int dof) const { return terms_.data() + ranges_[static_cast<std::size_t>(dof)].begin; }
    const Term* termsEnd(int dof) const { return terms_.data() + ranges_[static_cast<std::size_t>(dof)].end; }

    /// Unique over all maps; changes whenever seal() runs.
    std::uint64_t structureVersion() const { return structureVersion_; }

    /// g <- P^T g on a full-size vector: slave entries are added to their
    /// masters, then slave and fixed entries are zeroed (forces, gradients).
    void reduce(DofVector& g) const;
    /// dx <- P dx: slave entries from their masters, fixed entries zero
    /// (increments).
    void expand(DofVector& dx) const;
    /// Zeroes fixed and slave entries.
    void zeroDependent(DofVector& v) const;

private:
    std::vector<Role> roles_;
    std::vector<std::uint8_t> notFree_;
    struct Range {
        int begin = 0, end = 0;
    };
    std::vector<Term> terms_;   ///< in makeSlave order, contiguous per slave
    std::vector<Range> ranges_; ///< per DOF: its terms
    std::vector<int> slaves_;   ///< the slave DOFs in makeSlave order
    int slaveCount_ = 0;
    int freeCount_ = 0;
    std::uint64_t structureVersion_ = 0;
};

} // namespace flexgraph
