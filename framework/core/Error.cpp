#include "framework/core/Error.h"

#include <utility>

namespace flexgraph {

namespace {

const char* severityLabel(Severity s) {
    switch (s) {
    case Severity::Notice:
        return "notice";
    case Severity::Warning:
        return "warning";
    case Severity::Error:
        return "error";
    }
    return "error";
}

std::string joinMessages(const std::vector<Diagnostic>& ds) {
    std::string text;
    for (const Diagnostic& d : ds) {
        if (d.severity != Severity::Error)
            continue;
        if (!text.empty())
            text += '\n';
        text += d.format();
    }
    return text;
}

} // namespace

std::string Diagnostic::format() const {
    std::string text;
    if (where.known()) {
        text += where.file;
        if (where.line > 0)
            text += ':' + std::to_string(where.line);
        text += ": ";
    }
    text += severityLabel(severity);
    text += ": ";
    if (!componentPath.empty())
        text += componentPath + ": ";
    text += message;
    return text;
}

SceneError::SceneError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(joinMessages(diagnostics))
    , diagnostics_(std::move(diagnostics)) {
}

SceneError::SceneError(SourceLocation where, std::string componentPath, std::string message)
    : SceneError(std::vector<Diagnostic>{
          Diagnostic{Severity::Error, std::move(where), std::move(componentPath), std::move(message)}}) {
}

void Diagnostics::add(Diagnostic d) {
    if (d.severity == Severity::Error)
        ++errorCount_;
    items_.push_back(std::move(d));
}

void Diagnostics::error(const SourceLocation& where, const std::string& path, std::string message) {
    add({Severity::Error, where, path, std::move(message)});
}

void Diagnostics::warning(const SourceLocation& where, const std::string& path, std::string message) {
    add({Severity::Warning, where, path, std::move(message)});
}

void Diagnostics::notice(const SourceLocation& where, const std::string& path, std::string message) {
    add({Severity::Notice, where, path, std::move(message)});
}

void Diagnostics::append(const SceneError& e) {
    for (const Diagnostic& d : e.diagnostics())
        add(d);
}

void Diagnostics::throwIfErrors() const {
    if (!hasErrors())
        return;
    std::vector<Diagnostic> errors;
    for (const Diagnostic& d : items_)
        if (d.severity == Severity::Error)
            errors.push_back(d);
    throw SceneError(std::move(errors));
}

} // namespace flexgraph
