#pragma once
// Runs passage-cli (PASSAGE_CLI_PATH, set by the test's CMakeLists) as a
// user would, for tests of exit status and messages.
#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace passage::test {

struct CliRun {
    int status = -1;
    std::string output; // stdout and stderr together
};

/// A shell command line, its stdout and stderr together.
inline CliRun runShell(const std::string& commandLine)
{
    CliRun r;
    const std::string cmd = commandLine + " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe)
        return r;
    std::array<char, 4096> buf{};
    while (fgets(buf.data(), buf.size(), pipe))
        r.output += buf.data();
    const int st = pclose(pipe);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r;
}

inline CliRun runCli(const std::string& args) { return runShell(std::string(PASSAGE_CLI_PATH) + " " + args); }

} // namespace passage::test
