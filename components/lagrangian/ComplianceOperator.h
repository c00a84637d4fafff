#pragma once
/// What the iterative solvers ask of the compliance W = H C H^T
/// (ConstraintProblem.h), in either of its forms:
///   block(first, size)   W_BB, a block's own compliance (m/N)
///   residual(row)        delta_free + (W lambda)_row (m)
///   changed(row, d)      lambda_row moved by d (N)
/// Dense, W is formed: the residual is W's column dotted with lambda, and a
/// change needs nothing. Unbuilt (SOFA's UnbuiltGaussSeidelConstraintSolver),
/// each system s keeps its columns c_i = C_s H_i^T and the motion
/// dq_s = sum_i c_i lambda_i of the current multipliers:
///   residual(row) = delta_row + sum_s H_row^s . dq_s + d_row lambda_row
///   changed(row, d): dq_s += d c_row on each system the row touches
/// so that a sweep costs O(m n) instead of O(m^2), and dq_s is the
/// system's correction when the solve ends. d is the rows' regularisation.

#include <Eigen/Dense>

#include "framework/lagrangian/ConstraintProblem.h"

namespace flexgraph {

class ComplianceOperator {
public:
    /// For `problem`'s compliance; `lambda` is its multipliers (read by the residual).
    explicit ComplianceOperator(ConstraintProblem& problem);

    bool unbuilt() const { return problem_.unbuilt(); }
    int rowCount() const { return problem_.rowCount(); }
    /// W_ij for i, j on the same block (m/N).
    double entry(int i, int j) const;
    /// W's diagonal block of rows [first, first + size), symmetric to round-off.
    Eigen::MatrixXd block(int first, int size) const;
    double diagonal(int row) const { return problem_.unbuilt() ? diagonal_[row] : problem_.compliance()(row, row); }
    /// Adds epsilon (m/N) to W's diagonal.
    void regularize(double epsilon);

    /// Unbuilt: dq_s from the current multipliers (after any change made
    /// other than through `changed`: a warm start, NNCG's extrapolation).
    void synchronize();
    double residual(int row) const {
        if (!problem_.unbuilt())
            return problem_.violation()[static_cast<std::size_t>(row)] + problem_.compliance().col(row).dot(lambda_);
        return unbuiltResidual(row);
    }
    void changed(int row, double d) {
        if (problem_.unbuilt() && d != 0)
            unbuiltChange(row, d);
    }

private:
    double unbuiltResidual(int row) const;
    void unbuiltChange(int row, double d);

    ConstraintProblem& problem_;
    const Eigen::VectorXd& lambda_;
    Eigen::VectorXd diagonal_; ///< W's diagonal, unbuilt
};

} // namespace flexgraph
