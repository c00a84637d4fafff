#include "framework/io/InputFile.h"

#include <filesystem>
#include <stdexcept>

namespace flexgraph {

std::uintmax_t requireRegularFile(const std::string& file, std::string_view what) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(file, ec); // follows links
    const auto refuse = [&](const char* reason) {
        return std::runtime_error(file + ": cannot open the " + std::string(what) + " (" + reason + ")");
    };
    if (status.type() == fs::file_type::not_found)
        throw refuse("no such file");
    if (ec)
        throw std::runtime_error(file + ": cannot open the " + std::string(what) + " (" + ec.message() + ")");
    if (status.type() == fs::file_type::directory)
        throw refuse("a folder");
    if (status.type() != fs::file_type::regular)
        throw refuse("not a regular file: a FIFO, socket or device");
    const std::uintmax_t size = fs::file_size(file, ec);
    if (ec)
        throw std::runtime_error(file + ": cannot open the " + std::string(what) + " (" + ec.message() + ")");
    return size;
}

} // namespace flexgraph
