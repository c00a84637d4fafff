#pragma once
/// The laws of a ConstraintProblem's blocks, as the iterative solvers apply
/// them (ProjectedGaussSeidel.h, ProjectedJacobi.h): each block's
/// multipliers are solved with the other blocks' held, from the block's
/// residual r = delta_free + W lambda at the block's start (m):
///
///   Bilateral        lambda_B -= omega W_BB^-1 r_B
///   Unilateral       lambda = max(0, lambda - omega r / W_ii)   (Signorini)
///   FrictionContact  the normal as Unilateral; then, if it pushes, the
///                    tangents lambda_t -= omega r_t / w (w the largest
///                    eigenvalue of W_tt, r_t updated by the normal's change),
///                    projected onto the disk |lambda_t| <= mu lambda_n
///
/// Gauss-Seidel gives each block the residual of the multipliers updated so
/// far in its sweep, Jacobi the residual of the iteration's start. Blocks
/// whose rows move nothing (W_BB singular: both sides static) keep their
/// multipliers. W is read through ComplianceOperator, formed or unbuilt.

#include <algorithm>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "framework/lagrangian/ConstraintProblem.h"

namespace flexgraph {

class BlockLaws {
public:
    /// W with a regularisation epsilon (m/N): on its diagonal, or with `svd`
    /// as a floor on its eigenvalues (W is symmetric: its SVD is its
    /// eigendecomposition; W formed only).
    static void regularize(ConstraintProblem& problem, double epsilon, bool svd);

    /// Each block's W_BB^-1 (for contacts, the tangent step I / w; empty when
    /// singular) and its first row's W_ii.
    void factor(ConstraintProblem& problem);

    /// Solves block b's law. `residual(row)` is the row's residual with the
    /// block's updates so far; `set(row, value)` writes a new multiplier
    /// (into `lambda`, which holds the current ones). `mu` replaces the
    /// block's friction coefficient when given.
    template <class Residual, class Set>
    void resolve(std::size_t b, const ConstraintProblem& problem, const Eigen::VectorXd& lambda, Residual&& residual,
                 Set&& set, double omega, const std::optional<double>& mu);

private:
    std::vector<Eigen::MatrixXd> inverses_;
    std::vector<double> firstDiagonal_; ///< W_ii of each block's first row (m/N)
    Eigen::VectorXd residual_, step_;
};

template <class Residual, class Set>
void BlockLaws::resolve(std::size_t b, const ConstraintProblem& problem, const Eigen::VectorXd& lambda,
                        Residual&& residual, Set&& set, double omega, const std::optional<double>& mu) {
    const ConstraintBlock& block = problem.blocks()[b];
    const Eigen::MatrixXd& inverse = inverses_[b];
    const int first = block.firstRow;
    if (block.law == ConstraintLaw::Bilateral) {
        if (inverse.size() == 0)
            return;
        residual_.resize(block.size);
        for (int k = 0; k < block.size; ++k)
            residual_[k] = residual(first + k);
        step_.noalias() = inverse * residual_;
        for (int k = 0; k < block.size; ++k)
            set(first + k, lambda[first + k] - omega * step_[k]);
        return;
    }
    const double wii = firstDiagonal_[b];
    if (!(wii > 0))
        return;
    const double normal = std::max(0.0, lambda[first] - omega * residual(first) / wii);
    set(first, normal);
    if (block.law != ConstraintLaw::FrictionContact)
        return;
    Eigen::Vector2d tangent = Eigen::Vector2d::Zero();
    if (normal > 0 && inverse.size() != 0) {
        const Eigen::Vector2d r(residual(first + 1), residual(first + 2));
        tangent = Eigen::Vector2d(lambda[first + 1], lambda[first + 2]) - omega * (inverse * r);
        const double limit = mu.value_or(block.mu) * normal;
        if (tangent.norm() > limit)
            tangent *= limit / tangent.norm();
    }
    set(first + 1, tangent[0]);
    set(first + 2, tangent[1]);
}

} // namespace flexgraph
