#include "framework/io/OutputPath.h"

namespace flexgraph {

std::string outputPathViolation(std::string_view relative) {
    if (relative.empty())
        return "is empty";
    if (relative.front() == '/')
        return "is absolute: a scene writes only inside the run's output folder (--output)";
    if (relative.back() == '/')
        return "names a folder, not a file";
    for (unsigned char c : relative) {
        if (c < 0x20 || c == 0x7f)
            return "holds a control character";
        if (c == '\\')
            return "holds a backslash";
    }
    for (std::size_t start = 0; start <= relative.size();) {
        const std::size_t end = std::min(relative.find('/', start), relative.size());
        const std::string_view part = relative.substr(start, end - start);
        if (part == "..")
            return "holds '..': a scene writes only inside the run's output folder (--output)";
        if (part == "." || part.empty())
            return "holds an empty or '.' component";
        start = end + 1;
    }
    return {};
}

std::filesystem::path insideOutputFolder(const std::filesystem::path& folder, std::string_view relative) {
    if (const std::string why = outputPathViolation(relative); !why.empty())
        throw ComponentError("the output path '" + std::string(relative) + "' " + why);
    return folder / std::filesystem::path(relative);
}

namespace rules {

Rule<FilePath> outputFile() {
    return {"a relative path inside the output folder (no '..', not absolute)", [](const FilePath& p) {
                if (p.text.empty())
                    return std::string(); // the component's default name
                const std::string why = outputPathViolation(p.text);
                return why.empty() ? why : "the output path '" + p.text + "' " + why;
            }};
}

} // namespace rules

} // namespace flexgraph
