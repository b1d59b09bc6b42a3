#include "landsite/io/InputFile.h"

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

}  // namespace landsite
