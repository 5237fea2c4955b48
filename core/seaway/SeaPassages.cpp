#include "seaway/SeaPassages.h"

#include "util/Error.h"
#include "util/ShippedResource.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace passage::core {
namespace {

using nlohmann::json;

/// Where in the file a value sits, for messages: "passages.json: canals[1].path[3].lat".
class KeyPath {
public:
    KeyPath(std::string file, std::string path) : file_(std::move(file)), path_(std::move(path)) {}
    KeyPath operator/(const std::string& key) const { return {file_, path_.empty() ? key : path_ + "." + key}; }
    KeyPath operator[](std::size_t index) const { return {file_, path_ + "[" + std::to_string(index) + "]"}; }
    [[noreturn]] void fail(const std::string& expected) const
    {
        throw InputError(file_ + ": " + (path_.empty() ? std::string("top level") : path_) + ": " + expected);
    }

private:
    std::string file_, path_;
};

const json& member(const json& object, const char* key, const KeyPath& at)
{
    if (!object.is_object())
        at.fail("expected an object");
    const auto it = object.find(key);
    if (it == object.end())
        (at / key).fail("missing; expected it to be given");
    return *it;
}

std::string stringAt(const json& object, const char* key, const KeyPath& at)
{
    const json& value = member(object, key, at);
    if (!value.is_string() || value.get<std::string>().empty())
        (at / key).fail("expected a non-empty string");
    return value.get<std::string>();
}

double numberIn(const json& value, const KeyPath& at, double lo, double hi)
{
    if (!value.is_number() || !(value.get<double>() >= lo && value.get<double>() <= hi)) {
        std::ostringstream range;
        range << "expected a number in " << lo << ".." << hi << ", got " << value.dump();
        at.fail(range.str());
    }
    return value.get<double>();
}

std::optional<double> optionalPositive(const json& object, const char* key, const KeyPath& at)
{
    const auto it = object.find(key);
    if (it == object.end() || it->is_null())
        return std::nullopt;
    return numberIn(*it, at / key, 1e-3, 1e4);
}

LatLon latLonAt(const json& value, const KeyPath& at)
{
    return {numberIn(member(value, "lat", at), at / "lat", -90.0, 90.0),
            numberIn(member(value, "lon", at), at / "lon", -180.0, 180.0)};
}

std::vector<LatLon> positionsAt(const json& object, const char* key, const KeyPath& at, std::size_t minimum)
{
    const json& list = member(object, key, at);
    if (!list.is_array() || list.size() < minimum)
        (at / key).fail("expected a list of at least " + std::to_string(minimum) + " {\"lat\", \"lon\"} positions");
    std::vector<LatLon> positions;
    for (std::size_t i = 0; i < list.size(); ++i)
        positions.push_back(latLonAt(list[i], (at / key)[i]));
    return positions;
}

/// A table of rows {x, limit} under `key`, x increasing; empty when absent.
template <class Row>
std::vector<Row> tableAt(const json& limits, const char* key, const char* xKey, const char* limitKey,
                         double Row::*x, double Row::*limit, const KeyPath& at)
{
    std::vector<Row> rows;
    const auto it = limits.find(key);
    if (it == limits.end())
        return rows;
    const KeyPath tableAt = at / key;
    if (!it->is_array() || it->empty())
        tableAt.fail(std::string("expected a list of {\"") + xKey + "\", \"" + limitKey + "\"} rows");
    for (std::size_t i = 0; i < it->size(); ++i) {
        const json& item = (*it)[i];
        Row row;
        row.*x = numberIn(member(item, xKey, tableAt[i]), tableAt[i] / xKey, 1.0, 1000.0);
        row.*limit = numberIn(member(item, limitKey, tableAt[i]), tableAt[i] / limitKey, 0.5, 200.0);
        if (!rows.empty() && row.*x <= rows.back().*x)
            (tableAt[i] / xKey).fail(std::string("expected ") + xKey + " in increasing order");
        rows.push_back(row);
    }
    return rows;
}

PassageLimits limitsAt(const json& value, const KeyPath& at)
{
    PassageLimits limits;
    limits.name = stringAt(value, "name", at);
    limits.source = stringAt(value, "source", at);
    limits.length_m = optionalPositive(value, "length_m", at);
    limits.beam_m = optionalPositive(value, "beam_m", at);
    limits.draught_m = optionalPositive(value, "draught_m", at);
    limits.airDraught_m = optionalPositive(value, "air_draught_m", at);
    limits.draughtByBeam = tableAt(value, "draught_by_beam", "beam_m", "max_draught_m", &DraughtForBeam::beam_m,
                                   &DraughtForBeam::maxDraught_m, at);
    limits.beamByLength = tableAt(value, "beam_by_length", "length_m", "max_beam_m", &BeamForLength::length_m,
                                  &BeamForLength::maxBeam_m, at);
    if (!limits.length_m && !limits.beam_m && !limits.draught_m && !limits.airDraught_m &&
        limits.draughtByBeam.empty() && limits.beamByLength.empty())
        at.fail("expected at least one of length_m, beam_m, draught_m, air_draught_m, draught_by_beam, "
                "beam_by_length");
    return limits;
}

Canal canalAt(const json& value, const KeyPath& at)
{
    Canal canal;
    canal.id = stringAt(value, "id", at);
    canal.name = stringAt(value, "name", at);
    canal.path = positionsAt(value, "path", at, 2);
    canal.length_km = numberIn(member(value, "length_km", at), at / "length_km", 0.1, 1000.0);
    canal.lengthSource = stringAt(value, "length_source", at);
    const json& sets = member(value, "lock_sets", at);
    if (!sets.is_array() || sets.empty())
        (at / "lock_sets").fail("expected a list of at least one set of limits");
    for (std::size_t i = 0; i < sets.size(); ++i)
        canal.lockSets.push_back(limitsAt(sets[i], (at / "lock_sets")[i]));
    return canal;
}

Strait straitAt(const json& value, const KeyPath& at)
{
    Strait strait;
    strait.id = stringAt(value, "id", at);
    strait.name = stringAt(value, "name", at);
    LandRing ring = positionsAt(value, "closing_area", at, 3);
    ring.push_back(ring.front());
    strait.closingArea = {ring};
    if (const auto it = value.find("limits"); it != value.end())
        strait.limits = limitsAt(*it, at / "limits");
    if (value.contains("transit"))
        strait.transit = positionsAt(value, "transit", at, 2);
    return strait;
}

NamedPoint pointAt(const json& value, const KeyPath& at)
{
    return {stringAt(value, "id", at), stringAt(value, "name", at), latLonAt(value, at)};
}

template <class Item, class Read>
std::vector<Item> listAt(const json& root, const char* key, const KeyPath& at, Read read)
{
    const json& list = member(root, key, at);
    if (!list.is_array())
        (at / key).fail("expected a list");
    std::vector<Item> items;
    for (std::size_t i = 0; i < list.size(); ++i)
        items.push_back(read(list[i], (at / key)[i]));
    return items;
}

/// Canal and strait ids share one name space (the user closes either by id);
/// named points have their own.
void checkUniqueIds(const std::vector<Canal>& canals, const std::vector<Strait>& straits,
                    const std::vector<NamedPoint>& points, const KeyPath& at)
{
    std::set<std::string> passages, named;
    for (std::size_t i = 0; i < canals.size(); ++i)
        if (!passages.insert(canals[i].id).second)
            (at / "canals")[i].fail("id '" + canals[i].id + "' is used twice; expected unique ids");
    for (std::size_t i = 0; i < straits.size(); ++i)
        if (!passages.insert(straits[i].id).second)
            (at / "straits")[i].fail("id '" + straits[i].id + "' is used twice; expected unique ids");
    for (std::size_t i = 0; i < points.size(); ++i)
        if (!named.insert(points[i].id).second)
            (at / "points")[i].fail("id '" + points[i].id + "' is used twice; expected unique ids");
}

template <class Item>
const Item* findById(const std::vector<Item>& items, const std::string& id)
{
    for (const Item& item : items)
        if (item.id == id)
            return &item;
    return nullptr;
}

std::string metres(double value, int decimals)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

/// A limit as the authority gives it: two decimals where it has them (32.31),
/// one otherwise (235.0).
std::string limitText(double value)
{
    const double hundredths = std::round(value * 100.0);
    return metres(value, std::fmod(hundredths, 10.0) != 0.0 ? 2 : 1);
}

std::string exceeds(const char* figure, double ship, double limit, const PassageLimits& limits,
                    const std::string& condition = "")
{
    return std::string(figure) + " " + metres(ship, 1) + " m exceeds the " + limitText(limit) + " m of " +
           limits.name + condition + " (" + limits.source + ")";
}

/// The limit the table gives at `value` (the first row's up to its x, then
/// interpolated), or nothing past the last row.
template <class Row>
std::optional<double> tableLimit(const std::vector<Row>& rows, double value, double Row::*x, double Row::*limit)
{
    if (value <= rows.front().*x)
        return rows.front().*limit;
    for (std::size_t k = 1; k < rows.size(); ++k) {
        if (value <= rows[k].*x) {
            const double t = (value - rows[k - 1].*x) / (rows[k].*x - rows[k - 1].*x);
            return rows[k - 1].*limit + t * (rows[k].*limit - rows[k - 1].*limit);
        }
    }
    return std::nullopt;
}

std::string joined(const std::vector<std::string>& parts, const char* separator)
{
    std::string text;
    for (const std::string& part : parts) {
        if (!text.empty())
            text += separator;
        text += part;
    }
    return text;
}

} // namespace

SeaPassages SeaPassages::parse(const std::string& jsonText, const std::string& sourceName)
{
    const KeyPath top(sourceName, "");
    json root;
    try {
        root = json::parse(jsonText);
    } catch (const json::parse_error& e) {
        throw InputError(sourceName + ": not valid JSON (" + e.what() + "); expected the passages file format");
    }
    if (!root.is_object())
        top.fail("expected an object with canals, straits and points");
    SeaPassages passages;
    passages.sourceName_ = sourceName;
    passages.canals_ = listAt<Canal>(root, "canals", top, canalAt);
    passages.straits_ = listAt<Strait>(root, "straits", top, straitAt);
    passages.points_ = listAt<NamedPoint>(root, "points", top, pointAt);
    checkUniqueIds(passages.canals_, passages.straits_, passages.points_, top);
    return passages;
}

const SeaPassages& SeaPassages::shipped()
{
    static const SeaPassages passages = load(defaultSeaPassagesPath());
    return passages;
}

SeaPassages SeaPassages::load(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(path + ": cannot be read; expected the canals, straits and points file (passages.json)");
    std::ostringstream text;
    text << in.rdbuf();
    return parse(text.str(), std::filesystem::path(path).filename().string());
}

const Canal* SeaPassages::canal(const std::string& id) const { return findById(canals_, id); }
const Strait* SeaPassages::strait(const std::string& id) const { return findById(straits_, id); }
const NamedPoint* SeaPassages::point(const std::string& id) const { return findById(points_, id); }

std::string defaultSeaPassagesPath()
{
    return shippedResourcePath("sea/passages.json", "the shipped canals and straits file");
}

std::string whyShipDoesNotFit(const PassageLimits& limits, const ShipDimensions& ship)
{
    std::vector<std::string> reasons;
    if (limits.length_m && ship.length_m > *limits.length_m)
        reasons.push_back(exceeds("length", ship.length_m, *limits.length_m, limits));
    if (limits.beam_m && ship.beam_m > *limits.beam_m)
        reasons.push_back(exceeds("beam", ship.beam_m, *limits.beam_m, limits));
    if (limits.draught_m && ship.draught_m > *limits.draught_m)
        reasons.push_back(exceeds("draught", ship.draught_m, *limits.draught_m, limits));
    if (!limits.draughtByBeam.empty()) {
        const std::optional<double> allowed =
            tableLimit(limits.draughtByBeam, ship.beam_m, &DraughtForBeam::beam_m, &DraughtForBeam::maxDraught_m);
        if (!allowed)
            reasons.push_back(exceeds("beam", ship.beam_m, limits.draughtByBeam.back().beam_m, limits,
                                      "'s beam and draught table"));
        else if (ship.draught_m > *allowed && !(limits.draught_m && ship.draught_m > *limits.draught_m))
            reasons.push_back(exceeds("draught", ship.draught_m, *allowed, limits,
                                      " for a beam of " + metres(ship.beam_m, 1) + " m"));
    }
    if (!limits.beamByLength.empty()) {
        const std::optional<double> allowed =
            tableLimit(limits.beamByLength, ship.length_m, &BeamForLength::length_m, &BeamForLength::maxBeam_m);
        if (!allowed && !(limits.length_m && ship.length_m > *limits.length_m))
            reasons.push_back(exceeds("length", ship.length_m, limits.beamByLength.back().length_m, limits,
                                      "'s length and beam table"));
        else if (allowed && ship.beam_m > *allowed && !(limits.beam_m && ship.beam_m > *limits.beam_m))
            reasons.push_back(exceeds("beam", ship.beam_m, *allowed, limits,
                                      " for a length of " + metres(ship.length_m, 1) + " m"));
    }
    return joined(reasons, "; ");
}

std::string whyShipCannotPass(const Canal& canal, const ShipDimensions& ship)
{
    std::vector<std::string> reasons;
    for (const PassageLimits& set : canal.lockSets) {
        std::string why = whyShipDoesNotFit(set, ship);
        if (why.empty())
            return {};
        reasons.push_back(std::move(why));
    }
    return joined(reasons, "; ");
}

std::string whyShipCannotPass(const Strait& strait, const ShipDimensions& ship)
{
    return strait.limits ? whyShipDoesNotFit(*strait.limits, ship) : std::string();
}

PassageClosures closuresFor(const SeaPassages& passages, const ShipDimensions& ship,
                            const std::vector<std::string>& closedByUser)
{
    std::set<std::string> byUser;
    for (const std::string& id : closedByUser) {
        if (!passages.canal(id) && !passages.strait(id)) {
            std::vector<std::string> known;
            for (const Canal& c : passages.canals())
                known.push_back(c.id);
            for (const Strait& s : passages.straits())
                known.push_back(s.id);
            throw InputError("closed passages: '" + id + "' is not a canal or strait of " + passages.sourceName() +
                             "; expected one of: " + joined(known, ", "));
        }
        byUser.insert(id);
    }
    PassageClosures closures;
    for (const Canal& canal : passages.canals()) {
        const std::string why = whyShipCannotPass(canal, ship);
        if (byUser.count(canal.id))
            closures.notes.push_back(canal.name + " closed by the user");
        else if (!why.empty())
            closures.notes.push_back(canal.name + " closed: the ship does not fit (" + why + ")");
        else
            continue;
        closures.closedCanals.insert(canal.id);
    }
    for (const Strait& strait : passages.straits()) {
        const std::string why = whyShipCannotPass(strait, ship);
        if (byUser.count(strait.id))
            closures.notes.push_back(strait.name + " closed by the user");
        else if (!why.empty())
            closures.notes.push_back(strait.name + " closed: the ship does not fit (" + why + ")");
        else
            continue;
        closures.closedAreas.push_back(strait.closingArea);
    }
    return closures;
}

} // namespace passage::core
