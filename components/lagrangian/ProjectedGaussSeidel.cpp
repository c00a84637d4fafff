#include "components/lagrangian/ProjectedGaussSeidel.h"

#include <cmath>

namespace flexgraph {

double ProjectedGaussSeidel::sweep(ConstraintProblem& problem, const GaussSeidelSettings& settings) {
    const Eigen::MatrixXd& w = problem.compliance();
    Eigen::VectorXd& lambda = problem.lambda();
    const std::vector<double>& delta = problem.violation();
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
        blockChange = 0;
        laws_.resolve(b, problem, lambda, residual, set, settings.sor, settings.mu);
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
    BlockLaws::regularize(problem, settings.regularization, settings.svdRegularization);
    laws_.factor(problem);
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
