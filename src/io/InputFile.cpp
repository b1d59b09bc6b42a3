#include "landsite/io/InputFile.h"

#include <fstream>
#include <sstream>

#include "landsite/core/Error.h"

namespace landsite {

void requireRegularFile(const std::filesystem::path& path, const std::string& what) {
    namespace fs = std::filesystem;
    std::error_code ec;
    // status() reads the inode: it never opens the file, so a FIFO cannot block it.
    const fs::file_status s = fs::status(path, ec);
    const std::string name = path.string();
    if (ec || s.type() == fs::file_type::not_found) {
        if (s.type() == fs::file_type::not_found || ec == std::errc::no_such_file_or_directory)
            throw InputError(name + ": no such file");
        throw InputError(name + ": cannot be read: " + ec.message());
    }
    switch (s.type()) {
        case fs::file_type::regular: return;
        case fs::file_type::directory: throw InputError(name + ": is a folder, not " + what);
        case fs::file_type::fifo: throw InputError(name + ": is a FIFO (named pipe), not a regular file");
        case fs::file_type::socket: throw InputError(name + ": is a socket, not a regular file");
        case fs::file_type::character:
        case fs::file_type::block: throw InputError(name + ": is a device, not a regular file");
        default: throw InputError(name + ": is not a regular file");
    }
}

void requireFolder(const std::filesystem::path& path) {
    std::error_code ec;
    const std::filesystem::file_status s = std::filesystem::status(path, ec);
    if (s.type() == std::filesystem::file_type::not_found) throw InputError(path.string() + ": no such folder");
    if (s.type() != std::filesystem::file_type::directory) throw InputError(path.string() + ": not a folder");
}

std::string readInputFile(const std::filesystem::path& path, const std::string& what) {
    requireRegularFile(path, what);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string() + ": cannot be read");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return std::move(bytes).str();
}

}  // namespace landsite

namespace landsite {
namespace {

bool sameFile(const std::string& a, const std::string& b) {
    namespace fs = std::filesystem;
    if (a == "-" || b == "-") return a == b;
    std::error_code ec;
    if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
    const fs::path x = fs::weakly_canonical(fs::absolute(a, ec), ec);
    const fs::path y = fs::weakly_canonical(fs::absolute(b, ec), ec);
    return x == y;
}

}  // namespace

void checkOutputsApart(std::span<const NamedPath> inputs, std::span<const NamedPath> outputs) {
    for (std::size_t k = 0; k < outputs.size(); ++k) {
        const NamedPath& out = outputs[k];
        if (out.path.empty()) continue;
        for (const NamedPath& in : inputs)
            if (!in.path.empty() && sameFile(out.path, in.path))
                throw OptionsError(out.flag + " " + out.path + " is the " + in.flag +
                                   " it reads: choose another path (--force never replaces an input)");
        for (std::size_t j = 0; j < k; ++j)
            if (!outputs[j].path.empty() && sameFile(out.path, outputs[j].path))
                throw OptionsError(outputs[j].flag + " and " + out.flag + " would both write " +
                                   (out.path == "-" ? std::string("to stdout") : out.path) + ": give each its own path");
    }
}

}  // namespace landsite
