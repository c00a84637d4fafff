#include <cstdio>

#include "framework/core/Link.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/plugin/PluginLoader.h"

#include "Commands.h"

namespace flexgraph::cli {

namespace {

void describeVariant(const ObjectFactory::Entry& entry);

void listComponents() {
    const ObjectFactory& factory = ObjectFactory::instance();
    for (const std::string& tag : factory.tags()) {
        const auto variants = factory.variants(tag);
        if (variants.front()->info.origin != "flexgraph")
            continue; // listed under its plugin below
        std::string templates;
        for (const auto* v : variants)
            if (!v->info.templateName.empty() && v->info.tag == tag)
                templates += (templates.empty() ? "" : "|") + v->info.templateName;
        std::printf("%-34s %s%s\n", tag.c_str(), variants.front()->info.description.c_str(),
                    templates.empty() ? "" : ("  [" + templates + "]").c_str());
    }
    // Each loaded plugin's components, in full: a plugin's users have no other documentation at hand.
    for (const LoadedPlugin& plugin : loadedPlugins()) {
        std::printf("\nplugin %s %s (%s): %s\n\n", plugin.name.c_str(), plugin.version.c_str(), plugin.path.c_str(),
                    plugin.description.c_str());
        for (std::size_t i = plugin.firstEntry; i < plugin.endEntry; ++i) {
            describeVariant(factory.entry(i));
            std::printf("\n");
        }
    }
}

/// Each field of `base`: name, type, default, accepted values and help; then the aliases.
void describeFields(const Base& base) {
    for (const BaseData* f : base.fields()) {
        const bool output = f->kind() == BaseData::Kind::Output;
        std::string line = "  " + f->name() + " (" + f->typeName() + (output ? ", output" : "") + ")";
        const std::string def = f->defaultText();
        if (!output && !def.empty())
            line += " = " + (def.size() > 40 ? def.substr(0, 40) + "..." : def);
        if (!f->ruleText().empty())
            line += "  [" + f->ruleText() + "]";
        std::printf("%s\n      %s\n", line.c_str(), f->help().c_str());
    }
    for (const auto& [alias, field] : base.aliases())
        std::printf("  %s: another name for %s\n", alias.c_str(), field->name().c_str());
}

void describeVariant(const ObjectFactory::Entry& entry) {
    const auto component = ObjectFactory::instance().create(entry);
    std::printf("%s%s — %s\n", entry.info.tag.c_str(),
                entry.info.templateName.empty() ? "" : ("<" + entry.info.templateName + ">").c_str(),
                entry.info.description.c_str());
    if (!entry.info.aliases.empty()) {
        std::string a;
        for (const auto& s : entry.info.aliases)
            a += (a.empty() ? "" : ", ") + s;
        std::printf("  also written: %s\n", a.c_str());
    }
    std::printf("  from: %s\n", entry.info.origin.c_str());
    describeFields(*component);
}

/// The fields of a node: the scene's <Node> (dt, gravity, endTime, ...).
void describeNode() {
    const Node node("root");
    std::printf("Node — a node of the scene graph; the root's fields set the whole scene (dt, gravity, endTime)\n");
    describeFields(node);
}

} // namespace

int doc(const std::string& tag) {
    if (tag.empty()) {
        listComponents();
        return 0;
    }
    if (tag == "Node") {
        describeNode();
        return 0;
    }
    const auto variants = ObjectFactory::instance().variants(tag);
    if (variants.empty()) {
        std::fprintf(stderr, "flexgraph: error: unknown component '%s'%s\n", tag.c_str(),
                     text::suggestion(tag, ObjectFactory::instance().tagsAndAliases()).c_str());
        return 1;
    }
    for (const auto* v : variants) {
        describeVariant(*v);
        std::printf("\n");
    }
    return 0;
}

} // namespace flexgraph::cli
