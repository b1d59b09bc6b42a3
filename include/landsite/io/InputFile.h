#pragma once
// Inputs a user names are regular files. A FIFO with no writer blocks open() for ever, a device
// reads without end, a folder is no input: each is refused before anything opens it.
#include <filesystem>
#include <string>

namespace landsite {

// Throws InputError "PATH: no such file", "PATH: is a folder, not <what>", "PATH: is a FIFO (named
// pipe), not a regular file", ... unless `path` (its symbolic links followed) is a regular file.
void requireRegularFile(const std::filesystem::path& path, const std::string& what = "a file");

}  // namespace landsite
