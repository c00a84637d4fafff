#include "framework/core/BaseData.h"

#include "framework/core/Base.h"
#include "framework/core/Data.h"

namespace flexgraph {

BaseData::BaseData(Base* owner, std::string name, std::string help, Kind kind)
    : owner_(owner)
    , name_(std::move(name))
    , help_(std::move(help))
    , kind_(kind) {
    if (owner_ != nullptr)
        owner_->registerField(*this);
}

void BaseData::setLinkText(std::string path) {
    linkText_ = std::move(path);
    isSet_ = true;
}

void BaseData::linkTo(const BaseData& source) {
    for (const BaseData* d = &source; d != nullptr; d = d->source_)
        if (d == this)
            throw ComponentError("field '" + name_ + "' is part of a cycle of links");
    source_ = &source;
    sourceVersionSeen_ = 0;
    try {
        pullFromSource();
    } catch (...) {
        source_ = nullptr;
        throw;
    }
}

namespace {
thread_local std::uint64_t fieldReadsOnThisThread = 0;
} // namespace

std::uint64_t BaseData::readsOnThisThread() {
    return fieldReadsOnThisThread;
}

void BaseData::pullFromSource() const {
    ++fieldReadsOnThisThread;
    if (source_ == nullptr || source_->version() == sourceVersionSeen_)
        return;
    // Record first: a cycle through links then ends instead of recursing.
    sourceVersionSeen_ = source_->version();
    copyFrom(*source_);
}

namespace rules {

Rule<std::string> oneOf(std::vector<std::string> choices) {
    std::string d = "one of:";
    for (const std::string& c : choices)
        d += " " + c;
    return {d, [choices, d](const std::string& v) {
                for (const std::string& c : choices)
                    if (c == v)
                        return std::string();
                return "'" + v + "' is not " + d + text::suggestion(v, choices);
            }};
}

} // namespace rules

} // namespace flexgraph
