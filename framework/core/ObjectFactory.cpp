#include "framework/core/ObjectFactory.h"

#include <algorithm>

#include "framework/core/Text.h"

namespace flexgraph {

namespace {

std::string canonicalStateTemplate(std::string_view t) {
    t = text::trim(t);
    if (t == "Vec3" || t == "Vec3d" || t == "Vec3Types" || t == "Vec3dTypes")
        return "Vec3d";
    if (t == "Vec1" || t == "Vec1d" || t == "Vec1Types" || t == "Vec1dTypes")
        return "Vec1d";
    if (t == "Vec2" || t == "Vec2d" || t == "Vec2Types" || t == "Vec2dTypes")
        return "Vec2d";
    if (t == "Rigid" || t == "Rigid3" || t == "Rigid3d" || t == "Rigid3Types" || t == "Rigid3dTypes")
        return "Rigid3d";
    if (t == "Rigid2" || t == "Rigid2d" || t == "Rigid2Types" || t == "Rigid2dTypes")
        return "Rigid2d";
    return std::string(t);
}

/// SOFA's state kinds that flexgraph has no state for, by their spellings.
const char* missingStateKind(std::string_view t) {
    t = text::trim(t);
    if (t == "Vec1f")
        return "1-D points in single precision";
    if (t == "Vec2f")
        return "2-D points in single precision";
    if (t == "Vec6" || t == "Vec6d" || t == "Vec6f")
        return "6-D vectors";
    if (t == "Rigid2f")
        return "2-D rigid frames in single precision";
    return nullptr;
}

} // namespace

std::string canonicalTemplate(std::string_view t) {
    // Two-sided components (mappings) write "In,Out": each side canonical.
    if (const std::size_t comma = t.find(','); comma != std::string_view::npos)
        return canonicalStateTemplate(t.substr(0, comma)) + "," + canonicalTemplate(t.substr(comma + 1));
    return canonicalStateTemplate(t);
}

bool isStateTemplate(std::string_view t) {
    if (const std::size_t comma = t.find(','); comma != std::string_view::npos)
        return isStateTemplate(t.substr(0, comma)) && isStateTemplate(t.substr(comma + 1));
    const std::string c = canonicalStateTemplate(t);
    return c == "Vec1d" || c == "Vec2d" || c == "Vec3d" || c == "Rigid3d" || c == "Rigid2d";
}

std::optional<std::string> missingStateKindProblem(std::string_view t) {
    std::string_view rest = t;
    while (true) {
        const std::size_t comma = rest.find(',');
        const std::string_view part = text::trim(rest.substr(0, comma));
        if (const char* kind = missingStateKind(part))
            return "template " + text::quoted(t) + " names SOFA's " + std::string(kind) + " (" + std::string(part) +
                   "), a state kind flexgraph does not have: flexgraph's states are Vec1d, Vec2d and Vec3d "
                   "(1-, 2- and 3-D points), Rigid2d and Rigid3d (2-D and 3-D rigid frames)";
        if (comma == std::string_view::npos)
            return std::nullopt;
        rest.remove_prefix(comma + 1);
    }
}

bool ObjectFactory::Entry::acceptsTemplate(std::string_view t) const {
    const std::string c = canonicalTemplate(t);
    if (canonicalTemplate(info.templateName) == c)
        return true;
    return std::any_of(info.templateAliases.begin(), info.templateAliases.end(),
                       [&](const std::string& a) { return canonicalTemplate(a) == c; });
}

ObjectFactory& ObjectFactory::instance() {
    static ObjectFactory factory;
    return factory;
}

bool ObjectFactory::add(ComponentInfo info, Creator create) {
    info.origin = currentOrigin_;
    for (const auto& e : entries_) {
        const bool sameTag = e->info.tag == info.tag || std::find(e->info.aliases.begin(), e->info.aliases.end(),
                                                                  info.tag) != e->info.aliases.end();
        if (sameTag && canonicalTemplate(e->info.templateName) == canonicalTemplate(info.templateName)) {
            registrationErrors_.push_back("component '" + info.tag +
                                          (info.templateName.empty() ? "" : "<" + info.templateName + ">") + "' from " +
                                          info.origin + " is already registered by " + e->info.origin);
            return false;
        }
    }
    entries_.push_back(std::make_unique<Entry>(Entry{std::move(info), std::move(create)}));
    return true;
}

std::vector<const ObjectFactory::Entry*> ObjectFactory::variants(std::string_view tag) const {
    std::vector<const Entry*> out;
    for (const auto& e : entries_) {
        const auto& a = e->info.aliases;
        if (e->info.tag == tag || std::find(a.begin(), a.end(), tag) != a.end())
            out.push_back(e.get());
    }
    return out;
}

std::vector<std::string> ObjectFactory::tags() const {
    std::vector<std::string> out;
    for (const auto& e : entries_)
        if (std::find(out.begin(), out.end(), e->info.tag) == out.end())
            out.push_back(e->info.tag);
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::string> ObjectFactory::tagsAndAliases() const {
    std::vector<std::string> out = tags();
    for (const auto& e : entries_)
        out.insert(out.end(), e->info.aliases.begin(), e->info.aliases.end());
    return out;
}

void ObjectFactory::relabel(std::size_t firstEntry, const std::string& origin) {
    for (std::size_t i = firstEntry; i < entries_.size(); ++i)
        entries_[i]->info.origin = origin;
}

void ObjectFactory::rollback(std::size_t entryCount, std::size_t errorCount) {
    if (entries_.size() > entryCount)
        entries_.erase(entries_.begin() + static_cast<std::ptrdiff_t>(entryCount), entries_.end());
    if (registrationErrors_.size() > errorCount)
        registrationErrors_.resize(errorCount);
}

std::unique_ptr<Component> ObjectFactory::create(const Entry& entry) const {
    std::unique_ptr<Component> c = entry.create();
    c->tag_ = entry.info.tag;
    c->templateName_ = entry.info.templateName;
    return c;
}

} // namespace flexgraph
