#include "framework/io/VariantChoice.h"

#include "framework/core/SofaComponents.h"
#include "framework/core/Text.h"
#include "framework/mechanics/MechanicalState.h"

namespace flexgraph {

namespace {

const MechanicalState* nearestState(const Node& node) {
    for (const Node* n = &node; n != nullptr; n = n->parent())
        for (const auto& c : n->components())
            if (const auto* s = dynamic_cast<const MechanicalState*>(c.get()))
                return s;
    return nullptr;
}

std::string availableTemplates(const std::vector<const ObjectFactory::Entry*>& variants) {
    std::string known;
    for (const auto* v : variants)
        known += (known.empty() ? "" : ", ") + (v->info.templateName.empty() ? "(none)" : v->info.templateName);
    return known;
}

/// The variant for a template written in the scene; nullptr after reporting.
const ObjectFactory::Entry* variantForTemplate(const std::string& tag, std::string_view templ,
                                               const std::vector<const ObjectFactory::Entry*>& variants,
                                               const SourceLocation& where, const std::string& path,
                                               Diagnostics& diagnostics) {
    for (const auto* v : variants)
        if (v->acceptsTemplate(templ))
            return v;
    // SOFA templates masses on the state and its geometry type ("Vec3,Vec3"):
    // the same type twice names the one-sided variant.
    if (const std::size_t comma = templ.find(','); comma != std::string_view::npos)
        if (const std::string first = canonicalTemplate(templ.substr(0, comma));
            first == canonicalTemplate(templ.substr(comma + 1)))
            for (const auto* v : variants)
                if (v->info.templateName.find(',') == std::string::npos && v->acceptsTemplate(first))
                    return v;
    if (const auto problem = missingStateKindProblem(templ)) {
        diagnostics.error(where, path, *problem + " (<" + tag + "> here has: " + availableTemplates(variants) + ")");
        return nullptr;
    }
    // SOFA templates on the state type many components that flexgraph does
    // not template (they work on any state): the template says nothing more.
    if (variants.size() == 1 && variants.front()->info.templateName.empty() && isStateTemplate(templ)) {
        diagnostics.notice(where, path,
                           "template " + text::quoted(templ) + " ignored: flexgraph's <" + tag +
                               "> is not templated (it takes its state from its context)");
        return variants.front();
    }
    diagnostics.error(where, path,
                      "template " + text::quoted(templ) + " is not available for <" + tag +
                          ">; available: " + availableTemplates(variants));
    return nullptr;
}

} // namespace

void reportUnknownComponent(const std::string& tag, const SourceLocation& where, const std::string& path,
                            Diagnostics& diagnostics) {
    const std::string shown = "<" + text::abbreviated(tag) + ">";
    if (sofa::isMacro(tag)) {
        diagnostics.error(where, path,
                          "unknown component " + shown + ": one of SOFA's XML macros (examples/Objects/" +
                              text::abbreviated(tag) +
                              ".xml in SOFA's data folder), not found on the data search path (docs/scene-format.md)");
        return;
    }
    if (sofa::isComponent(tag)) {
        diagnostics.error(where, path, "unknown component " + shown + ": a SOFA component flexgraph does not provide");
        return;
    }
    diagnostics.error(where, path,
                      "unknown component " + shown + text::suggestion(tag, ObjectFactory::instance().tagsAndAliases()));
}

const ObjectFactory::Entry* chooseVariant(const std::string& tag, const char* templ, const Node& node,
                                          const SourceLocation& where, const std::string& path,
                                          Diagnostics& diagnostics) {
    const auto variants = ObjectFactory::instance().variants(tag);
    if (variants.empty()) {
        reportUnknownComponent(tag, where, path, diagnostics);
        return nullptr;
    }
    if (templ != nullptr && !text::trim(templ).empty())
        return variantForTemplate(tag, text::trim(templ), variants, where, path, diagnostics);
    if (variants.size() > 1 && variants.front()->info.templateFromContext)
        if (const MechanicalState* state = nearestState(node))
            for (const auto* v : variants)
                if (v->acceptsTemplate(state->templateName()))
                    return v;
    return variants.front();
}

} // namespace flexgraph
