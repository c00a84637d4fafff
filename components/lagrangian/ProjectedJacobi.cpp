#include "components/lagrangian/ProjectedJacobi.h"

#include <cmath>

namespace flexgraph {

double ProjectedJacobi::stepFactor(const Eigen::MatrixXd& w, const JacobiSettings& settings) {
    if (!settings.spectralCorrection || w.rows() == 0)
        return 1.0;
    // W is symmetric: its spectral radius is its largest eigenvalue's magnitude.
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(w, Eigen::EigenvaluesOnly);
    const double radius = eigen.eigenvalues().cwiseAbs().maxCoeff();
    return settings.spectralFactor * std::min(1.0, 0.9 * 2 / radius);
}

double ProjectedJacobi::iterate(ConstraintProblem& problem, double rho, double beta, double tolerance) {
    const Eigen::MatrixXd& w = problem.compliance();
    Eigen::VectorXd& lambda = problem.lambda();
    d_.noalias() += w * change_; // d = delta_free + W lambda, kept up to date
    corrected_ = rho * d_;
    // The block's residual: the iteration's start, plus its own updates so far.
    const ConstraintBlock* block = nullptr;
    const auto residual = [&](int row) {
        double r = corrected_[row];
        for (int k = block->firstRow; k < block->firstRow + block->size; ++k)
            r += w(row, k) * (lambda[k] - last_[k]);
        return r;
    };
    const auto set = [&](int row, double value) {
        lambda[row] = value;
    };
    double error = 0;
    verified_ = true;
    for (std::size_t b = 0; b < problem.blocks().size(); ++b) {
        block = &problem.blocks()[b];
        laws_.resolve(b, problem, lambda, residual, set, 1.0, std::nullopt);
        const int first = block->firstRow, end = first + block->size;
        for (int l = first; l < end; ++l) {
            lambda[l] += beta * change_[l];
            change_[l] = lambda[l] - last_[l];
            last_[l] = lambda[l];
        }
        double blockError = 0;
        for (int l = first; l < end; ++l) {
            blockError += w.col(l).cwiseProduct(change_).squaredNorm(); // W symmetric: row l
            verified_ = verified_ && blockError < tolerance * tolerance;
        }
        error += std::sqrt(blockError);
    }
    return error;
}

ConstraintSolveReport ProjectedJacobi::solve(ConstraintProblem& problem, const JacobiSettings& settings) {
    BlockLaws::regularize(problem, settings.regularization, settings.svdRegularization);
    laws_.factor(problem);
    const int m = problem.rowCount();
    Eigen::VectorXd& lambda = problem.lambda();
    lambda.setZero(m);
    ConstraintSolveReport report;
    if (m == 0) {
        report.converged = true;
        return report;
    }
    d_ = Eigen::Map<const Eigen::VectorXd>(problem.violation().data(), m);
    last_.setZero(m);
    change_.setZero(m);
    const double tolerance =
        settings.tolerance * (settings.scaleTolerance && !settings.allVerified ? static_cast<double>(m) : 1.0);
    const double rho = stepFactor(problem.compliance(), settings);
    for (int k = 0; k < settings.maxIterations; ++k) {
        const double beta = settings.conjugateResidue
                                ? std::min(1.0, std::pow(static_cast<double>(k) / settings.maxIterations,
                                                         settings.conjugateResidueSpeed))
                                : 0.0;
        report.iterations = k + 1;
        report.error = iterate(problem, rho, beta, tolerance);
        // The first iteration only makes the initial guess (SOFA's rule).
        if (settings.allVerified ? verified_ : report.error < tolerance && k > 0) {
            report.converged = true;
            break;
        }
    }
    return report;
}

} // namespace flexgraph
