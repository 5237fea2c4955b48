// passage-cli batch: plans every job of a JSON Lines manifest into a JSON
// Lines results file, one line a job, through one BatchCache (core/batch):
// a forecast is read once for all the jobs that use it. A share of the jobs
// (--shard I/N, or a Slurm job array's task) runs in each process.
#include "cli/Commands.h"

#include "batch/BatchCache.h"
#include "batch/BatchJob.h"
#include "util/Error.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace passage::cli {

using namespace passage::core;

namespace {

/// Which of N processes this is: it runs the manifest entries whose index
/// mod count == index (0-based).
struct Shard {
    long index = 0;
    long count = 1;
    std::string from; ///< "--shard" or "Slurm array task ..."; empty without shards
};

std::optional<long> wholeNumber(const std::string& text)
{
    if (text.empty() || text.size() > 12 || text.find_first_not_of("0123456789") != std::string::npos)
        return std::nullopt;
    return std::stol(text);
}

Shard parseShard(const std::string& text)
{
    const auto wrong = [&](const std::string& why) {
        return InputError("--shard '" + text + "': " + why +
                          "; expected I/N with I counted from 0, 0 <= I < N, e.g. --shard 0/4 .. --shard 3/4");
    };
    const size_t slash = text.find('/');
    if (slash == std::string::npos)
        throw wrong("no '/'");
    const auto index = wholeNumber(text.substr(0, slash));
    const auto count = wholeNumber(text.substr(slash + 1));
    if (!index || !count)
        throw wrong("I and N must be whole numbers");
    if (*count < 1)
        throw wrong("N must be at least 1");
    if (*index >= *count)
        throw wrong("I must be less than N");
    return Shard{*index, *count, "--shard " + text};
}

std::optional<long> slurmVariable(const char* name, bool required)
{
    const char* value = std::getenv(name);
    if (!value) {
        if (required)
            throw InputError(std::string("SLURM_ARRAY_TASK_ID is set but ") + name +
                             " is not; expected a Slurm job array's variables, or give --shard I/N");
        return std::nullopt;
    }
    const auto number = wholeNumber(value);
    if (!number)
        throw InputError(std::string(name) + "='" + value + "': expected a whole number");
    return number;
}

/// The shard of a Slurm job array task (sbatch --array=MIN-MAX[:STEP]):
/// tasks MIN, MIN+STEP, ... are shards 0, 1, ... of SLURM_ARRAY_TASK_COUNT.
std::optional<Shard> slurmShard()
{
    const auto id = slurmVariable("SLURM_ARRAY_TASK_ID", false);
    if (!id)
        return std::nullopt;
    const long count = *slurmVariable("SLURM_ARRAY_TASK_COUNT", true);
    const long min = slurmVariable("SLURM_ARRAY_TASK_MIN", false).value_or(0);
    const long max = slurmVariable("SLURM_ARRAY_TASK_MAX", false).value_or(min + count - 1);
    const long step = std::max(1L, slurmVariable("SLURM_ARRAY_TASK_STEP", false).value_or(1));
    const std::string task = "Slurm array task " + std::to_string(*id) + " of " + std::to_string(min) + "-" +
                             std::to_string(max) + ":" + std::to_string(step);
    if (count < 1 || *id < min || (*id - min) % step != 0 || max != min + (count - 1) * step)
        throw InputError(task + " (" + std::to_string(count) +
                         " tasks) is not an evenly spaced array; expected --array=MIN-MAX[:STEP], or give --shard I/N");
    return Shard{(*id - min) / step, count, task};
}

/// --out with "{shard}" replaced by the shard's index; several shards must
/// not share one file (checked where they cannot agree: a Slurm array).
std::string outputPath(std::string out, const Shard& shard, bool shardFromSlurm)
{
    const std::string placeholder = "{shard}";
    const size_t at = out.find(placeholder);
    if (at != std::string::npos) {
        out.replace(at, placeholder.size(), std::to_string(shard.index));
        return out;
    }
    if (shardFromSlurm && shard.count > 1)
        throw InputError("--out '" + out + "': every task of the Slurm array (" + shard.from +
                         ") would write this one file; expected {shard} in it, e.g. --out results.{shard}.jsonl");
    return out;
}

/// The results file, locked for this process: complete lines only, each
/// appended whole and flushed to the disk before the next job starts.
class ResultsFile {
public:
    /// Opens (creates) `path`, keeps the ids whose line says "ok", and drops
    /// the rest: error lines (their jobs run again) and a partial last line
    /// (a run killed while writing it), saying so on stderr.
    explicit ResultsFile(const std::string& path);
    ~ResultsFile()
    {
        if (fd_ >= 0)
            ::close(fd_);
    }
    ResultsFile(const ResultsFile&) = delete;
    ResultsFile& operator=(const ResultsFile&) = delete;

    bool done(const std::string& id) const { return done_.count(id) > 0; }
    std::size_t doneCount() const { return done_.size(); }
    void append(const std::string& line);

private:
    void openLocked();
    /// Keeps the complete "ok" lines of `text`; true when anything was dropped.
    bool keepDoneLines(const std::string& text, std::string& kept);
    void replaceWith(const std::string& kept);

    std::string path_;
    int fd_ = -1;
    std::set<std::string> done_;
};

[[noreturn]] void failOn(const std::string& path, const std::string& what)
{
    throw InputError("--out '" + path + "': " + what + ": " + std::strerror(errno));
}

ResultsFile::ResultsFile(const std::string& path) : path_(path)
{
    openLocked();
    std::ifstream in(path_, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::string kept;
    if (keepDoneLines(text, kept))
        replaceWith(kept);
}

void ResultsFile::openLocked()
{
    // Locked, then checked to be the file at `path` still: another run may
    // have replaced it (replaceWith) while this one waited to open it.
    for (int attempt = 0; attempt < 10; ++attempt) {
        fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
        if (fd_ < 0)
            failOn(path_, "cannot be opened for writing");
        struct stat opened {}, named {};
        if (::fstat(fd_, &opened) != 0 || !S_ISREG(opened.st_mode))
            throw InputError("--out '" + path_ + "': not a regular file; expected a results file (JSON Lines)");
        if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
            throw InputError("--out '" + path_ + "' is being written by another passage-cli batch; expected one "
                             "process a results file (give each shard its own, e.g. --out results.{shard}.jsonl)");
        if (::stat(path_.c_str(), &named) == 0 && named.st_ino == opened.st_ino && named.st_dev == opened.st_dev)
            return;
        ::close(fd_);
    }
    throw InputError("--out '" + path_ + "': replaced while being opened, again and again; expected one process a file");
}

bool ResultsFile::keepDoneLines(const std::string& text, std::string& kept)
{
    bool dropped = false;
    std::size_t start = 0, lineNumber = 0;
    while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        ++lineNumber;
        if (end == std::string::npos) {
            std::cerr << "passage-cli: batch: " << path_ << ": line " << lineNumber
                      << " is incomplete (a run stopped while writing it); dropped, its job runs again\n";
            return true;
        }
        const std::string line = text.substr(start, end - start);
        start = end + 1;
        nlohmann::json result;
        try {
            result = nlohmann::json::parse(line);
        } catch (const nlohmann::json::exception&) {
        }
        const bool ok = result.is_object() && result.value("status", "") == "ok" && result.contains("id") &&
                        result["id"].is_string();
        if (ok && done_.insert(result["id"].get<std::string>()).second)
            kept += line + "\n";
        else
            dropped = true; // an error (retried), a duplicate or a line that is not a result
    }
    return dropped;
}

void ResultsFile::replaceWith(const std::string& kept)
{
    const std::string temporary = path_ + ".tmp" + std::to_string(::getpid());
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        failOn(temporary, "cannot be created");
    const bool written = ::write(fd, kept.data(), kept.size()) == static_cast<ssize_t>(kept.size()) && ::fsync(fd) == 0;
    ::close(fd);
    if (!written || std::rename(temporary.c_str(), path_.c_str()) != 0) {
        std::remove(temporary.c_str());
        failOn(path_, "cannot be rewritten without its unfinished lines");
    }
    // Still this process's: the lock is taken on the new file before the old one's is let go.
    const int fresh = ::open(path_.c_str(), O_RDWR | O_APPEND | O_CLOEXEC);
    if (fresh < 0 || ::flock(fresh, LOCK_EX | LOCK_NB) != 0)
        failOn(path_, "cannot be reopened after rewriting");
    ::close(fd_);
    fd_ = fresh;
}

void ResultsFile::append(const std::string& line)
{
    const std::string text = line + "\n";
    std::size_t written = 0;
    while (written < text.size()) {
        const ssize_t n = ::write(fd_, text.data() + written, text.size() - written);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            failOn(path_, "cannot be written");
        written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd_) != 0)
        failOn(path_, "cannot be flushed to the disk");
}

struct BatchArgs {
    std::string manifest;
    std::string out;
    std::optional<Shard> shard;
};

BatchArgs parseBatchArgs(const std::vector<std::string>& args)
{
    BatchArgs a;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& s = args[i];
        if (s == "--out")
            a.out = optionValue(args, i);
        else if (s == "--shard")
            a.shard = parseShard(optionValue(args, i));
        else if (!s.empty() && s[0] == '-')
            throw InputError("unknown option '" + s + "'; see passage-cli --help");
        else if (a.manifest.empty())
            a.manifest = s;
        else
            throw InputError("unexpected argument '" + s + "': batch takes one manifest");
    }
    if (a.manifest.empty() || a.out.empty())
        throw InputError("batch: expected MANIFEST.jsonl --out RESULTS.jsonl [--shard I/N]");
    return a;
}

struct Tally {
    long planned = 0, skipped = 0, failed = 0;
};

/// Runs one entry of the manifest into `results`: a job not yet done, or a
/// malformed line (on stderr, and as an error line when it has an id).
void runEntry(const ManifestEntry& entry, BatchCache& cache, ResultsFile& results, Tally& tally)
{
    if (!entry.isJob()) {
        std::cerr << "passage-cli: error: " << entry.error.message << "\n";
        ++tally.failed;
        if (!entry.error.id.empty())
            results.append(resultLineText(
                {{"id", entry.error.id}, {"status", "error"}, {"exit", kExitBadInput}, {"error", entry.error.message}}));
        return;
    }
    if (results.done(entry.job.id)) {
        ++tally.skipped;
        return;
    }
    const nlohmann::json result = cache.run(entry.job);
    results.append(resultLineText(result));
    if (result["status"] == "ok") {
        ++tally.planned;
        return;
    }
    ++tally.failed;
    std::cerr << "passage-cli: batch: job '" << entry.job.id << "' (line " << entry.job.line
              << "): " << result.value("error", std::string("not planned")) << "\n";
}

} // namespace

int runBatch(const std::vector<std::string>& args)
{
    const BatchArgs a = parseBatchArgs(args);
    const std::optional<Shard> fromSlurm = a.shard ? std::nullopt : slurmShard();
    const Shard shard = a.shard ? *a.shard : fromSlurm.value_or(Shard{});
    const std::string out = outputPath(a.out, shard, fromSlurm.has_value());
    const std::vector<ManifestEntry> entries = readManifest(a.manifest);
    ResultsFile results(out);

    BatchCache cache;
    Tally tally;
    long owned = 0;
    for (std::size_t k = 0; k < entries.size(); ++k)
        if (static_cast<long>(k % static_cast<std::size_t>(shard.count)) == shard.index) {
            ++owned;
            runEntry(entries[k], cache, results, tally);
        }
    std::cout << "batch: " << owned << " of " << entries.size() << " jobs"
              << (shard.from.empty() ? "" : " (shard " + std::to_string(shard.index) + "/" +
                                                std::to_string(shard.count) + ", " + shard.from + ")")
              << ": " << tally.planned << " planned, " << tally.skipped << " already done, " << tally.failed
              << " failed; forecasts read " << cache.forecastReads() << ", passages prepared "
              << cache.passagesPrepared() << " -> " << out << "\n";
    return tally.failed > 0 ? kExitInfeasible : kExitOk;
}

} // namespace passage::cli
