#include "framework/io/XmlTagScan.h"

#include <algorithm>
#include <cctype>
#include <vector>

namespace flexgraph::xml {

namespace {

/// Walks the text, keeping the line number of the current position.
class Cursor {
public:
    explicit Cursor(std::string_view text)
        : text_(text) {}

    bool done() const { return pos_ >= text_.size(); }
    bool startsWith(std::string_view s) const { return text_.substr(pos_).starts_with(s); }
    char peek() const { return done() ? '\0' : text_[pos_]; }
    int line() const { return line_; }

    void advance(std::size_t n = 1) {
        const std::size_t end = std::min(text_.size(), pos_ + n);
        line_ += static_cast<int>(std::count(text_.begin() + pos_, text_.begin() + end, '\n'));
        pos_ = end;
    }
    /// Moves past the next `terminator` (to the end when there is none).
    void skipPast(std::string_view terminator) {
        const std::size_t at = text_.find(terminator, pos_);
        advance(at == std::string_view::npos ? text_.size() - pos_ : at - pos_ + terminator.size());
    }
    /// Reads an XML name: everything up to white space, '/', '>' or the end.
    std::string name() {
        const std::size_t start = pos_;
        while (!done() && !isNameEnd(text_[pos_]))
            ++pos_;
        return std::string(text_.substr(start, pos_ - start));
    }
    /// Moves to the tag's closing '>', over quoted values; true when it was "/>".
    bool skipAttributes() {
        char previous = '\0';
        while (!done()) {
            const char c = peek();
            if (c == '"' || c == '\'') {
                advance();
                skipPast(std::string_view(&c, 1));
                previous = c;
                continue;
            }
            advance();
            if (c == '>')
                return previous == '/';
            previous = c;
        }
        return false;
    }

private:
    static bool isNameEnd(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '/' || c == '>'; }

    std::string_view text_;
    std::size_t pos_ = 0;
    int line_ = 1;
};

struct OpenElement {
    std::string name;
    int line;
};

/// Skips a markup construct that is not an element tag; false when there is none here.
bool skipNonElement(Cursor& c) {
    if (c.startsWith("<!--"))
        c.skipPast("-->");
    else if (c.startsWith("<![CDATA["))
        c.skipPast("]]>");
    else if (c.startsWith("<?"))
        c.skipPast("?>");
    else if (c.startsWith("<!"))
        c.skipAttributes(); // <!DOCTYPE ...>: its quoted parts may hold '>'
    else
        return false;
    return true;
}

/// XML names start with a letter, '_', ':' or a non-ASCII character.
bool startsName(char c) {
    const auto u = static_cast<unsigned char>(c);
    return std::isalpha(u) != 0 || c == '_' || c == ':' || u >= 0x80;
}

} // namespace

std::optional<MismatchedClose> findMismatchedClose(std::string_view xml) {
    Cursor c(xml);
    std::vector<OpenElement> open;
    while (!c.done()) {
        if (c.peek() != '<') {
            c.advance();
            continue;
        }
        if (skipNonElement(c))
            continue;
        const int line = c.line();
        if (c.startsWith("</")) {
            c.advance(2);
            std::string name = c.name();
            c.skipAttributes();
            if (open.empty())
                return MismatchedClose{line, std::move(name), "", 0};
            if (name != open.back().name)
                return MismatchedClose{line, std::move(name), open.back().name, open.back().line};
            open.pop_back();
            continue;
        }
        c.advance();
        if (!startsName(c.peek()))
            continue; // a stray '<' in text, not a tag
        std::string name = c.name();
        if (!c.skipAttributes())
            open.push_back({std::move(name), line});
    }
    return std::nullopt;
}

} // namespace flexgraph::xml
