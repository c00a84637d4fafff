/// SOFA's constraint solvers: by projected block Gauss-Seidel
/// (ProjectedGaussSeidel.h)
///   BlockGaussSeidelConstraintSolver (GenericConstraintSolver),
///   UnbuiltGaussSeidelConstraintSolver (the same iterates without forming
///   W: ComplianceOperator.h), NNCGConstraintSolver (the sweeps
///   accelerated as nonlinear conjugate gradients) and LCPConstraintSolver,
///   whose friction coefficient replaces the contacts' own; and by
///   projected block Jacobi (ProjectedJacobi.h), ImprovedJacobiConstraintSolver.
/// The Gauss-Seidel solvers go unbuilt by themselves above
/// unbuiltAboveRows rows, where W's m^2 costs more than the columns' n m.

#include "components/lagrangian/ProjectedGaussSeidel.h"
#include "components/lagrangian/ProjectedJacobi.h"
#include "framework/core/Messages.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"

namespace flexgraph {

namespace {

/// Above this many rows a step, the Gauss-Seidel solvers do not form W.
constexpr int unbuiltAboveRows = 2048;

Rule<bool> mustBeFalse(const char* why) {
    return {"must be 0", [why](const bool& v) {
                return v ? std::string(why) : std::string();
            }};
}

/// The fields every iterative solver has, and the solve: its sweeps
/// (iterations), the tolerance on its change measure, and the last solve's outputs.
class IterativeConstraintSolver : public ConstraintSolver {
public:
    Data<unsigned> d_maxIterations{this, "maxIterations", 1000, "most sweeps (iterations) per step",
                                   rules::positive<unsigned>()};
    Data<double> d_tolerance;
    Data<int> d_iterationsDone{this, "currentIterations", 0, "the last solve's sweeps", {}, BaseData::Kind::Output};
    Data<double> d_errorDone{this, "currentError",        0.0, "the last solve's last sweep change (m)",
                             {},   BaseData::Kind::Output};
    Data<int> d_constraintsDone{this, "currentNumConstraints", 0, "the last solve's constraint rows",
                                {},   BaseData::Kind::Output};

    explicit IterativeConstraintSolver(const char* toleranceHelp)
        : d_tolerance(this, "tolerance", 1e-3, toleranceHelp, rules::positive<double>()) {
        addAlias(d_maxIterations, "maxIt");
    }

    ConstraintSolveReport solve(ConstraintProblem& problem) override {
        const ConstraintSolveReport report = run(problem);
        d_iterationsDone.setValue(report.iterations);
        d_errorDone.setValue(report.error);
        d_constraintsDone.setValue(problem.rowCount());
        if (!report.converged && d_printLog.value())
            messages::emit({Severity::Warning, location(), path(),
                            "not converged in " + std::to_string(report.iterations) + " sweeps (change " +
                                text::formatDouble(report.error) + " m)"});
        return report;
    }

protected:
    virtual ConstraintSolveReport run(ConstraintProblem& problem) = 0;
};

constexpr const char* gaussSeidelTolerance =
    "a sweep that changes the constraints' displacements by less than this in total "
    "(sum of W_ii |d lambda_i|, m) ends the solve";

/// SOFA's BuiltConstraintSolver: the fields of the solvers that form W.
class BuiltConstraintSolver : public IterativeConstraintSolver {
public:
    Data<double> d_regularization{this, "regularizationTerm", 0.0,
                                  "added to the diagonal of W (m/N): makes redundant constraints solvable",
                                  rules::nonNegative<double>()};
    Data<bool> d_svd{this, "useSVDForRegularization", false,
                     "instead, raise W's singular values below regularizationTerm to it (W's eigenvalues: it is "
                     "symmetric)"};
    Data<double> d_sor{this, "sor", 1.0, "successive over-relaxation omega of each update", rules::inRange(0.0, 2.0)};
    Data<bool> d_scaleTolerance{this, "scaleTolerance", true,
                                "multiply the tolerance by the number of constraint blocks (Gauss-Seidel) or rows "
                                "(ImprovedJacobi), SOFA's default"};
    Data<bool> d_allVerified{this, "allVerified", false,
                             "stop only when every block's change is below the tolerance (unscaled)"};
    Data<bool> d_computeForces{this, "computeConstraintForces", false,
                               "export the last solve's multipliers in constraintForces"};
    Data<std::vector<double>> d_forces{this,
                                       "constraintForces",
                                       {},
                                       "the last solve's multipliers, row by row (N, N m), under "
                                       "computeConstraintForces",
                                       {},
                                       BaseData::Kind::Output};
    Data<bool> d_graphs{this, "computeGraphs", false,
                        "SOFA records error and force graphs for its GUI; flexgraph does not (noted)"};
    Data<bool> d_multithreading{this, "multithreading", false,
                                "SOFA builds W in parallel threads; the result is the same"};

    using IterativeConstraintSolver::IterativeConstraintSolver;

    ConstraintSolveReport solve(ConstraintProblem& problem) override {
        const ConstraintSolveReport report = IterativeConstraintSolver::solve(problem);
        if (d_computeForces.value()) {
            const Eigen::VectorXd& lambda = problem.lambda();
            d_forces.setValue(std::vector<double>(lambda.data(), lambda.data() + lambda.size()));
        }
        return report;
    }
};

/// SOFA's ProjectedGaussSeidel family: BlockGaussSeidel, its aliases, NNCG.
class BlockGaussSeidelConstraintSolver : public BuiltConstraintSolver {
public:
    Data<std::string> d_method{
        this, "resolutionMethod", "ProjectedGaussSeidel",
        "GenericConstraintSolver's method: ProjectedGaussSeidel, UnbuiltGaussSeidel (the same iterates, W not "
        "formed) or NonsmoothNonlinearConjugateGradient",
        rules::oneOf({"ProjectedGaussSeidel", "UnbuiltGaussSeidel", "NonsmoothNonlinearConjugateGradient"})};

    BlockGaussSeidelConstraintSolver()
        : BuiltConstraintSolver(gaussSeidelTolerance) {}

    void init(InitContext&) override {
        if (asksUnbuilt() && svdRegularized())
            throw ComponentError("useSVDForRegularization needs W formed, which the unbuilt Gauss-Seidel does not "
                                 "form; use BlockGaussSeidelConstraintSolver");
    }

    /// Unbuilt when asked, or above unbuiltAboveRows rows; W formed when
    /// its SVD regularisation needs it.
    ComplianceForm complianceForm(int rows) const override {
        if (svdRegularized())
            return ComplianceForm::dense;
        return asksUnbuilt() || rows > unbuiltAboveRows ? ComplianceForm::unbuilt : ComplianceForm::dense;
    }

protected:
    ConstraintSolveReport run(ConstraintProblem& problem) override { return kernel_.solve(problem, settings()); }

    virtual bool asksUnbuilt() const { return d_method.value() == "UnbuiltGaussSeidel"; }
    bool svdRegularized() const { return d_svd.value() && d_regularization.value() > 0; }

    virtual GaussSeidelSettings settings() const {
        GaussSeidelSettings s;
        s.maxIterations = static_cast<int>(d_maxIterations.value());
        s.tolerance = d_tolerance.value();
        s.regularization = d_regularization.value();
        s.svdRegularization = d_svd.value();
        s.sor = d_sor.value();
        s.scaleTolerance = d_scaleTolerance.value();
        s.allVerified = d_allVerified.value();
        s.nonlinearCG = d_method.value() == "NonsmoothNonlinearConjugateGradient";
        return s;
    }

private:
    ProjectedGaussSeidel kernel_;
};

/// SOFA's UnbuiltGaussSeidelConstraintSolver: BlockGaussSeidel's sweeps on
/// the compliance's columns, W never formed, at every size.
class UnbuiltGaussSeidelConstraintSolver final : public BlockGaussSeidelConstraintSolver {
protected:
    bool asksUnbuilt() const override { return true; }
};

class NNCGConstraintSolver final : public BlockGaussSeidelConstraintSolver {
protected:
    GaussSeidelSettings settings() const override {
        GaussSeidelSettings s = BlockGaussSeidelConstraintSolver::settings();
        s.nonlinearCG = true;
        return s;
    }
};

class LCPConstraintSolver final : public IterativeConstraintSolver {
public:
    Data<double> d_mu{this, "mu", 0.6, "Coulomb's friction coefficient of every contact (it replaces theirs)",
                      rules::nonNegative<double>()};
    Data<bool> d_buildLcp{this, "build_lcp", true,
                          "form W (up to 2048 rows; above, the sweeps run unbuilt); 0: never form it, the same "
                          "iterates from the compliance's columns"};
    Data<bool> d_initialGuess{this, "initial_guess", true,
                              "start from the last step's forces of the contacts that persist (else from zero; the "
                              "solution is the same to the tolerance)"};
    Data<bool> d_multiGrid{this, "multi_grid", false, "SOFA's multigrid contact solve (not supported)",
                           mustBeFalse("multi_grid is not supported")};

    LCPConstraintSolver()
        : IterativeConstraintSolver(gaussSeidelTolerance) {}

    bool warmStart() const override { return d_initialGuess.value(); }
    ComplianceForm complianceForm(int rows) const override {
        return !d_buildLcp.value() || rows > unbuiltAboveRows ? ComplianceForm::unbuilt : ComplianceForm::dense;
    }

    ConstraintSolveReport solve(ConstraintProblem& problem) override {
        for (const ConstraintBlock& b : problem.blocks())
            if (b.law == ConstraintLaw::Bilateral)
                throw SceneError(b.owner->location(), b.owner->path(),
                                 "LCPConstraintSolver " + path() +
                                     " solves contacts only; use BlockGaussSeidelConstraintSolver for "
                                     "bilateral constraints");
        return IterativeConstraintSolver::solve(problem);
    }

protected:
    ConstraintSolveReport run(ConstraintProblem& problem) override {
        GaussSeidelSettings s;
        s.maxIterations = static_cast<int>(d_maxIterations.value());
        s.tolerance = d_tolerance.value();
        s.mu = d_mu.value();
        return kernel_.solve(problem, s);
    }

private:
    ProjectedGaussSeidel kernel_;
};

/// SOFA's ImprovedJacobiConstraintSolver (ProjectedJacobi.h): every block
/// solved from the same residual each iteration, scaled by the spectral
/// correction, with a momentum term (useConjugateResidue).
class ImprovedJacobiConstraintSolver final : public BuiltConstraintSolver {
public:
    Data<bool> d_spectral{this, "useSpectralCorrection", false,
                          "scale each iteration's residual by rho = spectralCorrectionFactor min(1, 1.8 / spr(W)), "
                          "spr(W) W's spectral radius in m/N (as SOFA; an eigendecomposition of W per step)"};
    Data<double> d_spectralFactor{this, "spectralCorrectionFactor", 1.0, "the factor of rho",
                                  rules::positive<double>()};
    Data<bool> d_conjugateResidue{this, "useConjugateResidue", false,
                                  "add beta (lambda_k - lambda_(k-1)) after each iteration's projection, beta = "
                                  "min(1, (k / maxIterations)^conjugateResidueSpeedFactor)"};
    Data<double> d_residueSpeed{this, "conjugateResidueSpeedFactor", 10.0,
                                "beta's exponent: the higher, the later beta nears 1", rules::nonNegative<double>()};

    ImprovedJacobiConstraintSolver()
        : BuiltConstraintSolver("an iteration whose error, the sum over the blocks of sqrt(sum (W_lj d lambda_j)^2) "
                                "(m), falls below this ends the solve") {}

    void init(InitContext&) override {
        if (d_sor.value() != 1.0)
            throw ComponentError("sor is not used by SOFA's ImprovedJacobiConstraintSolver (its step is set by "
                                 "useSpectralCorrection); leave it at 1");
    }

    /// SOFA's Jacobi starts every solve from zero.
    bool warmStart() const override { return false; }

protected:
    ConstraintSolveReport run(ConstraintProblem& problem) override {
        JacobiSettings s;
        s.maxIterations = static_cast<int>(d_maxIterations.value());
        s.tolerance = d_tolerance.value();
        s.scaleTolerance = d_scaleTolerance.value();
        s.allVerified = d_allVerified.value();
        s.regularization = d_regularization.value();
        s.svdRegularization = d_svd.value();
        s.spectralCorrection = d_spectral.value();
        s.spectralFactor = d_spectralFactor.value();
        s.conjugateResidue = d_conjugateResidue.value();
        s.conjugateResidueSpeed = d_residueSpeed.value();
        return kernel_.solve(problem, s);
    }

private:
    ProjectedJacobi kernel_;
};

const bool registeredBlock = registerComponent<BlockGaussSeidelConstraintSolver>(
    {.tag = "BlockGaussSeidelConstraintSolver",
     .description = "Lagrangian constraints by projected block Gauss-Seidel (contacts with Coulomb friction, "
                    "bilateral constraints)",
     .aliases = {"GenericConstraintSolver", "ProjectedGaussSeidelConstraintSolver"}});
const bool registeredUnbuilt = registerComponent<UnbuiltGaussSeidelConstraintSolver>(
    {.tag = "UnbuiltGaussSeidelConstraintSolver",
     .description = "Lagrangian constraints by projected block Gauss-Seidel on the compliance's columns, W never "
                    "formed (large constraint problems)"});
const bool registeredNncg = registerComponent<NNCGConstraintSolver>(
    {.tag = "NNCGConstraintSolver",
     .description = "Lagrangian constraints by Gauss-Seidel sweeps accelerated as nonsmooth nonlinear conjugate "
                    "gradients (Silcowitz et al. 2010)"});
const bool registeredLcp = registerComponent<LCPConstraintSolver>(
    {.tag = "LCPConstraintSolver",
     .description = "Contacts with Coulomb friction by nonlinear Gauss-Seidel, one friction coefficient for all"});
const bool registeredJacobi = registerComponent<ImprovedJacobiConstraintSolver>(
    {.tag = "ImprovedJacobiConstraintSolver",
     .description = "Lagrangian constraints by projected block Jacobi with a spectral step and momentum (Francu and "
                    "Moldoveanu 2014)"});

} // namespace
} // namespace flexgraph
