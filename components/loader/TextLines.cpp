#include "components/loader/TextLines.h"

#include <stdexcept>

#include "framework/core/Text.h"
#include "framework/io/InputFile.h"

namespace flexgraph {

TextLines::TextLines(const std::string& file, char comment)
    : file_(file)
    , comment_(comment) {
    requireRegularFile(file_, "mesh file");
    in_.open(file_, std::ios::binary);
    if (!in_)
        throw std::runtime_error(file_ + ": cannot open the mesh file");
}

bool TextLines::next() {
    if (!std::getline(in_, line_))
        return false;
    ++lineNumber_;
    if (!line_.empty() && line_.back() == '\r')
        line_.pop_back();
    if (comment_ != 0)
        if (const std::size_t at = line_.find(comment_); at != std::string::npos)
            line_.erase(at);
    words_ = text::tokens(line_);
    return true;
}

void TextLines::failAt(int line, const std::string& what) const {
    throw std::runtime_error(file_ + ":" + std::to_string(line) + ": " + what);
}

double TextLines::number(std::string_view word) const {
    const auto v = text::parseDouble(word);
    if (!v)
        fail(text::quoted(word) + " is not a number");
    return *v;
}

} // namespace flexgraph
