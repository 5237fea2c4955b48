#pragma once

#include "geo/LatLon.h"
#include "land/LandMask.h"

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace passage::core {

/// The dimensions of a ship that decide whether it fits a canal or strait.
struct ShipDimensions {
    double length_m = 0.0;   ///< length overall
    double beam_m = 0.0;
    double draught_m = 0.0;
};

/// One row of a draught table: the deepest draught allowed for ships up to
/// this beam. Between rows the allowed draught is interpolated linearly.
struct DraughtForBeam {
    double beam_m = 0.0;
    double maxDraught_m = 0.0;
};

/// One row of a beam table: the widest beam allowed for ships up to this
/// length (the Kiel Canal's 9.5 m draught class); interpolated linearly.
struct BeamForLength {
    double length_m = 0.0;
    double maxBeam_m = 0.0;
};

/// Limits of one way through (a lock set, a route through a strait). Every
/// figure is optional: a missing one does not limit. `name` is how messages
/// call it ("the Panamax locks"), `source` the authority and document.
struct PassageLimits {
    std::optional<double> length_m, beam_m, draught_m;
    /// Recorded from the authority for display; not checked, because the
    /// ship's dimensions do not include its air draught.
    std::optional<double> airDraught_m;
    /// A draught limit that depends on the beam (the Suez Canal's table);
    /// a ship wider than the last row does not fit.
    std::vector<DraughtForBeam> draughtByBeam;
    /// A beam limit that depends on the length; a ship longer than the last
    /// row does not fit.
    std::vector<BeamForLength> beamByLength;
    std::string name;
    std::string source;
};

/// A canal: its centre line from a sea approach point at one end to one at the
/// other, and its sets of limits; a ship fits when it fits any one set (the
/// Panama Canal's Neopanamax or Panamax locks).
struct Canal {
    std::string id, name;
    std::vector<LatLon> path;
    double length_km = 0.0;   ///< the authority's figure for the canal itself
    std::vector<PassageLimits> lockSets;
    std::string lengthSource;
};

/// A natural strait: a small quadrilateral across it that, added to the land,
/// closes the passage, and its limits where an authority states them.
struct Strait {
    std::string id, name;
    LandPolygon closingArea;
    std::optional<PassageLimits> limits;
    /// A path at sea through the strait on the shipped land, legs followed as
    /// geodesics, that crosses the closing area (for checks; may be empty).
    std::vector<LatLon> transit;
};

/// A named position at sea for via-points ("cape-of-good-hope").
struct NamedPoint {
    std::string id, name;
    LatLon position;
};

/// The canals, straits and named points of resources/sea/passages.json.
/// Immutable once loaded.
class SeaPassages {
public:
    /// Throws InputError naming the file and the key path at fault
    /// ("passages.json: canals[1].path[3].lat: expected a number in -90..90").
    static SeaPassages load(const std::string& path);
    /// The shipped resources/sea/passages.json, read once per process
    /// (throws as load() does; a later call tries again).
    static const SeaPassages& shipped();
    /// From JSON text already read; `sourceName` is used in error messages.
    static SeaPassages parse(const std::string& jsonText, const std::string& sourceName);

    const Canal* canal(const std::string& id) const;
    const Strait* strait(const std::string& id) const;
    const NamedPoint* point(const std::string& id) const;

    const std::vector<Canal>& canals() const { return canals_; }
    const std::vector<Strait>& straits() const { return straits_; }
    const std::vector<NamedPoint>& points() const { return points_; }
    const std::string& sourceName() const { return sourceName_; }

private:
    std::vector<Canal> canals_;
    std::vector<Strait> straits_;
    std::vector<NamedPoint> points_;
    std::string sourceName_;
};

/// Where the shipped resources/sea/passages.json is, looked for like
/// defaultLandPath(): PASSAGE_RESOURCE_DIR, the installed data directory, then
/// the source tree. Throws InputError listing the places looked at.
std::string defaultSeaPassagesPath();

/// Why the ship does not fit these limits, e.g. "beam 40.0 m exceeds the
/// Panamax locks' 32.31 m (ACP ...)"; empty when it fits.
std::string whyShipDoesNotFit(const PassageLimits& limits, const ShipDimensions& ship);

/// Why the ship cannot pass the canal: empty when it fits any lock set,
/// otherwise the reasons of every set, joined by "; ".
std::string whyShipCannotPass(const Canal& canal, const ShipDimensions& ship);

/// Why the ship cannot pass the strait: empty when it has no limits or the
/// ship fits them.
std::string whyShipCannotPass(const Strait& strait, const ShipDimensions& ship);

/// What to take out of the sea for one voyage.
struct PassageClosures {
    std::set<std::string> closedCanals;     ///< ids of canals not to cut open
    std::vector<LandPolygon> closedAreas;   ///< closing polygons of closed straits
    std::vector<std::string> notes;         ///< what was closed and why
};

/// The canals and straits closed for this ship: those the user closed
/// (`closedByUser` holds canal or strait ids) and those the ship is too big
/// for. An unknown id is an InputError listing the known ids.
PassageClosures closuresFor(const SeaPassages& passages, const ShipDimensions& ship,
                            const std::vector<std::string>& closedByUser);

} // namespace passage::core
