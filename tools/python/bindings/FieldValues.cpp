/// Field values between Python and C++.
///
/// Writing: a Python value becomes the text an XML attribute would hold
/// (numbers in shortest round-trip form, sequences and numpy arrays
/// flattened, "@path" a link), and is set with the scene file's rules
/// (setFieldFromText): the same validation, the same messages.
///
/// Reading: scalars and strings as Python values; lists of numbers as numpy
/// arrays, one row per item (a list of Vec3 is (n, 3), of Triangle (n, 3) of
/// uint32). A MechanicalObject's Vec3 state vectors (position, velocity,
/// ...) of an initialised simulation are read-only views of the C++ memory:
/// they follow the simulation step by step. Assign the field to change it.
/// A view stays valid as long as Python holds it (it keeps the scene
/// alive); after an assignment of another length it keeps showing the old
/// values, so read the field again. Everything else is a copy.

#include "FieldValues.h"

#include <cmath>
#include <cstring>
#include <pybind11/numpy.h>

#include "framework/core/Messages.h"
#include "framework/core/Text.h"
#include "framework/io/SceneLoader.h"
#include "framework/mechanics/MechanicalState.h"

namespace flexgraph::python {

namespace {

/// The numbers per item of a list type ("list of Vec3" -> 3), 0 if not a list of numbers.
int itemSize(const std::string& typeName) {
    static const std::pair<const char*, int> sizes[] = {
        {"list of scalar", 1},   {"list of Vec1", 1},       {"list of Vec2", 2},   {"list of Vec3", 3},
        {"list of Vec6", 6},     {"list of Rigid3", 7},     {"list of Rigid2", 3}, {"list of Edge", 2},
        {"list of Triangle", 3}, {"list of Quad/Tetra", 4}, {"list of Hexa", 8},   {"list of indices", 1},
        {"list of numbers", 1}};
    for (const auto& [name, size] : sizes)
        if (typeName == name)
            return size;
    return 0;
}

/// The numbers of a single tuple type ("Vec3" -> 3), 0 if not one.
int tupleSize(const std::string& typeName) {
    static const std::pair<const char*, int> sizes[] = {{"Vec1", 1},   {"Vec2", 2},   {"Vec3", 3},   {"Vec6", 6},
                                                        {"Rigid3", 7}, {"Rigid2", 3}, {"numbers", 0}};
    for (const auto& [name, size] : sizes)
        if (typeName == name)
            return size;
    return -1;
}

bool isIntegerList(const std::string& typeName) {
    return typeName == "list of indices" || typeName == "list of Edge" || typeName == "list of Triangle" ||
           typeName == "list of Quad/Tetra" || typeName == "list of Hexa";
}

[[noreturn]] void throwField(const FieldTarget& field, const std::string& why) {
    throw FieldFailure{SceneError(callerLocation(), field.ownerPath,
                                  "bad value for '" + field.name + "'" +
                                      (field.typeName.empty() ? "" : " (" + field.typeName + ")") + ": " + why)};
}

void appendNumber(std::string& out, const py::handle& x, const FieldTarget& field) {
    if (!out.empty())
        out += ' ';
    if (py::isinstance<py::bool_>(x)) {
        out += x.cast<bool>() ? "1" : "0";
    } else if (py::isinstance<py::int_>(x)) {
        out += py::str(x).cast<std::string>();
    } else if (py::isinstance<py::float_>(x)) {
        text::appendDouble(out, x.cast<double>());
    } else {
        throwField(field, "expected numbers, got a " + py::str(py::type::of(x).attr("__name__")).cast<std::string>());
    }
}

/// A numpy array's numbers as text, after checking its dtype and shape.
std::string arrayText(const py::array& a, const FieldTarget& field) {
    const char kind = a.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b')
        throwField(field, "expected an array of numbers, got dtype " + py::str(a.dtype()).cast<std::string>());
    // A field not yet known (a component being created) takes any (n, k) array: the loader checks its text.
    const int per = field.typeName.empty() ? -1 : itemSize(field.typeName);
    if (a.ndim() > 2 || (a.ndim() == 2 && per > 0 && a.shape(1) != per) || (a.ndim() == 2 && per == 0))
        throwField(field, "an array of shape " + py::str(py::object(a.attr("shape"))).cast<std::string>() +
                              (per > 0 ? " (expected (n, " + std::to_string(per) + "))" : ""));
    const py::array flat = py::array(a.attr("reshape")(-1));
    std::string out;
    if (kind == 'f') {
        const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>(flat);
        for (py::ssize_t i = 0; i < values.size(); ++i) {
            if (!out.empty())
                out += ' ';
            text::appendDouble(out, values.at(i));
        }
    } else {
        const auto values = py::array_t<long long, py::array::c_style | py::array::forcecast>(flat);
        for (py::ssize_t i = 0; i < values.size(); ++i) {
            if (!out.empty())
                out += ' ';
            out += std::to_string(values.at(i));
        }
    }
    return out;
}

/// Lists, tuples, ranges, arrays, generators: anything iterable but a string or a mapping.
bool isSequence(const py::handle& x) {
    return !py::isinstance<py::str>(x) && !py::isinstance<py::bytes>(x) && !py::isinstance<py::dict>(x) &&
           py::hasattr(x, "__iter__");
}

void appendSequence(std::string& out, const py::handle& seq, const FieldTarget& field, int depth) {
    if (depth > 2)
        throwField(field, "a sequence nested more than two deep");
    for (const py::handle item : seq) {
        if (py::isinstance<py::str>(item)) {
            if (!out.empty())
                out += ' ';
            out += item.cast<std::string>();
        } else if (isSequence(item)) {
            appendSequence(out, item, field, depth + 1);
        } else {
            appendNumber(out, item, field);
        }
    }
}

} // namespace

FieldTarget targetOf(const BaseData& field) {
    return {field.owner()->path(), field.name(), field.typeName()};
}

void emitNotices(const Diagnostics& notices) {
    for (const Diagnostic& d : notices.all())
        messages::emit(d);
}

std::string valueText(const py::handle& value, const FieldTarget& field) {
    if (py::isinstance<py::str>(value))
        return value.cast<std::string>();
    if (py::isinstance<py::bool_>(value) || py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) {
        std::string out;
        appendNumber(out, value, field);
        return out;
    }
    if (py::isinstance<py::array>(value))
        return arrayText(py::reinterpret_borrow<py::array>(value), field);
    if (isSequence(value)) {
        std::string out;
        appendSequence(out, value, field, 1);
        return out;
    }
    if (py::hasattr(value, "__float__") && !py::hasattr(value, "__len__")) { // numpy scalars
        std::string out;
        text::appendDouble(out, value.attr("__float__")().cast<double>());
        return out;
    }
    throwField(field, "a Python " + py::str(py::type::of(value).attr("__name__")).cast<std::string>() +
                          " is not a field value (numbers, sequences, numpy arrays, strings, '@path' links)");
}

namespace {

/// A MechanicalState's Vec3 vector field (its length is fixed once the
/// simulation is compiled), or nullptr.
Data<std::vector<Vec3>>* stateVector(BaseData& field) {
    if (dynamic_cast<const MechanicalState*>(field.owner()) == nullptr)
        return nullptr;
    return dynamic_cast<Data<std::vector<Vec3>>*>(&field);
}

py::object readOnlyView(const std::vector<Vec3>& v, const ScenePtr& scene) {
    // The capsule keeps the scene, and so the vector's owner, alive.
    auto* keep = new ScenePtr(scene);
    const py::capsule owner(keep, [](void* p) { delete static_cast<ScenePtr*>(p); });
    py::array_t<double> view({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}},
                             {static_cast<py::ssize_t>(sizeof(Vec3)), static_cast<py::ssize_t>(sizeof(double))},
                             v.empty() ? nullptr : const_cast<double*>(v.front().data()), owner);
    view.attr("flags").attr("writeable") = false;
    return view;
}

py::object numbersFromText(const BaseData& field, int per) {
    const std::string text = field.text();
    const auto tokens = text::tokens(text);
    const bool integers = isIntegerList(field.typeName());
    if (integers) {
        py::array_t<std::uint32_t> out(static_cast<py::ssize_t>(tokens.size()));
        for (std::size_t i = 0; i < tokens.size(); ++i)
            out.mutable_at(static_cast<py::ssize_t>(i)) =
                static_cast<std::uint32_t>(std::stoul(std::string(tokens[i])));
        return per > 1 ? py::object(out.attr("reshape")(-1, per)) : py::object(out);
    }
    py::array_t<double> out(static_cast<py::ssize_t>(tokens.size()));
    for (std::size_t i = 0; i < tokens.size(); ++i)
        out.mutable_at(static_cast<py::ssize_t>(i)) = std::strtod(std::string(tokens[i]).c_str(), nullptr);
    return per > 1 ? py::object(out.attr("reshape")(-1, per)) : py::object(out);
}

} // namespace

py::object fieldValue(BaseData& field, const ScenePtr& scene) {
    if (field.asLink() != nullptr)
        return py::str(field.text());
    const std::string type = field.typeName();
    if (scene->initialized())
        if (const Data<std::vector<Vec3>>* v = stateVector(field))
            return readOnlyView(v->value(), scene);
    if (auto* d = dynamic_cast<const Data<double>*>(&field))
        return py::float_(d->value());
    if (auto* d = dynamic_cast<const Data<int>*>(&field))
        return py::int_(d->value());
    if (auto* d = dynamic_cast<const Data<unsigned>*>(&field))
        return py::int_(d->value());
    if (auto* d = dynamic_cast<const Data<bool>*>(&field))
        return py::bool_(d->value());
    if (auto* d = dynamic_cast<const Data<std::string>*>(&field))
        return py::str(d->value());
    if (type == "file path")
        return py::str(field.text());
    if (type == "list of words") {
        py::list words;
        for (const auto& w : text::tokens(field.text()))
            words.append(py::str(std::string(w)));
        return words;
    }
    if (const int per = itemSize(type); per > 0)
        return numbersFromText(field, per);
    if (const int n = tupleSize(type); n >= 0)
        return numbersFromText(field, 1);
    return py::str(field.text());
}

namespace {

void assign(BaseData& field, const std::string& text) {
    Diagnostics notices;
    try {
        setFieldFromText(*field.owner(), field.name(), text, callerLocation(), notices);
    } catch (const SceneError& e) {
        throw FieldFailure{e};
    }
    emitNotices(notices);
}

/// A state's fields change during a run only on the independent states of
/// the compiled systems: a mapped state follows its mapping, a state that no
/// solver animates keeps what init read.
void requireAnimatedState(const BaseData& field, const Simulation& sim) {
    const auto* state = dynamic_cast<const MechanicalState*>(field.owner());
    if (state == nullptr)
        return;
    for (const auto& system : sim.compiled().systems)
        for (const MechanicalState* s : system->states)
            if (s == state)
                return;
    throwUsage(state->path() +
               " is not animated by an ODE solver of its own (a mapped state, or one no solver "
               "moves): its '" +
               field.name() + "' cannot change during a run");
}

/// During a run: the write, then the component's applyFieldChange, or the
/// old value back. A viewed state vector keeps its storage: the new values
/// are copied into it, so that numpy views taken earlier show them.
void assignDuringRun(BaseData& field, const std::string& text, const Simulation& sim) {
    requireAnimatedState(field, sim);
    auto* component = dynamic_cast<Component*>(field.owner());
    Data<std::vector<Vec3>>* viewed = stateVector(field);
    std::vector<Vec3> storage;
    std::string previous;
    if (viewed != nullptr)
        storage = viewed->value(); // a copy; the viewed buffer stays in place below
    else
        previous = field.text();
    const auto restore = [&] {
        if (viewed != nullptr)
            std::copy(storage.begin(), storage.end(), viewed->edit().begin());
        else
            field.parse(previous);
    };
    std::vector<Vec3>* buffer = viewed != nullptr ? &viewed->edit() : nullptr;
    std::vector<Vec3> original;
    if (buffer != nullptr)
        original.swap(*buffer); // the viewed storage, set aside while the text is parsed
    try {
        assign(field, text);
    } catch (...) {
        if (buffer != nullptr)
            buffer->swap(original);
        throw;
    }
    if (buffer != nullptr) {
        if (const std::size_t points = original.size(); buffer->size() != points) {
            buffer->swap(original);
            throw FieldFailure{
                SceneError(callerLocation(), field.owner()->path(),
                           "'" + field.name() + "' keeps its " + std::to_string(points) + " points during a run")};
        }
        std::copy(buffer->begin(), buffer->end(), original.begin());
        buffer->swap(original);
    }
    bool applied = false;
    try {
        applied = component != nullptr && component->applyFieldChange(field);
    } catch (const ComponentError& e) {
        restore();
        throw FieldFailure{SceneError(callerLocation(), field.owner()->path(), e.what())};
    }
    if (!applied) {
        restore();
        throwUsage(field.owner()->path() + " reads '" + field.name() +
                   "' at init only: a change during a run would have no effect");
    }
}

} // namespace

void setFieldValue(BaseData& field, const py::handle& value, const ScenePtr& scene) {
    scene->requireEditable(false);
    const std::string text = valueText(value, targetOf(field));
    if (scene->initialized())
        assignDuringRun(field, text, *scene->simulation());
    else
        assign(field, text);
}

} // namespace flexgraph::python
