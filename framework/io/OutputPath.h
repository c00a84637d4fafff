#pragma once
/// Where a scene may write: only inside the run's output folder.
///
/// A scene is untrusted input (docs/architecture.md, "Trust model"). Every
/// path it names for writing (VTKExporter and HandForceLogger `filename`, and
/// component names that become file or folder names) must be relative, and
/// stay inside the output folder after normalisation. The rule is checked
/// twice: as a field rule when the scene is read (a located error), and again
/// where the path is joined to the output folder (insideOutputFolder), so a
/// value set from code or through a link cannot escape either.

#include <filesystem>
#include <string>
#include <string_view>

#include "framework/core/Data.h"

namespace flexgraph {

/// What is wrong with `relative` as a path for writing inside the output
/// folder, or "" when it is acceptable: it must be non-empty, relative, name a
/// file (not end in '/'), hold no ".." or "." component, no control
/// characters and no backslash.
std::string outputPathViolation(std::string_view relative);

/// `folder / relative`, after checking `relative` with outputPathViolation;
/// throws ComponentError saying why otherwise.
std::filesystem::path insideOutputFolder(const std::filesystem::path& folder, std::string_view relative);

namespace rules {

/// A FilePath field that names an output inside the run's output folder.
Rule<FilePath> outputFile();

} // namespace rules

} // namespace flexgraph
