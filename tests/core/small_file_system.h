// A file system of a few KiB of our own, to make writes fail for real: a tmpfs mounted on a fresh
// temporary folder (CI runs the tests as root). Where mounting is not permitted, mounted() is false
// and the tests use an injected failing device instead (core::setWriteFunctionForTesting).
#pragma once

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <dirent.h>
#include <fcntl.h>
#include <sys/mount.h>
#include <unistd.h>

namespace evmc::test {

class SmallFileSystem {
public:
    explicit SmallFileSystem(const char* size = "64k")
    {
        char pattern[] = "/tmp/evmc-smallfs-XXXXXX";
        if (!::mkdtemp(pattern)) return;
        dir_ = pattern;
        const std::string options = std::string("size=") + size + ",mode=0755";
        mounted_ = ::mount("tmpfs", dir_.c_str(), "tmpfs", 0, options.c_str()) == 0;
        if (!mounted_) why_ = std::strerror(errno);
    }
    ~SmallFileSystem()
    {
        if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
        if (!dir_.empty()) {
            for (const std::string& n : entries()) std::remove((dir_ + "/" + n).c_str());
            ::rmdir(dir_.c_str());
        }
    }
    SmallFileSystem(const SmallFileSystem&) = delete;
    SmallFileSystem& operator=(const SmallFileSystem&) = delete;

    bool mounted() const { return mounted_; }
    const std::string& whyNotMounted() const { return why_; }
    std::string path(const std::string& name) const { return dir_ + "/" + name; }

    // Fills every free byte with a file "filler" (until the write fails with ENOSPC).
    bool fill()
    {
        const int fd = ::open(path("filler").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd < 0) return false;
        std::vector<char> block(4096, 'f');
        int error = 0;
        for (;;) {
            if (::write(fd, block.data(), block.size()) < 0) {
                error = errno;
                break;
            }
        }
        // Byte by byte into the last partial page, so that not even one byte fits.
        while (::write(fd, "f", 1) == 1) {}
        ::close(fd);
        return error == ENOSPC;
    }
    bool remountReadOnly() { return ::mount(nullptr, dir_.c_str(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr) == 0; }

    std::vector<std::string> entries() const
    {
        std::vector<std::string> out;
        if (DIR* d = ::opendir(dir_.c_str())) {
            while (const dirent* e = ::readdir(d))
                if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") out.push_back(e->d_name);
            ::closedir(d);
        }
        return out;
    }

private:
    std::string dir_;
    std::string why_;
    bool mounted_ = false;
};

inline std::string readAll(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

} // namespace evmc::test
