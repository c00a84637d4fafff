#include "framework/io/AtomicFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace flexgraph {

namespace fs = std::filesystem;

void writeFileAtomically(const std::string& path, std::string_view content, Durability durability) {
    const std::string temporary = path + ".tmp" + std::to_string(::getpid());
    std::FILE* f = std::fopen(temporary.c_str(), "wb");
    if (f == nullptr)
        throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
    const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size();
    const bool flushed = std::fflush(f) == 0 && (durability == Durability::AtCommit || ::fsync(::fileno(f)) == 0);
    const bool closed = std::fclose(f) == 0;
    if (!written || !flushed || !closed) {
        const int err = errno;
        std::remove(temporary.c_str());
        throw std::runtime_error("cannot write '" + path + "': " + std::strerror(err));
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        const int err = errno;
        std::remove(temporary.c_str());
        throw std::runtime_error("cannot write '" + path + "': " + std::strerror(err));
    }
}

void syncFileSystem(const std::string& folder) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    const bool synced = fd >= 0 && ::syncfs(fd) == 0;
    const int err = errno;
    if (fd >= 0)
        ::close(fd);
    if (!synced)
        throw std::runtime_error("cannot flush '" + folder + "' to disk: " + std::strerror(err));
}

void ensureWritableDirectory(const std::string& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec)
        throw std::runtime_error("cannot create output folder '" + dir + "': " + ec.message());
    if (!fs::is_directory(dir, ec))
        throw std::runtime_error("output path '" + dir + "' is not a folder");
    if (::access(dir.c_str(), W_OK | X_OK) != 0)
        throw std::runtime_error("output folder '" + dir + "' is not writable: " + std::strerror(errno));
}

} // namespace flexgraph
