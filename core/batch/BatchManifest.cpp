#include "batch/BatchJob.h"

#include "util/Error.h"
#include "util/JsonInput.h"
#include "util/UtcTime.h"
#include "voyage/Voyage.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>

namespace passage::core {
namespace {

std::string lineText(int lineNumber) { return "line " + std::to_string(lineNumber); }

[[noreturn]] void failAt(int lineNumber, const std::string& key, const std::string& what)
{
    throw InputError(lineText(lineNumber) + (key.empty() ? "" : ": " + key) + ": " + what);
}

bool isBlank(const std::string& text) { return text.find_first_not_of(" \t\r\n") == std::string::npos; }

std::string requireId(const nlohmann::json& line, int lineNumber)
{
    const auto it = line.find("id");
    if (it == line.end())
        failAt(lineNumber, "id", "missing; expected a job name, e.g. \"id\": \"tokyo-sf\"");
    if (!it->is_string() || it->get<std::string>().empty())
        failAt(lineNumber, "id", jsonExcerpt(*it) + " is not a non-empty string");
    const std::string id = it->get<std::string>();
    for (const char c : id)
        if (static_cast<unsigned char>(c) < 0x20)
            failAt(lineNumber, "id", "holds a control character; expected printable text");
    return id;
}

/// The line's "departures": each a valid ISO 8601 time, as written.
std::vector<std::string> departuresOf(const nlohmann::json& line, int lineNumber)
{
    const auto it = line.find("departures");
    if (it == line.end())
        return {};
    if (!it->is_array() || it->empty())
        failAt(lineNumber, "departures", "expected a non-empty array of ISO 8601 UTC times");
    std::vector<std::string> departures;
    for (size_t i = 0; i < it->size(); ++i) {
        const nlohmann::json& d = (*it)[i];
        const std::string key = "departures[" + std::to_string(i) + "]";
        if (!d.is_string() || !parseUtcTime(d.get<std::string>()))
            failAt(lineNumber, key, jsonExcerpt(d) + " is not an ISO 8601 UTC time; expected e.g. \"2026-06-01T00:00:00Z\"");
        departures.push_back(d.get<std::string>());
    }
    return departures;
}

/// The line's "forecasts": each the file list of one forecast (a string is one file).
std::vector<nlohmann::json> forecastsOf(const nlohmann::json& line, int lineNumber)
{
    const auto it = line.find("forecasts");
    if (it == line.end())
        return {};
    if (!it->is_array() || it->empty())
        failAt(lineNumber, "forecasts", "expected a non-empty array of file names (or arrays of file names)");
    std::vector<nlohmann::json> forecasts;
    for (size_t i = 0; i < it->size(); ++i) {
        const nlohmann::json& f = (*it)[i];
        const std::string key = "forecasts[" + std::to_string(i) + "]";
        const nlohmann::json files = f.is_string() ? nlohmann::json::array({f}) : f;
        bool good = files.is_array() && !files.empty();
        for (const auto& name : files)
            good = good && name.is_string() && !name.get<std::string>().empty();
        if (!good)
            failAt(lineNumber, key, jsonExcerpt(f) + " is not a file name or a non-empty array of file names");
        forecasts.push_back(files);
    }
    return forecasts;
}

/// The job's voyage: the line's with its departure and forecast set.
nlohmann::json jobVoyage(const nlohmann::json& voyage, const std::string* departure, const nlohmann::json* files)
{
    nlohmann::json v = voyage;
    if (departure)
        v["departure_time"] = *departure;
    if (files) {
        applySetting(v, "environment.source=files"); // drops the keys the old source read
        v["environment"]["files"] = *files;
    }
    return v;
}

BatchJob validatedJob(std::string id, nlohmann::json voyage, int lineNumber, const std::string& manifestDir)
{
    (void)voyageFromJson(voyage, lineText(lineNumber) + ": job '" + id + "': voyage");
    return BatchJob{std::move(id), std::move(voyage), lineNumber, manifestDir};
}

} // namespace

std::vector<BatchJob> expandManifestLine(const std::string& text, int lineNumber, const std::string& manifestDir)
{
    if (isBlank(text))
        return {};
    nlohmann::json line;
    try {
        line = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        failAt(lineNumber, "", std::string("not JSON (") + e.what() + "); expected one JSON object a line");
    }
    if (!line.is_object())
        failAt(lineNumber, "", "expected a JSON object {\"id\": ..., \"voyage\": {...}}, got " + jsonExcerpt(line));
    for (const auto& [key, value] : line.items())
        if (key != "id" && key != "voyage" && key != "departures" && key != "forecasts")
            failAt(lineNumber, key, "unknown key; expected id, voyage, departures or forecasts");
    const std::string id = requireId(line, lineNumber);
    const auto voyage = line.find("voyage");
    if (voyage == line.end() || !voyage->is_object())
        failAt(lineNumber, "voyage", "expected a voyage-file object, e.g. the output of passage-cli preset paper");
    const std::vector<std::string> departures = departuresOf(line, lineNumber);
    const std::vector<nlohmann::json> forecasts = forecastsOf(line, lineNumber);

    std::vector<BatchJob> jobs;
    const size_t nd = std::max<size_t>(departures.size(), 1), nf = std::max<size_t>(forecasts.size(), 1);
    for (size_t i = 0; i < nd; ++i)
        for (size_t j = 0; j < nf; ++j) {
            const std::string* d = departures.empty() ? nullptr : &departures[i];
            const nlohmann::json* f = forecasts.empty() ? nullptr : &forecasts[j];
            const std::string jobId =
                id + (d ? "/d" + std::to_string(i) : "") + (f ? "/f" + std::to_string(j) : "");
            jobs.push_back(validatedJob(jobId, jobVoyage(*voyage, d, f), lineNumber, manifestDir));
        }
    return jobs;
}

namespace {

/// The "id" of a line that did not expand, when it holds one.
std::string idOfMalformedLine(const std::string& text)
{
    try {
        const nlohmann::json line = nlohmann::json::parse(text);
        if (line.is_object() && line.contains("id") && line["id"].is_string())
            return line["id"].get<std::string>();
    } catch (const nlohmann::json::exception&) {
    }
    return {};
}

} // namespace

std::vector<ManifestEntry> parseManifest(std::istream& in, const std::string& manifestName,
                                         const std::string& manifestDir)
{
    std::vector<ManifestEntry> entries;
    std::map<std::string, int> lineOfId;
    std::string text;
    for (int lineNumber = 1; std::getline(in, text); ++lineNumber) {
        std::vector<BatchJob> jobs;
        try {
            jobs = expandManifestLine(text, lineNumber, manifestDir);
        } catch (const InputError& e) {
            const std::string id = idOfMalformedLine(text);
            const auto [it, fresh] = lineOfId.emplace(id, lineNumber);
            if (!id.empty() && !fresh)
                throw InputError(manifestName + ": line " + std::to_string(lineNumber) + ": id '" + id +
                                 "' is also the id of a job of line " + std::to_string(it->second) +
                                 "; expected ids unique over the manifest (results are keyed by id)");
            entries.push_back(ManifestEntry{{}, ManifestLineError{lineNumber, id, manifestName + ": " + e.what()}});
            continue;
        }
        for (BatchJob& job : jobs) {
            const auto [it, fresh] = lineOfId.emplace(job.id, lineNumber);
            if (!fresh)
                throw InputError(manifestName + ": line " + std::to_string(lineNumber) + ": job id '" + job.id +
                                 "' is also the id of a job of line " + std::to_string(it->second) +
                                 "; expected ids unique over the manifest (results are keyed by id)");
            entries.push_back(ManifestEntry{std::move(job), {}});
        }
    }
    if (in.bad())
        throw InputError(manifestName + ": read error after line " + std::to_string(entries.size()));
    return entries;
}

std::vector<ManifestEntry> readManifest(const std::string& path)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw InputError("manifest '" + path + "' is a directory; expected a JSON Lines file");
    std::ifstream in(path);
    if (!in)
        throw InputError("manifest '" + path + "' cannot be read; expected a JSON Lines file, one job a line");
    const std::string dir = std::filesystem::absolute(path).parent_path().lexically_normal().string();
    return parseManifest(in, "manifest '" + path + "'", dir);
}

} // namespace passage::core
