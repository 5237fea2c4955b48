#include "environment/ForecastProbe.h"

#include "environment/ForecastFile.h"
#include "util/Error.h"

#include <cpl_error.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string_view>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace passage::core {
namespace {

constexpr std::string_view kHdf5Signature("\x89HDF\r\n\x1a\n", 8);
constexpr std::string_view kHdf4Signature("\x0e\x03\x13\x01", 4);

std::string bytesAt(std::ifstream& in, std::uint64_t offset, std::size_t size)
{
    std::string bytes(size, '\0');
    in.clear();
    in.seekg(static_cast<std::streamoff>(offset));
    in.read(bytes.data(), static_cast<std::streamsize>(size));
    bytes.resize(static_cast<std::size_t>(in.gcount()));
    return bytes;
}

std::string signalName(int signal)
{
    switch (signal) {
    case SIGSEGV: return "SIGSEGV";
    case SIGBUS: return "SIGBUS";
    case SIGABRT: return "SIGABRT";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGKILL: return "SIGKILL";
    default: return "signal";
    }
}

/// The probe's time limit: reading is linear in the file's size.
std::chrono::milliseconds timeLimit(const std::string& path)
{
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(path, ec);
    return std::chrono::seconds(60) + std::chrono::milliseconds(ec ? 0 : bytes / (1 << 20) * 2000);
}

/// posix_spawn of `probe path` with stdin, stdout and stderr on /dev/null
/// (GDAL's complaints are the parent's to report). Returns the pid, or -1
/// with errno set.
pid_t spawnProbe(const std::string& probe, const std::string& path)
{
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    std::vector<char*> argv = {const_cast<char*>(probe.c_str()), const_cast<char*>(path.c_str()), nullptr};
    pid_t pid = -1;
    const int error = posix_spawn(&pid, probe.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (error != 0) {
        errno = error;
        return -1;
    }
    return pid;
}

/// Waits for `pid` up to `limit`, polling (1 ms, growing to 20 ms: a probe
/// of a small file ends in tens of milliseconds). Kills it at the limit.
/// Returns the wait status, or nullopt when it was killed for time. When the
/// status cannot be had (SIGCHLD ignored, so ECHILD) it returns 0, "read":
/// nothing is known, and the parent reads the file itself as before.
std::optional<int> waitWithLimit(pid_t pid, std::chrono::milliseconds limit)
{
    const auto deadline = std::chrono::steady_clock::now() + limit;
    auto pause = std::chrono::microseconds(1000);
    for (;;) {
        int status = 0;
        const pid_t done = ::waitpid(pid, &status, WNOHANG);
        if (done == pid)
            return status;
        if (done < 0 && errno == ECHILD)
            return 0;
        if (done < 0 && errno != EINTR)
            return 0;
        if (std::chrono::steady_clock::now() >= deadline) {
            ::kill(pid, SIGKILL);
            while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
            }
            return std::nullopt;
        }
        std::this_thread::sleep_for(pause);
        pause = std::min(pause * 2, std::chrono::microseconds(20000));
    }
}

} // namespace

bool readsThroughNetcdfOrHdf(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return false;
    const std::string head = bytesAt(in, 0, 8);
    if (head.size() >= 4 && head.compare(0, 3, "CDF") == 0 && (head[3] == 1 || head[3] == 2 || head[3] == 5))
        return true;
    if (head.size() >= 4 && head.compare(0, 4, kHdf4Signature) == 0)
        return true;
    for (std::uint64_t offset : {0, 512, 1024, 2048})
        if (bytesAt(in, offset, 8) == kHdf5Signature)
            return true;
    return false;
}

std::string forecastProbePath()
{
    std::vector<std::string> candidates;
    if (const char* env = std::getenv("PASSAGE_FORECAST_PROBE"); env && *env)
        candidates.push_back(env);
    candidates.push_back(PASSAGE_INSTALL_FORECAST_PROBE);
    candidates.push_back(PASSAGE_BUILD_FORECAST_PROBE);
    std::string looked;
    for (const std::string& candidate : candidates) {
        if (::access(candidate.c_str(), X_OK) == 0)
            return candidate;
        looked += (looked.empty() ? "" : ", ") + candidate;
    }
    throw InputError("passage-forecast-probe: the program that reads NetCDF files safely was not found (looked at " +
                     looked + "); expected it installed with passage or PASSAGE_FORECAST_PROBE set");
}

void requireReadableInAChildProcess(const std::string& path)
{
    const std::string probe = forecastProbePath();
    const pid_t pid = spawnProbe(probe, path);
    if (pid < 0)
        throw InputError(probe + ": cannot start it to read " + path + " (" + std::strerror(errno) +
                         "); expected an executable passage-forecast-probe");
    const auto limit = timeLimit(path);
    const std::optional<int> status = waitWithLimit(pid, limit);
    const std::string expected = " — the file is damaged; expected a NetCDF (classic or netCDF-4/HDF5) forecast "
                                 "file that GDAL can read (check it with ncdump -h or gdalinfo)";
    if (!status)
        throw InputError(path + ": the NetCDF/HDF5 library did not finish reading it within " +
                         std::to_string(limit.count() / 1000) + " s (in passage-forecast-probe)" + expected);
    if (WIFSIGNALED(*status))
        throw InputError(path + ": the NetCDF/HDF5 library crashed reading it (signal " +
                         std::to_string(WTERMSIG(*status)) + ", " + signalName(WTERMSIG(*status)) +
                         ", in passage-forecast-probe)" + expected);
    const int exit = WIFEXITED(*status) ? WEXITSTATUS(*status) : 0;
    if (exit != 0 && exit != 2 && exit != 3)
        throw InputError(path + ": the NetCDF/HDF5 library crashed reading it (passage-forecast-probe ended with "
                         "status " + std::to_string(exit) + ", as after a sanitizer's report)" + expected);
}

int probeForecastInThisProcess(const std::string& path)
{
    CPLSetErrorHandler(CPLQuietErrorHandler);
    try {
        const ForecastFile file = ForecastFile::openInThisProcess(path);
        for (const ForecastVariable& variable : file.variables())
            (void)file.read(variable, GriddedField::Kind::Scalar);
        return 0;
    } catch (const InputError&) {
        return 2;
    } catch (const std::exception&) {
        return 3;
    }
}

} // namespace passage::core
