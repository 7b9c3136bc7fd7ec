#include "evmc/core/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace evmc::core {

namespace {

long realWrite(int fd, const void* data, unsigned long size) { return static_cast<long>(::write(fd, data, size)); }

std::atomic<WriteFunction> g_write{&realWrite};

Diagnostic failure(const std::string& path, int error)
{
    Location where;
    where.file = path;
    switch (error) {
    case ENOSPC:
#ifdef EDQUOT
    case EDQUOT:
#endif
        return {where,
                {EVMC_MSG("cannot write the file: no space left on the device (the old file is unchanged)"), {}}};
    case EROFS: return {where, {EVMC_MSG("cannot write the file: the file system is read-only"), {}}};
    case EACCES:
    case EPERM: return {where, {EVMC_MSG("cannot write the file: permission denied"), {}}};
    case ENOENT:
    case ENOTDIR: return {where, {EVMC_MSG("cannot write the file: its folder does not exist"), {}}};
    case EISDIR: return {where, {EVMC_MSG("cannot write the file: it is a folder"), {}}};
    case EFBIG:
        return {where,
                {EVMC_MSG("cannot write the file: too large for the file system (the old file is unchanged)"), {}}};
    default:
        return {where, {EVMC_MSG("cannot write the file: %1 (the old file is unchanged)"), {std::strerror(error)}}};
    }
}

// The file a name stands for: a symbolic link is followed, so that saving through a link replaces
// the file it points to and keeps the link.
std::string resolve(const std::string& path)
{
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return path;
    char buffer[PATH_MAX];
    if (!::realpath(path.c_str(), buffer)) return path;
    return buffer;
}

mode_t newFileMode()
{
    // umask() can only be read by setting it; done once, before any thread writes.
    static const mode_t mask = [] {
        const mode_t m = ::umask(022);
        ::umask(m);
        return m;
    }();
    return 0666 & ~mask;
}

} // namespace

void setWriteFunctionForTesting(WriteFunction write) { g_write = write ? write : &realWrite; }

std::optional<Diagnostic> writeFileAtomically(const std::string& name, std::string_view bytes)
{
    if (name.empty()) return failure(name, ENOENT);
    const std::string path = resolve(name);
    mode_t mode = newFileMode();
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
        if (S_ISDIR(st.st_mode)) return failure(name, EISDIR);
        // A file the user may not write is refused, as a text editor would, although the folder
        // might allow replacing it.
        if (::access(path.c_str(), W_OK) != 0) return failure(name, errno);
        mode = st.st_mode & 07777;
    }
    const std::size_t slash = path.rfind('/');
    const std::string folder = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
    const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    std::string temp = folder + "/." + base + ".evmc-XXXXXX";
    const int fd = ::mkstemp(temp.data());
    if (fd < 0) return failure(name, errno);
    auto fail = [&](int error) {
        ::close(fd);
        ::unlink(temp.c_str());
        return failure(name, error);
    };
    const WriteFunction write = g_write;
    std::size_t done = 0;
    while (done < bytes.size()) {
        const long n = write(fd, bytes.data() + done, static_cast<unsigned long>(bytes.size() - done));
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return fail(errno);
        if (n == 0) return fail(EIO);
        done += static_cast<std::size_t>(n);
    }
    if (::fchmod(fd, mode) != 0) return fail(errno);
    // Without the flush to disk a crash after the rename could leave an empty file behind.
    if (::fsync(fd) != 0 && errno != EINVAL) return fail(errno);
    if (::close(fd) != 0) {
        const int error = errno;
        ::unlink(temp.c_str());
        return failure(name, error);
    }
    if (::rename(temp.c_str(), path.c_str()) != 0) {
        const int error = errno;
        ::unlink(temp.c_str());
        return failure(name, error);
    }
    // The rename itself reaches the disk with the folder's flush; a failure there loses nothing
    // that a crash would not, so it is not reported.
    const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
    return std::nullopt;
}

} // namespace evmc::core
