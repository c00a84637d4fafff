#pragma once
/// Diagnostics for scene authors: every user error names the file, the line and
/// the component path, so that a message can be acted on without a debugger.

#include <stdexcept>
#include <string>
#include <vector>

namespace flexgraph {

/// Where a node or component was written in a scene file.
struct SourceLocation {
    std::string file; ///< Path of the scene file as given by the user.
    int line = 0;     ///< 1-based line; 0 when the object was not read from a file.

    bool known() const { return !file.empty(); }
};

enum class Severity { Notice, Warning, Error };

/// One message for the scene author.
struct Diagnostic {
    Severity severity = Severity::Error;
    SourceLocation where;
    std::string componentPath; ///< e.g. "/root/beam/mass"; empty when not known.
    std::string message;

    /// "file:line: error: /root/beam/mass: message".
    std::string format() const;
};

/// Thrown for any problem with what the user wrote or asked for. It carries one
/// or more diagnostics; callers print them and exit non-zero.
class SceneError : public std::runtime_error {
public:
    explicit SceneError(std::vector<Diagnostic> diagnostics);
    SceneError(SourceLocation where, std::string componentPath, std::string message);

    const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

private:
    std::vector<Diagnostic> diagnostics_;
};

/// Thrown by component code that knows what went wrong but not where the
/// component sits in the scene; the framework adds file, line and path.
class ComponentError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Collects diagnostics so that a loader or `flexgraph check` can report every
/// problem at once instead of stopping at the first.
class Diagnostics {
public:
    void add(Diagnostic d);
    void error(const SourceLocation& where, const std::string& path, std::string message);
    void warning(const SourceLocation& where, const std::string& path, std::string message);
    void notice(const SourceLocation& where, const std::string& path, std::string message);
    void append(const SceneError& e);

    bool hasErrors() const { return errorCount_ > 0; }
    int errorCount() const { return errorCount_; }
    const std::vector<Diagnostic>& all() const { return items_; }

    /// Throws a SceneError holding the errors if there are any.
    void throwIfErrors() const;

private:
    std::vector<Diagnostic> items_;
    int errorCount_ = 0;
};

} // namespace flexgraph
