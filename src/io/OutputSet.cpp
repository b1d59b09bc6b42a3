// How a set of outputs is placed (see OutputSet.h for what it promises). POSIX and Linux only, as the
// rest of landsite: O_TMPFILE, linkat through /proc/self/fd, renameat2.
#include "landsite/io/OutputSet.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <set>
#include <streambuf>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

namespace fs = std::filesystem;

std::string describe(int error) { return std::strerror(error); }

fs::path folderOf(const fs::path& path) {
    const fs::path folder = path.parent_path();
    return folder.empty() ? fs::path(".") : folder;
}

// ---- Named temporary files are removed on the signals that can be caught -----------------------

// A fixed table, because a signal handler may neither allocate nor lock. A slot is free (0), being
// filled (1) or holds a path to remove (2).
struct TemporarySlot {
    std::atomic<int> state{0};
    char path[4096];
};
std::array<TemporarySlot, 64> g_temporaries;

extern "C" void removeTemporariesAndDie(int signal_number) {
    for (TemporarySlot& slot : g_temporaries)
        if (slot.state.load() == 2) ::unlink(slot.path);
    // SA_RESETHAND put the default action back; raised again, it ends the process as the signal
    // would have, once this handler returns.
    ::raise(signal_number);
}

void installSignalHandlers() {
    static std::once_flag once;
    std::call_once(once, [] {
        for (const int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
            struct sigaction current {};
            if (::sigaction(signal_number, nullptr, &current) != 0) continue;
            // A program that handles the signal itself (or ignores it) keeps its own way.
            if (current.sa_handler != SIG_DFL || (current.sa_flags & SA_SIGINFO)) continue;
            struct sigaction action {};
            action.sa_handler = removeTemporariesAndDie;
            sigemptyset(&action.sa_mask);
            action.sa_flags = SA_RESETHAND;
            ::sigaction(signal_number, &action, nullptr);
        }
    });
}

// Returns the slot, or -1 when the table is full (the file is then only removed by a later run).
int registerTemporary(const std::string& path) {
    if (path.size() >= sizeof(TemporarySlot::path)) return -1;
    installSignalHandlers();
    for (std::size_t k = 0; k < g_temporaries.size(); ++k) {
        int expected = 0;
        if (!g_temporaries[k].state.compare_exchange_strong(expected, 1)) continue;
        std::memcpy(g_temporaries[k].path, path.c_str(), path.size() + 1);
        g_temporaries[k].state.store(2);
        return static_cast<int>(k);
    }
    return -1;
}

void unregisterTemporary(int slot) {
    if (slot >= 0) g_temporaries[static_cast<std::size_t>(slot)].state.store(0);
}

// A file over the size limit (ulimit -f) would kill the process with SIGXFSZ and leave whatever it
// was writing; ignored, write() fails with EFBIG instead and the file is discarded with a message.
void ignoreFileSizeSignal() {
    static std::once_flag once;
    std::call_once(once, [] {
        struct sigaction current {};
        if (::sigaction(SIGXFSZ, nullptr, &current) == 0 && current.sa_handler == SIG_DFL &&
            !(current.sa_flags & SA_SIGINFO))
            ::signal(SIGXFSZ, SIG_IGN);
    });
}

// ---- Temporary names ----------------------------------------------------------------------------

std::string temporaryBase(const fs::path& target) {
    return target.string() + ".tmp-" + std::to_string(::getpid());
}

// Creates "<target>.tmp-<pid>[-n]" exclusively (never someone else's file); -1 and errno on failure.
int createNamedTemporary(const fs::path& target, std::string& path) {
    static std::mutex folders_lock;
    static std::set<std::string> cleaned;
    {
        const std::string folder = fs::absolute(folderOf(target)).lexically_normal().string();
        std::lock_guard<std::mutex> lock(folders_lock);
        if (cleaned.insert(folder).second) removeStaleTemporaries(folder);
    }
    const std::string base = temporaryBase(target);
    for (int attempt = 0; attempt < 100; ++attempt) {
        path = attempt == 0 ? base : base + "-" + std::to_string(attempt);
        const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0 || errno != EEXIST) return fd;
    }
    return -1;
}

// Whether the kernel's O_TMPFILE may be used; LANDSITE_NO_TMPFILE=1 turns it off, so that the
// named fallback can be tested on file systems that have it.
bool unnamedFilesAllowed() {
    const char* off = std::getenv("LANDSITE_NO_TMPFILE");
    if (off && *off && std::strcmp(off, "0") != 0) return false;
    // An unnamed file is named through /proc/self/fd; without /proc it could never be placed.
    static const bool have_proc = ::access("/proc/self/fd", X_OK) == 0;
    return have_proc;
}

// 0, or the errno of the failed rename; EEXIST if the target exists.
int renameWithoutReplacing(const std::string& from, const std::string& to) {
#ifdef RENAME_NOREPLACE
    if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return 0;
    if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) return errno;
#endif
    // link(2) fails with EEXIST rather than replace; the temporary name is then removed.
    if (::link(from.c_str(), to.c_str()) == 0) {
        ::unlink(from.c_str());
        return 0;
    }
    if (errno != EPERM && errno != ENOTSUP && errno != EOPNOTSUPP) return errno;
    // A file system with neither (FAT, some network mounts): check and rename, which leaves a
    // short window for a racing writer.
    struct stat info {};
    if (::lstat(to.c_str(), &info) == 0) return EEXIST;
    return ::rename(from.c_str(), to.c_str()) == 0 ? 0 : errno;
}

void syncFolder(const fs::path& folder) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;  // the files are in place; only their durability after a power cut is weaker
    ::fsync(fd);
    ::close(fd);
}

bool nameTaken(const fs::path& path) {
    struct stat info {};
    return ::lstat(path.c_str(), &info) == 0;
}

// ---- Writing through a file descriptor ----------------------------------------------------------

// Buffered writes to a descriptor. The first error is kept and every later write fails, so the
// stream goes bad and the error is reported once, by the owner.
class DescriptorBuffer : public std::streambuf {
public:
    explicit DescriptorBuffer(int fd) : fd_(fd), buffer_(1 << 16) { resetPut(); }
    int error() const { return error_; }
    bool flushAll() { return drain(); }

protected:
    int_type overflow(int_type c) override {
        if (!drain()) return traits_type::eof();
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }
    std::streamsize xsputn(const char* s, std::streamsize n) override {
        if (n < static_cast<std::streamsize>(buffer_.size() / 2)) return std::streambuf::xsputn(s, n);
        // Large blocks (a data set's pixels) go straight to the file rather than through the buffer.
        if (!drain() || !writeAll(s, static_cast<std::size_t>(n))) return 0;
        return n;
    }
    int sync() override { return drain() ? 0 : -1; }

private:
    void resetPut() { setp(buffer_.data(), buffer_.data() + buffer_.size()); }
    bool drain() {
        const bool ok = writeAll(pbase(), static_cast<std::size_t>(pptr() - pbase()));
        resetPut();
        return ok;
    }
    bool writeAll(const char* p, std::size_t left) {
        if (error_ != 0) return false;
        while (left > 0) {
            const ssize_t done = ::write(fd_, p, left);
            if (done < 0 && errno == EINTR) continue;
            if (done < 0) {
                error_ = errno;
                return false;
            }
            p += done;
            left -= static_cast<std::size_t>(done);
        }
        return true;
    }

    int fd_;
    std::vector<char> buffer_;
    int error_ = 0;
};

}  // namespace

// ---- One file of a set --------------------------------------------------------------------------

class OutputSet::Staged {
public:
    // `name` is the target, or the suffix of a numbered set's names; `folder` is where it will live.
    Staged(std::string name, const fs::path& folder, const fs::path& shown)
        : name_(std::move(name)), shown_(shown) {
        ignoreFileSizeSignal();
        if (unnamedFilesAllowed()) {
            fd_ = ::open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
            // EOPNOTSUPP, EISDIR (old kernels), EINVAL: the file system has none; use a name.
            if (fd_ < 0 && errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL) failCreate(errno);
        }
        if (fd_ < 0) {
            fd_ = createNamedTemporary(shown_, temporary_);
            if (fd_ < 0) failCreate(errno);
            slot_ = registerTemporary(temporary_);
        }
        buffer_ = std::make_unique<DescriptorBuffer>(fd_);
        stream_ = std::make_unique<std::ostream>(buffer_.get());
    }
    Staged(const Staged&) = delete;
    Staged& operator=(const Staged&) = delete;
    ~Staged() {
        if (fd_ >= 0) ::close(fd_);
        dropTemporaryName();
    }

    const std::string& name() const { return name_; }
    std::ostream& stream() { return *stream_; }

    // Everything written reaches the disk before any name points at it; throws with the reason.
    void finish() {
        if (finished_) return;
        stream_->flush();
        int error = buffer_->error();
        // Flushed before the file gets its name, so that after a power cut the name never points at
        // a file whose data did not reach the disk.
        if (error == 0 && ::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS) error = errno;
        if (error != 0) {
            throw InputError(shown_.string() + ": cannot write it: " + describe(error) +
                             (error == ENOSPC ? " (nothing of this command's output was written)" : ""));
        }
        finished_ = true;
    }

    // Gives the file the name `target`: 0, or the errno (EEXIST: taken and not `overwrite`).
    int place(const fs::path& target, bool overwrite) {
        if (temporary_.empty()) {
            const std::string self = "/proc/self/fd/" + std::to_string(fd_);
            if (!overwrite) return linkUnnamed(self, target.string());
            // linkat cannot replace: the file gets a short-lived name first, then is renamed over.
            std::string named;
            for (int attempt = 0; attempt < 100; ++attempt) {
                named = temporaryBase(target) + "-" + std::to_string(attempt + 1);
                const int slot = registerTemporary(named);
                const int error = linkUnnamed(self, named);
                if (error == 0) {
                    const int moved = ::rename(named.c_str(), target.c_str()) == 0 ? 0 : errno;
                    if (moved != 0) ::unlink(named.c_str());
                    unregisterTemporary(slot);
                    return moved;
                }
                unregisterTemporary(slot);
                if (error != EEXIST) return error;
            }
            return EEXIST;
        }
        const int error = overwrite ? (::rename(temporary_.c_str(), target.c_str()) == 0 ? 0 : errno)
                                    : renameWithoutReplacing(temporary_, target.string());
        if (error == 0) {
            placed_from_ = temporary_;
            temporary_.clear();
            unregisterTemporary(slot_);
            slot_ = -1;
        }
        return error;
    }

    // Takes back a place() that succeeded without overwriting: the name goes, the file stays
    // staged, so that a numbered set can try the next number.
    void unplace(const fs::path& target) {
        if (placed_from_.empty() || ::rename(target.c_str(), placed_from_.c_str()) != 0) {
            ::unlink(target.c_str());  // an unnamed file lives on through its descriptor
            return;
        }
        temporary_ = placed_from_;
        placed_from_.clear();
        slot_ = registerTemporary(temporary_);
    }

private:
    [[noreturn]] void failCreate(int error) {
        throw InputError(shown_.string() + ": cannot create a file in " + folderOf(shown_).string() + ": " +
                         describe(error));
    }
    static int linkUnnamed(const std::string& self, const std::string& target) {
        return ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, target.c_str(), AT_SYMLINK_FOLLOW) == 0 ? 0 : errno;
    }
    void dropTemporaryName() {
        if (temporary_.empty()) return;
        ::unlink(temporary_.c_str());
        temporary_.clear();
        unregisterTemporary(slot_);
        slot_ = -1;
    }

    std::string name_;
    fs::path shown_;         // the path in messages
    int fd_ = -1;
    std::string temporary_;  // the named temporary file; empty for an unnamed one
    std::string placed_from_;  // the named temporary file that the last place() renamed
    int slot_ = -1;          // its entry in the signal handlers' table
    bool finished_ = false;
    std::unique_ptr<DescriptorBuffer> buffer_;
    std::unique_ptr<std::ostream> stream_;
};

// ---- The set ------------------------------------------------------------------------------------

void checkOutputs(std::span<const NamedPath> outputs, bool overwrite) {
    for (const NamedPath& out : outputs) {
        if (out.path.empty() || out.path == "-") continue;
        const fs::path path = out.path;
        const std::string who = out.flag.empty() ? out.path : out.path + " (" + out.flag + ")";
        struct stat info {};
        if (::stat(path.c_str(), &info) == 0) {
            if (S_ISDIR(info.st_mode)) throw InputError(who + ": is a folder, not a file to write");
            // A command's flag: the user can say --force. A library caller gets the plain fact.
            if (!overwrite)
                throw InputError(who + (out.flag.empty() ? ": already exists; not overwriting it"
                                                         : ": already exists; add --force to replace it"));
        } else if (::lstat(path.c_str(), &info) == 0 && !overwrite) {
            throw InputError(who + ": already exists (a dangling link); not overwriting it");
        }
        const fs::path folder = folderOf(path);
        if (::stat(folder.c_str(), &info) != 0) throw InputError(who + ": no folder " + folder.string());
        if (!S_ISDIR(info.st_mode)) throw InputError(who + ": " + folder.string() + " is not a folder");
        if (::access(folder.c_str(), W_OK | X_OK) != 0)
            throw InputError(who + ": cannot write in " + folder.string() + ": " + describe(errno));
    }
}

OutputSet::OutputSet(bool overwrite) : overwrite_(overwrite) {}

OutputSet::OutputSet(fs::path folder, std::string stem)
    : numbered_(true), folder_(std::move(folder)), stem_(std::move(stem)) {
    if (folder_.empty()) folder_ = ".";
}

OutputSet::~OutputSet() = default;

OutputSet::Staged& OutputSet::stage(const std::string& name) {
    if (!files_.empty()) files_.back()->finish();  // the previous stream is done with
    const fs::path shown = numbered_ ? folder_ / (stem_ + name) : fs::path(name);
    if (!numbered_) {
        const NamedPath one[] = {{"", name}};
        checkOutputs(one, overwrite_);
    }
    files_.push_back(std::make_unique<Staged>(name, folderOf(shown), shown));
    return *files_.back();
}

void OutputSet::add(const std::string& name, std::string_view bytes) {
    Staged& file = stage(name);
    file.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    file.finish();
}

std::ostream& OutputSet::open(const std::string& name) { return stage(name).stream(); }

std::vector<fs::path> OutputSet::place() {
    for (auto& file : files_) file->finish();
    if (numbered_) return placeNumbered();
    std::vector<fs::path> targets;
    for (const auto& file : files_) targets.emplace_back(file->name());
    return placeAt(targets);
}

std::vector<fs::path> OutputSet::placeNumbered() {
    constexpr int kMaxNumber = 100000;
    for (int n = 1; n <= kMaxNumber; ++n) {
        std::string tag;  // built in steps: GCC 12 warns (-Wrestrict) wrongly on "-" + to_string
        if (n > 1) tag.append("-").append(std::to_string(n));
        std::vector<fs::path> targets;
        bool free = true;
        for (const auto& file : files_) {
            targets.push_back(folder_ / (stem_ + tag + file->name()));
            free = free && !nameTaken(targets.back());  // a quick look; the links below decide
        }
        if (!free) continue;
        try {
            return placeAt(targets);
        } catch (const InputError&) {
            // Another writer took one of these names between the look and the link: next number.
            bool taken = false;
            for (const fs::path& t : targets) taken = taken || nameTaken(t);
            if (!taken) throw;
        }
    }
    throw InputError((folder_ / stem_).string() + ": " + std::to_string(kMaxNumber) +
                     " files of this name exist already");
}

std::vector<fs::path> OutputSet::placeAt(const std::vector<fs::path>& targets) {
    if (!overwrite_) {
        for (const fs::path& t : targets)
            if (nameTaken(t)) throw InputError(t.string() + ": already exists; not overwriting it");
    }
    for (const fs::path& t : targets) {
        struct stat info {};
        if (::stat(t.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
            throw InputError(t.string() + ": is a folder, not a file to write");
    }
    for (std::size_t k = 0; k < files_.size(); ++k) {
        const int error = files_[k]->place(targets[k], overwrite_);
        if (error == 0) continue;
        // Take back what this set placed, so that it is all or nothing.
        if (!overwrite_)
            for (std::size_t j = 0; j < k; ++j) files_[j]->unplace(targets[j]);
        if (error == EEXIST) throw InputError(targets[k].string() + ": already exists; not overwriting it");
        throw InputError(targets[k].string() + ": cannot put the file in place: " + describe(error));
    }
    std::set<std::string> folders;
    for (const fs::path& t : targets) folders.insert(folderOf(t).string());
    for (const std::string& f : folders) syncFolder(f);
    return targets;
}

int removeStaleTemporaries(const fs::path& folder) {
    DIR* dir = ::opendir(folder.c_str());
    if (!dir) return 0;
    int removed = 0;
    while (const dirent* entry = ::readdir(dir)) {
        // "<name>.tmp-<pid>" or "<name>.tmp-<pid>-<n>"
        const std::string name = entry->d_name;
        const std::size_t mark = name.rfind(".tmp-");
        if (mark == std::string::npos || mark == 0) continue;
        const std::string tail = name.substr(mark + 5);
        const std::size_t dash = tail.find('-');
        const std::string pid_text = tail.substr(0, dash);
        const std::string number = dash == std::string::npos ? "1" : tail.substr(dash + 1);
        const auto digits = [](const std::string& s) {
            return !s.empty() && s.size() <= 9 && s.find_first_not_of("0123456789") == std::string::npos;
        };
        if (!digits(pid_text) || !digits(number)) continue;
        const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
        if (pid <= 0 || pid == ::getpid()) continue;
        // Only a process that is certainly gone: EPERM means it lives under another user.
        if (::kill(pid, 0) == 0 || errno != ESRCH) continue;
        const fs::path path = folder / name;
        struct stat info {};
        if (::lstat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode) || info.st_uid != ::geteuid()) continue;
        removed += ::unlink(path.c_str()) == 0;
    }
    ::closedir(dir);
    return removed;
}

}  // namespace landsite
