#pragma once
// Runs the built `landsite` executable as a user would, for the tests of its subcommands. The
// test target defines LANDSITE_BINARY_DIR (where the executable is).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace landsite::test {

struct CommandRun {
    int status = -1;
    std::string out;  // stdout and stderr together
};

// `landsite ARGS` with stdout and stderr; with `seconds` > 0 it is killed after that long
// (timeout(1), status 124): for inputs that must not make it wait.
inline CommandRun landsite(const std::string& args, int seconds = 0) {
    const std::string prefix = seconds > 0 ? "timeout " + std::to_string(seconds) + " " : std::string();
    const std::string command = prefix + std::string(LANDSITE_BINARY_DIR) + "/landsite " + args + " 2>&1";
    CommandRun run;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return run;
    std::array<char, 4096> buffer;
    std::size_t n;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
    const int raw = pclose(pipe);
    run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return run;
}

}  // namespace landsite::test
