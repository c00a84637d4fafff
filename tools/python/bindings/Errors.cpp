/// C++ errors as Python exceptions. Each carries the message, and a scene's
/// error its diagnostics: a list of dicts (file, line, path, message) and
/// the first one's file, line and path as attributes.
///   flexgraph.Error        the base of all below
///   flexgraph.SceneError   a scene that does not load or initialise, a bad value
///   flexgraph.SolverError  a step that fails (a diverging Newton solve)
///   flexgraph.UsageError   a call out of order: stepping before init, editing while stepping
///   flexgraph.FieldError   a Python value a field cannot take (wrong shape or type); also a ValueError

#include <stdexcept>

#include "Scene.h"

namespace flexgraph::python {

namespace {

/// A C++ exception for the module's own misuse errors.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

py::object errorType, sceneErrorType, solverErrorType, usageErrorType, fieldErrorType;

py::list diagnosticsList(const SceneError& e) {
    py::list out;
    for (const Diagnostic& d : e.diagnostics()) {
        py::dict item;
        item["file"] = d.where.file;
        item["line"] = d.where.line;
        item["path"] = d.componentPath;
        item["message"] = d.message;
        out.append(item);
    }
    return out;
}

void raise(const py::object& type, const SceneError& e) {
    py::object instance = type(e.what());
    const py::list diagnostics = diagnosticsList(e);
    instance.attr("diagnostics") = diagnostics;
    const bool any = !e.diagnostics().empty();
    instance.attr("file") = any ? py::cast(e.diagnostics().front().where.file) : py::none();
    instance.attr("line") = any ? py::cast(e.diagnostics().front().where.line) : py::none();
    instance.attr("path") = any ? py::cast(e.diagnostics().front().componentPath) : py::none();
    PyErr_SetObject(type.ptr(), instance.ptr());
}

} // namespace

[[noreturn]] void throwUsage(const std::string& message) {
    throw UsageError(message);
}

void bindErrors(py::module_& m) {
    errorType = py::reinterpret_borrow<py::object>(PyErr_NewException("flexgraph.Error", PyExc_RuntimeError, nullptr));
    sceneErrorType =
        py::reinterpret_borrow<py::object>(PyErr_NewException("flexgraph.SceneError", errorType.ptr(), nullptr));
    solverErrorType =
        py::reinterpret_borrow<py::object>(PyErr_NewException("flexgraph.SolverError", sceneErrorType.ptr(), nullptr));
    usageErrorType =
        py::reinterpret_borrow<py::object>(PyErr_NewException("flexgraph.UsageError", errorType.ptr(), nullptr));
    const py::tuple fieldBases = py::make_tuple(sceneErrorType, py::reinterpret_borrow<py::object>(PyExc_ValueError));
    fieldErrorType =
        py::reinterpret_borrow<py::object>(PyErr_NewException("flexgraph.FieldError", fieldBases.ptr(), nullptr));
    m.attr("Error") = errorType;
    m.attr("SceneError") = sceneErrorType;
    m.attr("SolverError") = solverErrorType;
    m.attr("UsageError") = usageErrorType;
    m.attr("FieldError") = fieldErrorType;
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p)
                std::rethrow_exception(p);
        } catch (const SolverFailure& e) {
            raise(solverErrorType, e.error);
        } catch (const FieldFailure& e) {
            raise(fieldErrorType, e.error);
        } catch (const SceneError& e) {
            raise(sceneErrorType, e);
        } catch (const ComponentError& e) {
            PyErr_SetString(sceneErrorType.ptr(), e.what());
        } catch (const UsageError& e) {
            PyErr_SetString(usageErrorType.ptr(), e.what());
        }
    });
}

} // namespace flexgraph::python
