#pragma once
/// HandForceLogger: writes the feedback force f = K (x - x_ref) of every
/// HandController attached to it to one CSV file, one row per step (the
/// paper's Fig. 5). A HandController attaches to the logger linked by its
/// `logger` field, else to the one in its node or nearest ancestor, so one
/// logger in the root node records every hand of the scene.
///
/// Columns: time (s), then for each hand, in scene order, <hand>.fx
/// <hand>.fy <hand>.fz (N) and for Rigid3d hands <hand>.mx <hand>.my
/// <hand>.mz (N m). The first row is the start of the run, then one row
/// after each step. The file is written once, atomically, when the run ends,
/// inside the run's output folder (framework/io/OutputPath.h); a failed run
/// leaves none. Numbers are shortest round-trip text, so the
/// file is the same bit for bit run after run. The run summary gets each
/// hand's peak |f| (and when), and its final force (and moment).

#include <filesystem>
#include <string>
#include <vector>

#include "components/controller/HandController.h"
#include "framework/io/OutputPath.h"
#include "framework/io/ResultReporter.h"
#include "framework/mechanics/Controller.h"

namespace flexgraph {

/// The largest and the last feedback of one hand over a run.
struct HandForceStatistics {
    std::string hand;
    bool rigid = false;   ///< a Rigid3d hand: the feedback has a moment
    double peakForce = 0; ///< max |f| (N)
    double peakTime = 0;  ///< when it occurred (s)
    Vec6 finalFeedback = Vec6::Zero();
};

class HandForceLogger final : public Controller, public ResultReporter {
public:
    Data<FilePath> d_filename{this, "filename", FilePath(),
                              "CSV file, relative to the run's output folder and inside it; default: "
                              "<name>.csv. Not written when the run has no output folder",
                              rules::outputFile()};

    void init(InitContext& ctx) override;
    void compileInto(SystemBuilder& builder) override;
    void onSimulationStart(const StepInfo& info) override;
    void onEndStep(const StepInfo& info) override;
    void onSimulationEnd(const StepInfo& info) override;

    nlohmann::ordered_json result() const override;

    /// Called by a HandController's init; labels must be unique (throws ComponentError).
    void attach(const HandController& controller);

    const std::vector<const HandController*>& controllers() const { return controllers_; }
    /// The CSV text recorded so far.
    const std::string& csv() const { return csv_; }
    const std::vector<HandForceStatistics>& statistics() const { return statistics_; }

private:
    void record(double time);
    /// The file's name relative to the output folder.
    std::string fileName() const;
    /// The file to write; empty when the run writes no outputs.
    std::filesystem::path target(const StepInfo& info) const;

    std::vector<const HandController*> controllers_;
    std::vector<HandForceStatistics> statistics_;
    std::string csv_;
};

} // namespace flexgraph
