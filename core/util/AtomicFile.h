#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace passage::core {

/// Writes a file whole or not at all: `contents` go to a temporary file
/// beside `path` (".<name>.tmp<pid>-<n>"), flushed to the disk, which is
/// renamed over `path`. Only a regular file is ever replaced: a `path` that
/// is a symlink, a device, a FIFO, a socket or a directory is refused (an
/// InputError naming it) rather than replaced by a file or written through.
/// Throws InputError naming the path on failure; the temporary file is
/// removed. Inside an OutputTransaction the rename waits for its commit().
void writeFileAtomically(const std::string& path, const std::string& contents);

/// For writers that need a file name (GDAL drivers): `write(tmpPath)` must
/// create tmpPath; it is renamed to `path` on success, removed otherwise.
/// The same rules and the same transaction as writeFileAtomically.
void writeFileAtomicallyWith(const std::string& path, const std::function<void(const std::string& tmpPath)>& write);

/// Every output of one run, all or nothing: while a transaction is open on
/// this thread, writeFileAtomically* leave their temporary files in place;
/// commit() renames them all into place, in the order written. Destroyed
/// without commit() (an error part way through the run), it removes them,
/// so a run that fails leaves no output at all. One transaction a thread.
class OutputTransaction {
public:
    OutputTransaction();
    ~OutputTransaction();
    OutputTransaction(const OutputTransaction&) = delete;
    OutputTransaction& operator=(const OutputTransaction&) = delete;

    /// Renames every temporary file into place. Throws InputError naming the
    /// file when a rename fails; the files not yet renamed are removed (those
    /// already renamed stay: rename(2) does not span files).
    void commit();

    /// The outputs waiting for commit(), as (temporary, final) paths.
    const std::vector<std::pair<std::string, std::string>>& pending() const { return pending_; }

private:
    friend void writeFileAtomicallyWith(const std::string&, const std::function<void(const std::string&)>&);
    void removeTemporaries();

    std::vector<std::pair<std::string, std::string>> pending_;
};

/// Installs SIGINT, SIGTERM and SIGHUP handlers that remove the temporary
/// files of writes in progress (and of an open transaction), then end the
/// process by the same signal. SIGKILL cannot be caught: a .tmp file it
/// leaves is hidden and named by the process id that wrote it.
void removeTemporaryFilesOnSignals();

} // namespace passage::core
