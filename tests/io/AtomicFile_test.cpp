#include "landsite/io/AtomicFile.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "common/FileSizeLimit.h"
#include "common/TempFolder.h"
#include "landsite/core/Error.h"

namespace landsite {
namespace {

using namespace std::string_literals;
using test::TempFolder;

std::string contents(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writePlainFile(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

// The message writeFileAtomically throws, or "" when it succeeds.
std::string writeError(const std::filesystem::path& path, std::string_view bytes, bool overwrite) {
    try {
        writeFileAtomically(path, bytes, overwrite);
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

TEST(WriteFileAtomically, WritesTheBytesExactly) {
    TempFolder folder;
    const auto path = folder / "out.bin";
    const std::string bytes = "P6\n\x00\xff\r\n tail"s;
    writeFileAtomically(path, bytes, false);
    EXPECT_EQ(contents(path), bytes);
    EXPECT_EQ(folder.names(), std::vector<std::string>{"out.bin"});
}

TEST(WriteFileAtomically, WritesAnEmptyFile) {
    TempFolder folder;
    writeFileAtomically(folder / "empty", "", false);
    EXPECT_EQ(std::filesystem::file_size(folder / "empty"), 0u);
}

TEST(WriteFileAtomically, KeepsAnExistingFileWithoutOverwrite) {
    TempFolder folder;
    const auto path = folder / "scene.ppm";
    writePlainFile(path, "old");
    EXPECT_EQ(writeError(path, "new", false),
              path.string() + ": already exists; not overwriting it");
    EXPECT_EQ(contents(path), "old");
    EXPECT_EQ(folder.names(), std::vector<std::string>{"scene.ppm"});
}

TEST(WriteFileAtomically, TakesADanglingLinkAsAnExistingName) {
    TempFolder folder;
    const auto path = folder / "link.ppm";
    std::filesystem::create_symlink(folder / "nowhere", path);
    EXPECT_NE(writeError(path, "new", false).find("already exists"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(folder / "nowhere"));
}

TEST(WriteFileAtomically, ReplacesAnExistingFileWithOverwrite) {
    TempFolder folder;
    const auto path = folder / "scene.ppm";
    writePlainFile(path, "old contents");
    writeFileAtomically(path, "new", true);
    EXPECT_EQ(contents(path), "new");
    EXPECT_EQ(folder.names(), std::vector<std::string>{"scene.ppm"});
}

TEST(WriteFileAtomically, NamesAMissingFolder) {
    TempFolder folder;
    const auto path = folder / "missing" / "scene.ppm";
    const std::string message = writeError(path, "x", false);
    EXPECT_EQ(message, path.string() + ": no folder " + (folder / "missing").string());
    EXPECT_TRUE(folder.names().empty());
}

TEST(WriteFileAtomically, AFolderInTheWayIsRefusedAndLeavesNoTemporaryFile) {
    TempFolder folder;
    const auto path = folder / "scene.ppm";
    std::filesystem::create_directories(path / "inside");
    const std::string message = writeError(path, "data", true);
    EXPECT_EQ(message, path.string() + ": is a folder, not a file to write");
    EXPECT_EQ(folder.names(), std::vector<std::string>{"scene.ppm"});
    EXPECT_TRUE(std::filesystem::is_directory(path));
}

TEST(WriteFileAtomically, FailedWriteLeavesNoTemporaryFile) {
    TempFolder folder;
    const auto path = folder / "big.bin";
    std::string message;
    {
        test::FileSizeLimit limit(4096);
        ASSERT_TRUE(limit.ok());
        message = writeError(path, std::string(100000, 'x'), false);
    }

    EXPECT_EQ(message, path.string() + ": cannot write it: File too large");
    EXPECT_TRUE(folder.names().empty());
}

TEST(WriteFileAtomically, LeavesSomeoneElsesTemporaryFileAlone) {
    TempFolder folder;
    const auto path = folder / "scene.ppm";
    const std::string stale = "scene.ppm.tmp-" + std::to_string(::getpid());
    writePlainFile(folder / stale, "not ours");
    writeFileAtomically(path, "ours", false);
    EXPECT_EQ(contents(path), "ours");
    EXPECT_EQ(contents(folder / stale), "not ours");
    EXPECT_EQ(folder.names(), (std::vector<std::string>{"scene.ppm", stale}));
}

}  // namespace
}  // namespace landsite
