#include "components/controller/HandForceLogger.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "framework/core/NameRule.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/io/AtomicFile.h"

namespace flexgraph {

namespace fs = std::filesystem;

void HandForceLogger::init(InitContext&) {
    if (const std::string why = outputPathViolation(fileName()); !why.empty())
        throw ComponentError("the force log's file '" + fileName() + "' " + why);
    controllers_.clear();
    statistics_.clear();
    csv_.clear();
}

void HandForceLogger::attach(const HandController& controller) {
    if (firstInvalidUtf8(controller.label()))
        throw ComponentError("the label '" + printableName(controller.label()) +
                             "' is not valid UTF-8: it heads the force log's columns and keys the run's summary");
    if (controller.label().find_first_of(",\"\n\r") != std::string::npos)
        throw ComponentError("the label '" + controller.label() +
                             "' would break the force log's CSV columns: no commas, quotes or line breaks");
    for (const HandController* c : controllers_)
        if (c->label() == controller.label())
            throw ComponentError("the force logger " + path() + " already records a hand labelled '" +
                                 controller.label() + "' (" + c->path() + "); set a distinct label");
    controllers_.push_back(&controller);
    statistics_.push_back(HandForceStatistics{controller.label(), controller.kind() == StateKind::Rigid3});
}

void HandForceLogger::compileInto(SystemBuilder& builder) {
    // Every controller has attached in its init, which came before compilation.
    if (controllers_.empty())
        throw SceneError(location(), path(),
                         "no HandController records to this logger: put it in the node of a HandController or "
                         "an ancestor, or link one with logger=\"@...\"");
    Controller::compileInto(builder);
}

void HandForceLogger::onSimulationStart(const StepInfo& info) {
    csv_ = "time";
    for (const HandController* c : controllers_) {
        for (const char* axis : {"fx", "fy", "fz", "mx", "my", "mz"}) {
            if (axis[0] == 'm' && c->kind() == StateKind::Vec3)
                break;
            csv_ += "," + c->label() + "." + axis;
        }
    }
    csv_ += '\n';
    record(info.time);
}

void HandForceLogger::onEndStep(const StepInfo& info) {
    record(info.time);
}

void HandForceLogger::record(double time) {
    text::appendDouble(csv_, time);
    for (std::size_t h = 0; h < controllers_.size(); ++h) {
        const Vec6 f = controllers_[h]->feedback(time);
        const int n = controllers_[h]->kind() == StateKind::Vec3 ? 3 : 6;
        for (int k = 0; k < n; ++k) {
            csv_ += ',';
            text::appendDouble(csv_, f[k]);
        }
        HandForceStatistics& s = statistics_[h];
        const double magnitude = f.head<3>().norm();
        if (magnitude > s.peakForce) {
            s.peakForce = magnitude;
            s.peakTime = time;
        }
        s.finalFeedback = f;
    }
    csv_ += '\n';
}

std::string HandForceLogger::fileName() const {
    return d_filename.value().text.empty() ? name() + ".csv" : d_filename.value().text;
}

fs::path HandForceLogger::target(const StepInfo& info) const {
    if (info.outputDirectory.empty())
        return {}; // the run writes no outputs
    return insideOutputFolder(info.outputDirectory, fileName());
}

void HandForceLogger::onSimulationEnd(const StepInfo& info) {
    try {
        const fs::path file = target(info);
        if (file.empty())
            return;
        ensureWritableDirectory(file.parent_path().string());
        writeFileAtomically(file.string(), csv_);
    } catch (const std::exception& e) {
        throw SceneError(location(), path(), e.what());
    }
}

nlohmann::ordered_json HandForceLogger::result() const {
    // nlohmann prints doubles with the shortest round-trip text: exact and deterministic.
    const auto vector = [](const Vec3& v) {
        return nlohmann::ordered_json::array({v.x(), v.y(), v.z()});
    };
    nlohmann::ordered_json hands = nlohmann::ordered_json::object();
    for (const HandForceStatistics& s : statistics_) {
        nlohmann::ordered_json& h = hands[s.hand];
        h["peakForce"] = s.peakForce;
        h["peakTime"] = s.peakTime;
        h["finalForce"] = vector(s.finalFeedback.head<3>());
        if (s.rigid)
            h["finalMoment"] = vector(s.finalFeedback.tail<3>());
    }
    return {{"hands", std::move(hands)}};
}

namespace {
const bool registered = registerComponent<HandForceLogger>(
    {.tag = "HandForceLogger",
     .description = "Writes the feedback force K (x - x_ref) of the HandControllers below it to a CSV file, "
                    "one row per step (the paper's Fig. 5)"});
} // namespace

} // namespace flexgraph
