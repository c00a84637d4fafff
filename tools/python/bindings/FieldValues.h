#pragma once
/// Field values between Python and C++ (FieldValues.cpp says how).

#include <string>

#include "Scene.h"

namespace flexgraph::python {

/// What a value is for, in messages: a field, or an attribute of a
/// component not yet created (typeName empty).
struct FieldTarget {
    std::string ownerPath, name, typeName;
};
FieldTarget targetOf(const BaseData& field);

/// The text an XML attribute would hold for `value`; raises FieldError.
std::string valueText(const py::handle& value, const FieldTarget& field);
/// The field's value for Python: a number, string, list or numpy array.
py::object fieldValue(BaseData& field, const ScenePtr& scene);
/// Sets the field as an attribute would; raises FieldError, and leaves it as it was.
void setFieldValue(BaseData& field, const py::handle& value, const ScenePtr& scene);
/// Prints notices (display-only attributes ignored, ...) as the command line does.
void emitNotices(const Diagnostics& notices);

} // namespace flexgraph::python
