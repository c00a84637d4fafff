#include "components/lagrangian/ProjectedGaussSeidel.h"

#include <cmath>

namespace flexgraph {

namespace {

/// W_BB is treated as singular below this fraction of the problem's largest diagonal.
constexpr double singularFraction = 1e-14;

} // namespace

void ProjectedGaussSeidel::regularize(ConstraintProblem& problem, const GaussSeidelSettings& settings) const {
    Eigen::MatrixXd& w = problem.compliance();
    const double epsilon = settings.regularization;
    if (epsilon <= 0 || w.rows() == 0)
        return;
    if (!settings.svdRegularization) {
        w.diagonal().array() += epsilon;
        return;
    }
    // W is symmetric positive semi-definite: its SVD is its eigendecomposition.
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(w);
    w = eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(epsilon).asDiagonal() * eigen.eigenvectors().transpose();
}

void ProjectedGaussSeidel::factorBlocks(const ConstraintProblem& problem) {
    const Eigen::MatrixXd& w = problem.compliance();
    const double scale = w.rows() > 0 ? w.diagonal().cwiseAbs().maxCoeff() : 0.0;
    inverses_.resize(problem.blocks().size());
    for (std::size_t b = 0; b < problem.blocks().size(); ++b) {
        const ConstraintBlock& block = problem.blocks()[b];
        // A contact's normal is solved alone; its tangents as a 2x2 block.
        const bool contact = block.law == ConstraintLaw::FrictionContact;
        const int first = contact ? block.firstRow + 1 : block.firstRow;
        const int size = contact ? 2 : block.size;
        const Eigen::MatrixXd wbb = w.block(first, first, size, size);
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(wbb);
        if (!(scale > 0) || eigen.eigenvalues().minCoeff() <= singularFraction * scale)
            inverses_[b].resize(0, 0);
        else if (contact)
            inverses_[b] = Eigen::MatrixXd::Identity(2, 2) / eigen.eigenvalues().maxCoeff();
        else
            inverses_[b] = eigen.eigenvectors() * eigen.eigenvalues().cwiseInverse().asDiagonal() *
                           eigen.eigenvectors().transpose();
    }
}

double ProjectedGaussSeidel::sweep(ConstraintProblem& problem, const GaussSeidelSettings& settings) {
    const Eigen::MatrixXd& w = problem.compliance();
    Eigen::VectorXd& lambda = problem.lambda();
    const std::vector<double>& delta = problem.violation();
    const double omega = settings.sor;
    const auto residual = [&](int row) {
        return delta[static_cast<std::size_t>(row)] + w.col(row).dot(lambda);
    };
    double total = 0, blockChange = 0;
    largestBlockChange_ = 0;
    const auto set = [&](int row, double value) {
        blockChange += w(row, row) * std::abs(value - lambda[row]);
        lambda[row] = value;
    };
    for (std::size_t b = 0; b < problem.blocks().size(); ++b) {
        const ConstraintBlock& block = problem.blocks()[b];
        const Eigen::MatrixXd& inverse = inverses_[b];
        const int first = block.firstRow;
        blockChange = 0;
        if (block.law == ConstraintLaw::Bilateral) {
            if (inverse.size() != 0) {
                residual_.resize(block.size);
                for (int k = 0; k < block.size; ++k)
                    residual_[k] = residual(first + k);
                step_.noalias() = inverse * residual_;
                for (int k = 0; k < block.size; ++k)
                    set(first + k, lambda[first + k] - omega * step_[k]);
            }
        } else if (w(first, first) > 0) {
            const double normal = std::max(0.0, lambda[first] - omega * residual(first) / w(first, first));
            set(first, normal);
            if (block.law == ConstraintLaw::FrictionContact) {
                Eigen::Vector2d tangent = Eigen::Vector2d::Zero();
                if (normal > 0 && inverse.size() != 0) {
                    const Eigen::Vector2d r(residual(first + 1), residual(first + 2));
                    tangent = Eigen::Vector2d(lambda[first + 1], lambda[first + 2]) - omega * (inverse * r);
                    const double limit = settings.mu.value_or(block.mu) * normal;
                    if (tangent.norm() > limit)
                        tangent *= limit / tangent.norm();
                }
                set(first + 1, tangent[0]);
                set(first + 2, tangent[1]);
            }
        }
        total += blockChange;
        largestBlockChange_ = std::max(largestBlockChange_, blockChange);
    }
    return total;
}

void ProjectedGaussSeidel::compressRows(const ConstraintProblem& problem) {
    const Eigen::MatrixXd& w = problem.compliance();
    rowStart_.assign(1, 0);
    columns_.clear();
    values_.clear();
    for (int i = 0; i < w.rows(); ++i) {
        for (int j = 0; j < w.cols(); ++j)
            if (w(j, i) != 0) { // W is symmetric: column i is row i, and contiguous
                columns_.push_back(j);
                values_.push_back(w(j, i));
            }
        rowStart_.push_back(static_cast<int>(columns_.size()));
    }
}

ConstraintSolveReport ProjectedGaussSeidel::solve(ConstraintProblem& problem, const GaussSeidelSettings& settings) {
    regularize(problem, settings);
    factorBlocks(problem);
    compressRows(problem);
    const double tolerance =
        settings.tolerance *
        (settings.scaleTolerance && !settings.allVerified ? static_cast<double>(problem.blocks().size()) : 1.0);
    Eigen::VectorXd& lambda = problem.lambda();
    direction_.setZero(lambda.size());
    double previousStepNorm = 0;
    ConstraintSolveReport report;
    for (report.iterations = 1; report.iterations <= settings.maxIterations; ++report.iterations) {
        previous_ = lambda;
        report.error = sweep(problem, settings);
        const double measure = settings.allVerified ? largestBlockChange_ : report.error;
        if (measure <= tolerance) {
            report.converged = true;
            return report;
        }
        if (settings.nonlinearCG) {
            step_ = lambda - previous_;
            const double stepNorm = step_.squaredNorm();
            const double beta = previousStepNorm > 0 ? stepNorm / previousStepNorm : 0.0;
            if (beta > 1) {
                direction_.setZero();
            } else {
                lambda += beta * direction_;
                direction_ = beta * direction_ + step_;
            }
            previousStepNorm = stepNorm;
        }
    }
    report.iterations = settings.maxIterations;
    return report;
}

} // namespace flexgraph
