// The TrajectoryOptimizer spreads its samples over `threads` threads. When
// the system refuses one (its limit on threads or memory), the plan fails
// with an error located at the planner, after joining the threads already
// started; the process used to end in std::terminate ("terminate called
// without an active exception"). The refusal is forced in a forked child whose
// address space leaves room for a few thread stacks only.

#include <string>

#include <gtest/gtest.h>

#include "TrajoptPlan.h"
#include "support/ChildProcess.h"

namespace {

namespace fg = flexgraph;

TEST(TrajectoryOptimizerThreads, AThreadThatCannotStartIsALocatedError) {
    if (!fg::test::addressSpaceLimitWorks)
        GTEST_SKIP() << "the sanitizers' shadow memory does not allow an address-space limit";
    const fg::test::ChildResult r = fg::test::runInChild([] {
        auto sim = fg::test::makeSimulation(trajopt_test::chainScene("nbSamples=\"40\" threads=\"40\" iterations=\"2\"",
                                                                     "0 0 0  0 0 0.01", "0.1 0 0  0.1 0 0.01"),
                                            "threads.xml");
        auto& planner = fg::test::componentAt<fg::TrajectoryOptimizer>(*sim, "/planner");
        planner.setUp(const_cast<fg::CompiledScene&>(sim->compiled()));
        if (!fg::test::limitAddressSpace(std::size_t{48} << 20)) // 40 stacks of 8 MiB do not fit
            return false;
        nlohmann::json history = nlohmann::json::array();
        std::string failure;
        try {
            planner.optimise(history, failure);
        } catch (const fg::SceneError& e) {
            const fg::Diagnostic& d = e.diagnostics().front();
            std::fprintf(stderr, "%s\n", d.format().c_str());
            return d.where.line == 2 && d.componentPath == "/root/planner" &&
                   d.message.find("could not start thread ") != std::string::npos &&
                   d.message.find(" of 40 for the samples: ") != std::string::npos;
        }
        std::fprintf(stderr, "the plan ran: %s\n", failure.c_str());
        return false;
    });
    EXPECT_FALSE(r.timedOut);
    EXPECT_TRUE(r.exited) << "killed by signal " << r.signal << " (std::terminate aborts)";
    EXPECT_EQ(r.exitCode, 0);
}

} // namespace
