#include "framework/core/Base.h"

namespace flexgraph {

Base::Base() = default;

BaseData* Base::findField(std::string_view nameOrAlias) const {
    for (BaseData* f : fields_)
        if (f->name() == nameOrAlias)
            return f;
    for (const auto& [alias, f] : aliases_)
        if (alias == nameOrAlias)
            return f;
    return nullptr;
}

std::vector<std::string> Base::fieldNames() const {
    std::vector<std::string> names;
    for (const BaseData* f : fields_)
        if (f->kind() == BaseData::Kind::Input)
            names.push_back(f->name());
    for (const auto& entry : aliases_)
        names.push_back(entry.first);
    return names;
}

} // namespace flexgraph
