#pragma once
// Inputs a user names are regular files. A FIFO with no writer blocks open() for ever, a device
// reads without end, a folder is no input: each is refused before anything opens it. And an input
// that is a folder of files is a folder.
#include <filesystem>
#include <string>

namespace landsite {

// Throws InputError "PATH: no such file", "PATH: is a folder, not <what>", "PATH: is a FIFO (named
// pipe), not a regular file", ... unless `path` (its symbolic links followed) is a regular file.
void requireRegularFile(const std::filesystem::path& path, const std::string& what = "a file");

// Throws InputError "PATH: no such folder" or "PATH: not a folder" unless `path` is a folder.
void requireFolder(const std::filesystem::path& path);

// The whole of `path`'s bytes once requireRegularFile passes; InputError "PATH: cannot be read"
// when it then does not open.
std::string readInputFile(const std::filesystem::path& path, const std::string& what = "a file");

}  // namespace landsite

#include <span>

namespace landsite {

// A path a command was given, with the flag that gave it ("scene", "--json", ...).
struct NamedPath {
    std::string flag;
    std::string path;
};

// Throws OptionsError, before any work, when an output would replace an input (`--overlay-ppm
// SCENE --force` once replaced the data set with a picture) or two outputs are one file (`--json X
// --csv X` kept only the CSV; `-`, stdout, counts as one file too). Empty paths are not given and
// are skipped. Two paths are one file when they name the same existing file (hard links and
// symbolic links included) or the same absolute path.
void checkOutputsApart(std::span<const NamedPath> inputs, std::span<const NamedPath> outputs);

}  // namespace landsite
