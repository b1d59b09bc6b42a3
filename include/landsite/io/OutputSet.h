#pragma once
// The files one command writes appear together or not at all, and never half written.
//
// Every file of a set is first written in full to a file with no name (O_TMPFILE), flushed to disk,
// and only then are all of them given their names. A full disk, a file-size limit or a failed
// encoder therefore leaves every target as it was. Even SIGKILL leaves nothing behind: an unnamed
// file vanishes with its process. Where the file system has no O_TMPFILE the bytes go to
// "<target>.tmp-<pid>" instead: SIGINT, SIGTERM and SIGHUP remove it, and a later run in that
// folder removes those of processes that are gone.
#include <filesystem>
#include <memory>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "landsite/io/InputFile.h"

namespace landsite {

// Throws InputError, before any work, for an output that cannot be written: its folder is missing
// or not writable, it is a folder, or it exists and `overwrite` is false. Empty paths and "-"
// (stdout) are skipped. The same checks run again when a set is placed. A taken name with a flag
// says "add --force to replace it".
void checkOutputs(std::span<const NamedPath> outputs, bool overwrite);

class OutputSet {
public:
    // A set of files at paths given to add() and open().
    explicit OutputSet(bool overwrite);
    // A set named when it is placed: "<folder>/<stem><suffix>" for each suffix given to add() and
    // open(), or "<stem>-2<suffix>", "<stem>-3<suffix>", ... for the first number under which every
    // name of the set is free. Two processes racing for one name never take the same one.
    OutputSet(std::filesystem::path folder, std::string stem);
    ~OutputSet();
    OutputSet(const OutputSet&) = delete;
    OutputSet& operator=(const OutputSet&) = delete;

    // Writes `bytes` as the file `name` (a path, or a suffix in a numbered set). Throws InputError
    // naming the file when it cannot be written (a full disk, a limit).
    void add(const std::string& name, std::string_view bytes);
    // A stream to write the file `name` piece by piece, so that a large file is never held whole in
    // memory; valid until the next add(), open() or place(). Write errors are reported by place().
    std::ostream& open(const std::string& name);

    // Gives every file its name and returns the paths, in the order they were added. If one cannot
    // be placed (its name was taken meanwhile, the folder went away), those already placed are
    // removed again and InputError says why; with `overwrite` a replaced file is not restored, but
    // every check that can fail was made before the first replacement.
    std::vector<std::filesystem::path> place();

private:
    class Staged;
    Staged& stage(const std::string& name);
    std::vector<std::filesystem::path> placeNumbered();
    std::vector<std::filesystem::path> placeAt(const std::vector<std::filesystem::path>& targets);

    bool overwrite_ = false;
    bool numbered_ = false;
    std::filesystem::path folder_;
    std::string stem_;
    std::vector<std::unique_ptr<Staged>> files_;
};

// Removes, in `folder`, temporary files "<name>.tmp-<pid>[-<n>]" that this user's processes left
// when they were killed and that no living process owns. Returns how many went. Runs by itself the
// first time a set writes a named temporary file into a folder.
int removeStaleTemporaries(const std::filesystem::path& folder);

}  // namespace landsite
