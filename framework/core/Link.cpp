#include "framework/core/Link.h"

#include "framework/core/Text.h"

namespace flexgraph {

void BaseLink::parse(std::string_view textIn) {
    const std::string_view t = text::trim(textIn);
    if (t.size() < 2 || t.front() != '@')
        throw ParseError("a link is written '@path' (e.g. '@../loader'), got '" + std::string(t) + "'");
    path_ = std::string(t.substr(1));
    markWritten();
}

} // namespace flexgraph
