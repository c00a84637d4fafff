#include "components/lagrangian/ProjectedGaussSeidel.h"

#include <cmath>

namespace flexgraph {

double ProjectedGaussSeidel::sweep(ConstraintProblem& problem, ComplianceOperator& w,
                                   const GaussSeidelSettings& settings) {
    Eigen::VectorXd& lambda = problem.lambda();
    const auto residual = [&](int row) {
        return w.residual(row);
    };
    double total = 0, blockChange = 0;
    largestBlockChange_ = 0;
    const auto set = [&](int row, double value) {
        const double change = value - lambda[row];
        blockChange += w.diagonal(row) * std::abs(change);
        lambda[row] = value;
        w.changed(row, change);
    };
    for (std::size_t b = 0; b < problem.blocks().size(); ++b) {
        blockChange = 0;
        laws_.resolve(b, problem, lambda, residual, set, settings.sor, settings.mu);
        total += blockChange;
        largestBlockChange_ = std::max(largestBlockChange_, blockChange);
    }
    return total;
}

ConstraintSolveReport ProjectedGaussSeidel::solve(ConstraintProblem& problem, const GaussSeidelSettings& settings) {
    BlockLaws::regularize(problem, settings.regularization, settings.svdRegularization);
    laws_.factor(problem);
    ComplianceOperator w(problem);
    w.synchronize(); // the warm start's multipliers
    const double tolerance =
        settings.tolerance *
        (settings.scaleTolerance && !settings.allVerified ? static_cast<double>(problem.blocks().size()) : 1.0);
    Eigen::VectorXd& lambda = problem.lambda();
    direction_.setZero(lambda.size());
    double previousStepNorm = 0;
    ConstraintSolveReport report;
    for (report.iterations = 1; report.iterations <= settings.maxIterations; ++report.iterations) {
        previous_ = lambda;
        report.error = sweep(problem, w, settings);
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
                w.synchronize();
            }
            previousStepNorm = stepNorm;
        }
    }
    report.iterations = settings.maxIterations;
    return report;
}

} // namespace flexgraph
