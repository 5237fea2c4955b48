#pragma once

#include <nlohmann/json.hpp>

#include <istream>
#include <string>
#include <vector>

namespace passage::core {

/// One plan of a batch: a voyage-file object and the name of its result.
struct BatchJob {
    std::string id;
    nlohmann::json voyage; ///< a voyage-file object, as voyageFromJson reads it
    int line = 0;          ///< the manifest line it came from, 1-based; 0 when not from a manifest
    /// The folder relative file names of the voyage (forecast files, land,
    /// closed areas) are read from: the manifest's folder; empty for the
    /// current directory.
    std::string baseDirectory;
};

/// One manifest line -> its jobs. A line (JSON Lines: one JSON object a
/// line) is either
///
///     {"id": "tokyo-sf", "voyage": {...}}
///
/// which is one job with that id, or
///
///     {"id": "tokyo-sf", "voyage": {...},
///      "departures": ["2026-06-01T00:00:00Z", ...], "forecasts": ["a.grib2", ["b-wind.grib2", "b-waves.grib2"], ...]}
///
/// which crosses the departures (each sets "departure_time") with the
/// forecasts (each sets "environment": {"source": "files", "files": [...]},
/// a string being one file, an array the files of one member; the other
/// environment keys are kept) into jobs, departures first:
///   "<id>/d<i>/f<j>" with both keys, "<id>/d<i>" with departures only,
///   "<id>/f<j>" with forecasts only; i and j count from 0 in the order given.
/// Either key may be left out; if present it must be a non-empty array. Each
/// job's voyage is validated (voyageFromJson) here, so a bad key is reported
/// with its line. Relative file names inside the line are relative to
/// `manifestDir` (BatchJob::baseDirectory). Throws InputError "line N: <key>:
/// <what was wrong>; expected ...". A blank line gives no job.
std::vector<BatchJob> expandManifestLine(const std::string& text, int lineNumber, const std::string& manifestDir);

/// A manifest line that could not be expanded: its number, its "id" when
/// the line held one (a string), and the message (as InputError::what()).
struct ManifestLineError {
    int line = 0;
    std::string id;
    std::string message;
};

/// One entry of a manifest in order: a job, or a malformed line. Shards
/// split entries (entry index mod n), so a malformed line belongs to one
/// shard as its job would have.
struct ManifestEntry {
    bool isJob() const { return error.line == 0; }
    BatchJob job;
    ManifestLineError error;
};

/// Every line of a manifest expanded, in order; malformed lines are entries
/// too, so the rest run. Throws InputError naming `manifestName` and both
/// lines when two jobs have the same id (results are keyed by id).
std::vector<ManifestEntry> parseManifest(std::istream& in, const std::string& manifestName,
                                         const std::string& manifestDir);
/// parseManifest of a file, relative names resolved against its folder (made
/// absolute). Throws InputError when the file cannot be read.
std::vector<ManifestEntry> readManifest(const std::string& path);

} // namespace passage::core
