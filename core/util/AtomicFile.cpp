#include "util/AtomicFile.h"

#include "util/Error.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace passage::core {
namespace {

namespace fs = std::filesystem;

thread_local OutputTransaction* openTransaction = nullptr;

/// The temporary files that exist right now, for the signal handler: fixed
/// slots of fixed size, since a handler may only call async-signal-safe
/// functions (unlink, raise), not touch a std::vector that is being resized.
constexpr int kTemporarySlots = 256;
constexpr std::size_t kSlotPathBytes = 4096;
char temporaryPaths[kTemporarySlots][kSlotPathBytes];
std::atomic<bool> slotInUse[kTemporarySlots];

int registerTemporary(const std::string& path)
{
    if (path.size() >= kSlotPathBytes)
        return -1;
    for (int i = 0; i < kTemporarySlots; ++i) {
        bool expected = false;
        if (slotInUse[i].load() || !slotInUse[i].compare_exchange_strong(expected, true))
            continue;
        std::memcpy(temporaryPaths[i], path.c_str(), path.size() + 1);
        std::atomic_signal_fence(std::memory_order_seq_cst);
        return i;
    }
    return -1;
}

void forgetTemporary(const std::string& path)
{
    for (int i = 0; i < kTemporarySlots; ++i)
        if (slotInUse[i].load() && path == temporaryPaths[i])
            slotInUse[i].store(false);
}

void removeTemporary(const std::string& path)
{
    std::error_code ec;
    fs::remove(path, ec);
    forgetTemporary(path);
}

extern "C" void removeTemporariesAndDie(int signal)
{
    for (int i = 0; i < kTemporarySlots; ++i)
        if (slotInUse[i].load())
            ::unlink(temporaryPaths[i]);
    std::signal(signal, SIG_DFL);
    std::raise(signal);
}

std::string temporaryNameFor(const std::string& path)
{
    static thread_local std::mt19937_64 rng{std::random_device{}()};
    fs::path p(path);
    std::string name = "." + p.filename().string() + ".tmp" + std::to_string(::getpid()) + "-" +
                       std::to_string(rng() % 1000000007ULL);
    return (p.parent_path() / name).string();
}

/// Only a missing path or a regular file may be replaced: renaming over a
/// symlink would replace the link, renaming over a device node or a FIFO
/// would replace it by a plain file (as root, /dev/null).
void requireReplaceable(const std::string& path)
{
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(path, ec);
    if (ec || status.type() == fs::file_type::not_found || status.type() == fs::file_type::regular)
        return;
    const char* what = "not a regular file";
    switch (status.type()) {
    case fs::file_type::symlink: what = "a symbolic link"; break;
    case fs::file_type::directory: what = "a directory"; break;
    case fs::file_type::block:
    case fs::file_type::character: what = "a device"; break;
    case fs::file_type::fifo: what = "a FIFO"; break;
    case fs::file_type::socket: what = "a socket"; break;
    default: break;
    }
    throw InputError("output file '" + path + "': is " + what +
                     "; passage writes regular files only and does not replace or write through it (give the path "
                     "of a regular file)");
}

void renameIntoPlace(const std::string& tmp, const std::string& path)
{
    requireReplaceable(path);
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        removeTemporary(tmp);
        throw InputError("output file '" + path + "': cannot rename the temporary file into place: " + why);
    }
    forgetTemporary(tmp);
}

} // namespace

void writeFileAtomicallyWith(const std::string& path, const std::function<void(const std::string&)>& write)
{
    if (path.empty())
        throw InputError("output file: empty path");
    const fs::path parent = fs::path(path).parent_path();
    if (!parent.empty() && !fs::is_directory(parent))
        throw InputError("output file '" + path + "': directory '" + parent.string() + "' does not exist");
    requireReplaceable(path);
    const std::string tmp = temporaryNameFor(path);
    registerTemporary(tmp);
    try {
        write(tmp);
    } catch (...) {
        removeTemporary(tmp);
        throw;
    }
    if (openTransaction)
        openTransaction->pending_.emplace_back(tmp, path);
    else
        renameIntoPlace(tmp, path);
}

void writeFileAtomically(const std::string& path, const std::string& contents)
{
    writeFileAtomicallyWith(path, [&](const std::string& tmp) {
        const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0)
            throw InputError("output file '" + path + "': cannot create '" + tmp + "': " + std::strerror(errno));
        std::size_t done = 0;
        while (done < contents.size()) {
            const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
            if (n < 0 && errno == EINTR)
                continue;
            if (n <= 0) {
                const std::string why = std::strerror(errno);
                ::close(fd);
                throw InputError("output file '" + path + "': write failed: " + why);
            }
            done += static_cast<std::size_t>(n);
        }
        const bool synced = ::fsync(fd) == 0;
        const std::string why = std::strerror(errno);
        if (::close(fd) != 0 || !synced)
            throw InputError("output file '" + path + "': write failed: " + why);
    });
}

OutputTransaction::OutputTransaction()
{
    if (openTransaction)
        throw std::logic_error("OutputTransaction: one is already open on this thread");
    openTransaction = this;
}

OutputTransaction::~OutputTransaction()
{
    openTransaction = nullptr;
    removeTemporaries();
}

void OutputTransaction::removeTemporaries()
{
    for (const auto& [tmp, path] : pending_)
        if (!tmp.empty())
            removeTemporary(tmp);
    pending_.clear();
}

void OutputTransaction::commit()
{
    openTransaction = nullptr;
    // Every target is checked before the first rename, so a refusal leaves
    // nothing half committed.
    try {
        for (const auto& [tmp, path] : pending_)
            requireReplaceable(path);
        for (std::size_t i = 0; i < pending_.size(); ++i) {
            renameIntoPlace(pending_[i].first, pending_[i].second);
            pending_[i].first.clear();
        }
    } catch (...) {
        removeTemporaries();
        throw;
    }
    pending_.clear();
}

void removeTemporaryFilesOnSignals()
{
    struct sigaction action {};
    action.sa_handler = removeTemporariesAndDie;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    for (int signal : {SIGINT, SIGTERM, SIGHUP})
        sigaction(signal, &action, nullptr);
}

} // namespace passage::core
