// A file appears whole or not at all: the bytes go to a temporary file in the same folder (a rename
// is only atomic within one file system), are flushed to disk, and the temporary file is renamed
// onto the target. Without overwrite the rename itself refuses an existing target
// (renameat2 RENAME_NOREPLACE, or link(2) where the file system lacks it), so two writers racing
// for one name cannot replace each other's file. POSIX only, as the rest of landsite.
#include "landsite/io/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

std::string describe(int error) { return std::strerror(error); }

[[noreturn]] void failExists(const std::filesystem::path& path) {
    throw InputError(path.string() + ": already exists; not overwriting it");
}

// The temporary file, removed again unless it was renamed into place.
class TemporaryFile {
public:
    explicit TemporaryFile(const std::filesystem::path& target) {
        const std::string base = target.string() + ".tmp-" + std::to_string(::getpid());
        // O_EXCL: never write into someone else's file. A name left by a crashed process with the
        // same pid, or another thread writing the same target, makes us try the next suffix.
        for (int attempt = 0; attempt < 100; ++attempt) {
            path_ = attempt == 0 ? base : base + "-" + std::to_string(attempt);
            fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
            if (fd_ >= 0) return;
            if (errno != EEXIST) break;
        }
        const int error = errno;
        throw InputError(target.string() + ": cannot create the temporary file " + path_ + ": " +
                         describe(error));
    }
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    ~TemporaryFile() {
        if (fd_ >= 0) ::close(fd_);
        if (!path_.empty()) ::unlink(path_.c_str());
    }

    const std::string& path() const { return path_; }

    // Returns 0 or the errno of the first failure.
    int writeAndClose(std::string_view bytes) {
        const char* p = bytes.data();
        std::size_t left = bytes.size();
        while (left > 0) {
            const ssize_t done = ::write(fd_, p, left);
            if (done < 0 && errno == EINTR) continue;
            if (done < 0) return errno;
            p += done;
            left -= static_cast<std::size_t>(done);
        }
        // Flushed before the rename, so that after a power cut the name never points at a file
        // whose data did not reach the disk.
        if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS) return errno;
        const int fd = fd_;
        fd_ = -1;
        if (::close(fd) != 0) return errno;
        return 0;
    }

    // The file now lives under another name; nothing to remove.
    void release() { path_.clear(); }

private:
    std::string path_;
    int fd_ = -1;
};

// 0, or the errno of the failed rename; EEXIST if the target exists. `fromRemains` tells whether
// the temporary name still exists afterwards (after link(2) it is a second name to remove).
int renameWithoutReplacing(const std::string& from, const std::string& to, bool& fromRemains) {
    fromRemains = false;
#ifdef RENAME_NOREPLACE
    if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return 0;
    if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) return errno;
#endif
    // link(2) fails with EEXIST rather than replace.
    if (::link(from.c_str(), to.c_str()) == 0) {
        fromRemains = true;
        return 0;
    }
    if (errno != EPERM && errno != ENOTSUP && errno != EOPNOTSUPP) return errno;
    // A file system with neither (FAT, some network mounts): check and rename, which leaves a
    // short window for a racing writer.
    struct stat info {};
    if (::lstat(to.c_str(), &info) == 0) return EEXIST;
    return ::rename(from.c_str(), to.c_str()) == 0 ? 0 : errno;
}

void syncFolder(const std::filesystem::path& file) {
    std::filesystem::path folder = file.parent_path();
    if (folder.empty()) folder = ".";
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;  // the file is in place; only its durability after a power cut is weaker
    ::fsync(fd);
    ::close(fd);
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes,
                         bool overwrite) {
    struct stat info {};
    if (!overwrite && ::lstat(path.c_str(), &info) == 0) failExists(path);

    TemporaryFile temporary(path);
    if (const int error = temporary.writeAndClose(bytes); error != 0) {
        throw InputError(path.string() + ": cannot write the temporary file " + temporary.path() +
                         ": " + describe(error));
    }
    bool temporaryRemains = false;
    const int error =
        overwrite ? (::rename(temporary.path().c_str(), path.c_str()) == 0 ? 0 : errno)
                  : renameWithoutReplacing(temporary.path(), path.string(), temporaryRemains);
    if (error == EEXIST && !overwrite) failExists(path);
    if (error != 0) {
        throw InputError(path.string() + ": cannot move the temporary file " + temporary.path() +
                         " into place: " + describe(error));
    }
    // Once renamed, the name is free again and may be another writer's temporary file by now.
    if (!temporaryRemains) temporary.release();
    syncFolder(path);
}

}  // namespace landsite
