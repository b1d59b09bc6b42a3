#include "landsite/io/OutputSet.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "common/FileSizeLimit.h"
#include "common/TempFolder.h"
#include "landsite/core/Error.h"

namespace landsite {
namespace {

namespace fs = std::filesystem;
using test::TempFolder;

std::string contents(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The named fallback for file systems without O_TMPFILE, on for one scope.
class NamedTemporaries {
public:
    NamedTemporaries() { ::setenv("LANDSITE_NO_TMPFILE", "1", 1); }
    ~NamedTemporaries() { ::unsetenv("LANDSITE_NO_TMPFILE"); }
};

TEST(OutputSet, PlacesEveryFileOfTheSet) {
    TempFolder folder;
    OutputSet set(false);
    set.add((folder / "a.json").string(), "{}");
    std::ostream& csv = set.open((folder / "b.csv").string());
    csv << "x,y\n" << 1 << ',' << 2 << '\n';
    EXPECT_TRUE(folder.names().empty()) << "a file was named before place()";
    const std::vector<fs::path> placed = set.place();
    EXPECT_EQ(placed, (std::vector<fs::path>{folder / "a.json", folder / "b.csv"}));
    EXPECT_EQ(contents(folder / "a.json"), "{}");
    EXPECT_EQ(contents(folder / "b.csv"), "x,y\n1,2\n");
    EXPECT_EQ(folder.names(), (std::vector<std::string>{"a.json", "b.csv"}));
}

TEST(OutputSet, StreamsALargeFileExactly) {
    TempFolder folder;
    std::string expected;
    OutputSet set(false);
    std::ostream& out = set.open((folder / "big.txt").string());
    for (int k = 0; k < 300000; ++k) {
        const std::string line = std::to_string(k * 7919LL) + "\n";
        out << line;
        expected += line;
    }
    const std::string block(200000, 'z');  // bigger than the buffer: written past it
    out.write(block.data(), static_cast<std::streamsize>(block.size()));
    expected += block;
    set.place();
    EXPECT_EQ(contents(folder / "big.txt"), expected);
}

// Issue 13, item 7: `--json new.json --csv EXISTING.csv` wrote new.json and then failed.
TEST(OutputSet, AnExistingTargetStopsTheWholeSet) {
    TempFolder folder;
    std::ofstream(folder / "old.csv") << "old";
    try {
        OutputSet set(false);
        set.add((folder / "new.json").string(), "{}");
        set.add((folder / "old.csv").string(), "new");
        set.place();
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), (folder / "old.csv").string() + ": already exists; not overwriting it");
    }
    EXPECT_EQ(folder.names(), std::vector<std::string>{"old.csv"});
    EXPECT_EQ(contents(folder / "old.csv"), "old");
}

// A name taken between the check and the placing (another process): what was placed goes again.
TEST(OutputSet, ANameTakenWhilePlacingTakesBackTheFilesPlacedBefore) {
    TempFolder folder;
    OutputSet set(false);
    set.add((folder / "first").string(), "1");
    set.add((folder / "second").string(), "2");
    std::ofstream(folder / "second") << "someone else's";
    EXPECT_THROW(set.place(), InputError);
    EXPECT_EQ(folder.names(), std::vector<std::string>{"second"});
    EXPECT_EQ(contents(folder / "second"), "someone else's");
}

// A full disk or a file-size limit part way through the set: no file of it appears.
TEST(OutputSet, AWriteThatFailsLeavesEveryTargetAsItWas) {
    TempFolder folder;
    std::ofstream(folder / "kept.json") << "old";
    std::string message;
    {
        test::FileSizeLimit limit(65536);
        ASSERT_TRUE(limit.ok());
        try {
            OutputSet set(true);
            set.add((folder / "kept.json").string(), "new");
            set.add((folder / "picture.png").string(), std::string(200000, 'p'));
            set.place();
        } catch (const InputError& e) {
            message = e.what();
        }
    }
    EXPECT_EQ(message, (folder / "picture.png").string() + ": cannot write it: File too large");
    EXPECT_EQ(folder.names(), std::vector<std::string>{"kept.json"});
    EXPECT_EQ(contents(folder / "kept.json"), "old");
}

TEST(OutputSet, OverwriteReplacesEveryFile) {
    TempFolder folder;
    std::ofstream(folder / "a") << "old a";
    std::ofstream(folder / "b") << "old b";
    OutputSet set(true);
    set.add((folder / "a").string(), "new a");
    set.add((folder / "b").string(), "new b");
    set.place();
    EXPECT_EQ(contents(folder / "a"), "new a");
    EXPECT_EQ(contents(folder / "b"), "new b");
    EXPECT_EQ(folder.names(), (std::vector<std::string>{"a", "b"}));
}

TEST(OutputSet, ANumberedSetTakesTheFirstNumberFreeForAllItsNames) {
    TempFolder folder;
    std::ofstream(folder / "100.ppm") << "taken";
    std::ofstream(folder / "100-2.truth.json") << "taken";  // 2 is free for the data set only
    OutputSet set(folder.path(), "100");
    set.add(".ppm", "data");
    set.add(".truth.json", "truth");
    const std::vector<fs::path> placed = set.place();
    EXPECT_EQ(placed, (std::vector<fs::path>{folder / "100-3.ppm", folder / "100-3.truth.json"}));
    EXPECT_EQ(contents(folder / "100-3.ppm"), "data");
    EXPECT_EQ(folder.names(), (std::vector<std::string>{"100-2.truth.json", "100-3.ppm", "100-3.truth.json", "100.ppm"}));
}

// Issue 13, item 9: eight parallel `synth -o DIR` lost six data sets. Racing writers of one stem
// each get a number of their own, with every file of their set under it.
void raceForOneStem(const fs::path& folder) {
    constexpr int kWriters = 8;
    std::vector<std::thread> writers;
    std::vector<std::string> errors(kWriters);
    for (int w = 0; w < kWriters; ++w) {
        writers.emplace_back([&, w] {
            try {
                OutputSet set(folder, "1700000000");
                set.add(".ppm", "data " + std::to_string(w));
                set.add(".labels.pgm", "labels " + std::to_string(w));
                set.place();
            } catch (const std::exception& e) {
                errors[static_cast<std::size_t>(w)] = e.what();
            }
        });
    }
    for (std::thread& t : writers) t.join();
    for (const std::string& e : errors) EXPECT_EQ(e, "");
    std::set<std::string> writers_seen;
    for (int n = 1; n <= kWriters; ++n) {
        const std::string stem = n == 1 ? "1700000000" : "1700000000-" + std::to_string(n);
        const std::string data = contents(folder / (stem + ".ppm"));
        ASSERT_EQ(data.rfind("data ", 0), 0u) << stem;
        EXPECT_EQ(contents(folder / (stem + ".labels.pgm")), "labels " + data.substr(5)) << stem;
        writers_seen.insert(data);
    }
    EXPECT_EQ(writers_seen.size(), static_cast<std::size_t>(kWriters));
    EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 2 * kWriters);
}

TEST(OutputSet, RacingNumberedSetsNeverShareANumber) {
    TempFolder folder;
    raceForOneStem(folder.path());
}

TEST(OutputSet, RacingNumberedSetsNeverShareANumberWithNamedTemporaries) {
    NamedTemporaries named;
    TempFolder folder;
    raceForOneStem(folder.path());
}

// Runs `body` in a child process and returns how it ended (waitpid's status).
template <typename Body>
int inChild(Body body) {
    const pid_t child = ::fork();
    if (child == 0) {
        body();
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    return status;
}

void writeAndDie(const fs::path& target, int signal_number) {
    OutputSet set(false);
    std::ostream& out = set.open(target.string());
    out << std::string(1 << 20, 'k');
    out.flush();
    ::raise(signal_number);
}

// Issue 13, item 8: a killed writer left "NAME.tmp-PID" of up to 193 MB.
TEST(OutputSet, SigkillLeavesNothingBehind) {
    TempFolder folder;
    const int status = inChild([&] { writeAndDie(folder / "scene.ppm", SIGKILL); });
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(WTERMSIG(status), SIGKILL);
    EXPECT_TRUE(folder.names().empty());
}

TEST(OutputSet, SigtermAndSigintRemoveANamedTemporaryFile) {
    NamedTemporaries named;
    for (const int signal_number : {SIGTERM, SIGINT}) {
        TempFolder folder;
        const int status = inChild([&] { writeAndDie(folder / "scene.ppm", signal_number); });
        ASSERT_TRUE(WIFSIGNALED(status));
        EXPECT_EQ(WTERMSIG(status), signal_number) << "the signal still ends the process";
        EXPECT_TRUE(folder.names().empty()) << signal_number;
    }
}

TEST(OutputSet, ALaterRunRemovesTheTemporaryFilesOfKilledProcesses) {
    NamedTemporaries named;
    TempFolder folder;
    const int status = inChild([&] { writeAndDie(folder / "scene.ppm", SIGKILL); });
    ASSERT_TRUE(WIFSIGNALED(status));
    ASSERT_EQ(folder.names().size(), 1u);
    const std::string left = folder.names()[0];
    EXPECT_EQ(left.rfind("scene.ppm.tmp-", 0), 0u) << left;
    // A living process's file (ours) and a name that only looks like one stay.
    const std::string alive = "other.ppm.tmp-" + std::to_string(::getpid());
    std::ofstream(folder / alive) << "in use";
    std::ofstream(folder / "notes.tmp-soon") << "not a temporary file";
    // The next write into this folder cleans up first.
    OutputSet set(false);
    set.add((folder / "next.ppm").string(), "next");
    set.place();
    EXPECT_EQ(folder.names(), (std::vector<std::string>{"next.ppm", "notes.tmp-soon", alive}));
    EXPECT_EQ(removeStaleTemporaries(folder.path()), 0);
}

TEST(CheckOutputs, RefusesBeforeAnyWorkWhatCouldNotBeWritten) {
    TempFolder folder;
    std::ofstream(folder / "there.csv") << "x";
    fs::create_directory(folder / "dir");
    const auto message = [](const NamedPath& out, bool overwrite) -> std::string {
        try {
            const NamedPath one[] = {out};
            checkOutputs(one, overwrite);
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    };
    const std::string there = (folder / "there.csv").string();
    EXPECT_EQ(message({"--csv", there}, false), there + " (--csv): already exists; add --force to replace it");
    EXPECT_EQ(message({"--csv", there}, true), "");
    const std::string missing = (folder / "no" / "r.json").string();
    EXPECT_EQ(message({"--json", missing}, true), missing + " (--json): no folder " + (folder / "no").string());
    const std::string dir = (folder / "dir").string();
    EXPECT_EQ(message({"--overlay", dir}, true), dir + " (--overlay): is a folder, not a file to write");
    const std::string under_file = (folder / "there.csv" / "x.png").string();
    EXPECT_EQ(message({"--overlay", under_file}, true),
              under_file + " (--overlay): " + there + " is not a folder");
    EXPECT_EQ(message({"--json", "-"}, false), "");
    EXPECT_EQ(message({"--json", ""}, false), "");
    EXPECT_EQ(folder.names(), (std::vector<std::string>{"dir", "there.csv"}));
}

}  // namespace
}  // namespace landsite
