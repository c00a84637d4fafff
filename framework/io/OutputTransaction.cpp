#include "framework/io/OutputTransaction.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <sys/file.h>
#include <unistd.h>

#include "framework/io/AtomicFile.h"
#include "framework/io/OutputPath.h"

namespace flexgraph {

namespace {

namespace fs = std::filesystem;

constexpr const char* lockName = ".lock";

/// True while process `pid` exists (it may belong to another user).
bool processAlive(long pid) {
    return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

/// The number after `prefix` in `name` (up to `end`, or the end of `name`), or
/// -1 when `name` is not prefix + digits [+ end + anything].
long numberAfter(const std::string& name, const std::string& prefix, char end = '\0') {
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0)
        return -1;
    std::string digits = name.substr(prefix.size());
    if (end != '\0')
        digits = digits.substr(0, digits.find(end));
    if (digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return -1;
    return std::stol(digits);
}

/// Locks `staging`/.lock without waiting: returns its descriptor, or -1 when another process holds it.
int tryLock(const fs::path& staging, bool create) {
    const int fd = ::open((staging / lockName).c_str(), O_RDWR | O_CLOEXEC | O_NOFOLLOW | (create ? O_CREAT : 0), 0600);
    if (fd < 0)
        return -1;
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        ::close(fd);
        return -1;
    }
    return fd;
}

/// Removes the staging folders in `folder` whose run has ended without commit or fail.
void removeStaleStaging(const fs::path& folder) {
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
        const std::string name = e.path().filename().string();
        const long pid = numberAfter(name, OutputTransaction::stagingPrefix, '-');
        if (pid < 0 || e.is_symlink(ec) || !e.is_directory(ec))
            continue;
        const bool hasLock = fs::exists(e.path() / lockName, ec);
        const int fd = hasLock ? tryLock(e.path(), false) : -1;
        // Without a lock file the folder is being created, or its creator died before locking it.
        if (fd >= 0 || (!hasLock && !processAlive(pid)))
            fs::remove_all(e.path(), ec);
        if (fd >= 0)
            ::close(fd);
    }
}

/// The staged files, relative to `staging`, sorted (the lock file left out).
std::vector<std::string> stagedFiles(const fs::path& staging) {
    std::vector<std::string> files;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(staging)) {
        const std::string relative = e.path().lexically_relative(staging).generic_string();
        if (relative != lockName && !e.is_directory())
            files.push_back(relative);
    }
    std::sort(files.begin(), files.end());
    return files;
}

/// Why `relative` cannot be moved into `folder` ("" if it can): a folder stands where a file goes, or the reverse.
std::string conflict(const fs::path& folder, const std::string& relative) {
    std::error_code ec;
    if (fs::is_directory(fs::symlink_status(folder / relative, ec)))
        return "'" + (folder / relative).string() + "' is a folder, where the run wrote a file";
    for (fs::path p = fs::path(relative).parent_path(); !p.empty(); p = p.parent_path()) {
        const fs::file_status s = fs::symlink_status(folder / p, ec);
        if (fs::is_symlink(s))
            return "'" + (folder / p).string() + "' is a symbolic link; outputs are not written through links";
        if (fs::exists(s) && !fs::is_directory(s))
            return "'" + (folder / p).string() + "' is a file, where the run wrote a folder";
    }
    return {};
}

/// True when some folder on the way from `folder` to `folder/relative` is a symbolic link.
bool throughLink(const fs::path& folder, const std::string& relative) {
    std::error_code ec;
    for (fs::path p = fs::path(relative).parent_path(); !p.empty(); p = p.parent_path())
        if (fs::is_symlink(fs::symlink_status(folder / p, ec)))
            return true;
    return false;
}

/// The files the last committed run wrote, from its manifest (entries that would leave the folder are ignored).
std::vector<std::string> previousOutputs(const fs::path& folder) {
    std::vector<std::string> files;
    std::error_code ec;
    const fs::path manifest = folder / OutputTransaction::manifestName;
    if (!fs::is_regular_file(fs::symlink_status(manifest, ec)))
        return files;
    std::ifstream in(manifest, std::ios::binary);
    const auto json = nlohmann::json::parse(std::istreambuf_iterator<char>(in), {}, nullptr, false);
    if (!json.is_object() || !json.contains("files") || !json["files"].is_array())
        return files;
    for (const auto& f : json["files"])
        if (f.is_string() && outputPathViolation(f.get<std::string>()).empty())
            files.push_back(f.get<std::string>());
    return files;
}

/// Removes the regular file `folder/relative`: never a folder, and never through a symbolic link.
void removeOutputFile(const fs::path& folder, const std::string& relative) {
    std::error_code ec;
    const fs::path file = folder / relative;
    if (fs::is_regular_file(fs::symlink_status(file, ec)) && !throughLink(folder, relative))
        fs::remove(file, ec);
}

} // namespace

OutputTransaction::OutputTransaction(fs::path folder)
    : folder_(std::move(folder)) {
    ensureWritableDirectory(folder_.string());
    removeStaleStaging(folder_);
    removeStaleTemporaries(folder_, {}); // of runs before the staging folders, or of our own files here
    static int transactions = 0;         // several in one process get folders of their own
    staging_ = folder_ / (stagingPrefix + std::to_string(::getpid()) + "-" + std::to_string(++transactions));
    std::error_code ec;
    fs::remove_all(staging_, ec); // this process's own, from an earlier transaction
    if (!fs::create_directory(staging_, ec) || (lockFd_ = tryLock(staging_, true)) < 0)
        throw std::runtime_error("cannot create the staging folder '" + staging_.string() +
                                 "': " + (ec ? ec.message() : std::string(std::strerror(errno))));
}

OutputTransaction::~OutputTransaction() {
    if (!finished_) {
        std::error_code ec;
        fs::remove_all(staging_, ec);
    }
    if (lockFd_ >= 0)
        ::close(lockFd_);
}

void OutputTransaction::checkCommit() const {
    for (const std::string& f : stagedFiles(staging_))
        if (const std::string why = conflict(folder_, f); !why.empty())
            throw std::runtime_error("cannot save the run's outputs in " + folder_.string() + ": " + why);
}

void OutputTransaction::commit() {
    checkCommit();
    const std::vector<std::string> files = stagedFiles(staging_);
    syncFileSystem(staging_.string()); // the staged files reach the disk before they replace anything
    for (const std::string& f : files) {
        fs::create_directories((folder_ / f).parent_path());
        fs::rename(staging_ / f, folder_ / f);
    }
    const std::set<std::string> written(files.begin(), files.end());
    for (const std::string& old : previousOutputs(folder_))
        if (!written.count(old))
            removeOutputFile(folder_, old);
    writeFileAtomically((folder_ / manifestName).string(), nlohmann::ordered_json{{"files", files}}.dump(1) + "\n");
    std::error_code ec;
    removeOutputFile(folder_, failureName);
    fs::remove_all(folder_ / failedRunName, ec);
    fs::remove_all(staging_, ec);
    finished_ = true;
}

void OutputTransaction::fail(nlohmann::ordered_json failure) {
    finished_ = true;
    try {
        std::error_code ec;
        fs::remove(staging_ / lockName, ec);
        fs::remove_all(folder_ / failedRunName, ec);
        fs::rename(staging_, folder_ / failedRunName);
        failure["outputs"] = std::string(failedRunName) + "/";
        // A message may quote bytes of the scene that are not UTF-8: they are replaced here, not refused.
        writeFileAtomically((folder_ / failureName).string(),
                            failure.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "flexgraph: warning: cannot record the failure in %s: %s\n", folder_.c_str(), e.what());
    }
}

void removeStaleTemporaries(const fs::path& folder, const std::vector<std::string>& targets) {
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(folder.empty() ? fs::path(".") : folder, ec)) {
        const std::string name = e.path().filename().string();
        const std::size_t tmp = name.rfind(".tmp");
        if (tmp == std::string::npos || tmp == 0)
            continue;
        const std::string target = name.substr(0, tmp);
        const long pid = numberAfter(name, target + ".tmp");
        const bool ours = targets.empty() || std::find(targets.begin(), targets.end(), target) != targets.end();
        if (ours && pid >= 0 && !processAlive(pid) && e.is_regular_file(ec) && !e.is_symlink(ec))
            fs::remove(e.path(), ec);
    }
}

} // namespace flexgraph
