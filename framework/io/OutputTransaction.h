#pragma once
/// A run's outputs as one transaction (docs/architecture.md, "The output
/// transaction").
///
/// Components write into a private staging folder inside the output folder,
/// `<output>/.flexgraph-staging-<pid>-<n>`, which the running process holds
/// locked (flock). Only when the run succeeds are the staged files moved into
/// the output folder (`commit`), each by an atomic rename; the files that the
/// previous committed run wrote there and this one did not (its manifest,
/// `.flexgraph-outputs.json`) are then removed, so the folder holds one run's
/// outputs, never a mix. When the run fails (`fail`), the previous outputs
/// stay untouched: the staged files move to `<output>/failed-run/`, kept for
/// inspection, and `<output>/failed.json` says what failed, at which step and
/// simulated time. A staging folder whose process died (kill -9) is no longer
/// locked: the next transaction in that folder removes it. Nothing outside the
/// output folder is ever written or removed.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace flexgraph {

class OutputTransaction {
public:
    /// Creates `folder` if needed, removes stale staging folders in it and
    /// opens a fresh staging folder; throws std::runtime_error naming the folder.
    explicit OutputTransaction(std::filesystem::path folder);
    OutputTransaction(const OutputTransaction&) = delete;
    OutputTransaction& operator=(const OutputTransaction&) = delete;
    /// Removes the staging folder if neither commit nor fail was called.
    ~OutputTransaction();

    const std::filesystem::path& folder() const { return folder_; }
    /// Where the run writes its outputs until commit.
    const std::filesystem::path& staging() const { return staging_; }

    /// Throws std::runtime_error when commit could not move a staged file: a
    /// folder stands where the run wrote a file, or a file where it wrote a
    /// folder. Lets two transactions check before either commits.
    void checkCommit() const;
    /// Moves the staged files into the output folder and removes the previous
    /// run's files that this run did not write again, then any earlier
    /// failed.json and failed-run/. Throws std::runtime_error, before moving
    /// anything, when a staged file would replace a folder (or a folder a file).
    void commit();
    /// Keeps the staged files in `<folder>/failed-run/` and writes `failure`
    /// (with "outputs": "failed-run/") to `<folder>/failed.json`; the previous
    /// outputs are untouched. Never throws: a failure to record the failure is
    /// printed to stderr.
    void fail(nlohmann::ordered_json failure);

    /// Names of the files and folders a transaction keeps in its folder.
    static constexpr const char* manifestName = ".flexgraph-outputs.json";
    static constexpr const char* failureName = "failed.json";
    static constexpr const char* failedRunName = "failed-run";
    static constexpr const char* stagingPrefix = ".flexgraph-staging-";

private:
    std::filesystem::path folder_;
    std::filesystem::path staging_;
    int lockFd_ = -1; ///< holds the staging folder's lock while the run lives
    bool finished_ = false;
};

/// Removes, in `folder`, temporary files `<target>.tmp<pid>` left by
/// writeFileAtomically in a process that no longer runs (killed mid-write), for
/// each target name given, or for any name when `targets` is empty (in an
/// output folder, where only flexgraph writes such names). Other files are
/// never touched.
void removeStaleTemporaries(const std::filesystem::path& folder, const std::vector<std::string>& targets);

} // namespace flexgraph
