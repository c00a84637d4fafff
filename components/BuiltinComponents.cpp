#include "components/BuiltinComponents.h"

#include "framework/core/ObjectFactory.h"

namespace flexgraph {

int builtinComponentCount() {
    int n = 0;
    for (const std::string& tag : ObjectFactory::instance().tags())
        for (const auto* v : ObjectFactory::instance().variants(tag))
            n += v->info.tag == tag && v->info.origin == "flexgraph";
    return n;
}

} // namespace flexgraph
