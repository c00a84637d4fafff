#pragma once
/// The lines of a text mesh file with their numbers, and located errors
/// ("FILE:LINE: what") for the readers of text formats (ObjReader, StlReader).
/// The file must be regular (checked before it is opened: a FIFO would block).

#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace flexgraph {

class TextLines {
public:
    /// `comment`: a character that starts a comment running to the end of the line (0: none).
    explicit TextLines(const std::string& file, char comment = 0);

    /// The next line's whitespace-separated words (without a trailing '\r'); false at the end of the file.
    bool next();
    const std::vector<std::string_view>& words() const { return words_; }
    const std::string& line() const { return line_; }
    int lineNumber() const { return lineNumber_; }
    const std::string& file() const { return file_; }

    [[noreturn]] void fail(const std::string& what) const { failAt(lineNumber_, what); }
    [[noreturn]] void failAt(int line, const std::string& what) const;
    /// A strict number (no trailing junk, nan, inf or overflow).
    double number(std::string_view word) const;

private:
    std::string file_;
    std::ifstream in_;
    std::string line_;
    std::vector<std::string_view> words_;
    int lineNumber_ = 0;
    char comment_ = 0;
};

} // namespace flexgraph
