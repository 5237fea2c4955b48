#pragma once
// What the module offers, as C++ functions over Python objects; module.cpp
// binds them. The voyage is read as passage-cli reads it (VoyageArgs.cpp):
// a file or a preset, then the settings (--set), then the strategies.
#include "plan/PreparedPassage.h"
#include "voyage/Voyage.h"

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace passage::python {

/// Where a voyage comes from and what is changed in it.
struct VoyageSource {
    pybind11::object voyage;               ///< a dict, a voyage file's path (str or os.PathLike), or None
    std::string preset;                    ///< for voyage None; empty: "paper"
    std::vector<std::string> strategies;   ///< replaces the voyage's when not empty
    std::vector<std::string> settings;     ///< "key.path=value", as --set
    std::string baseDirectory;             ///< for a dict's relative data paths; empty: the working folder
    std::string where = "voyage";          ///< names a dict in messages
};

/// The validated voyage. Throws InputError as passage-cli does, naming the
/// file ("voyage file 'x.json': ...") or `where` for a dict.
core::Voyage loadVoyage(const VoyageSource& source);

/// passage-cli plan --json, as Python objects.
pybind11::object plan(const VoyageSource& source);

/// What passage-cli evaluate takes besides the voyage.
struct EvaluateOptions {
    std::string strategy = "variable-rpm";
    double rpm = 0.0;        ///< for fixed-rpm; 0: not given
    double speed_kn = 0.0;   ///< for fixed-speed; 0: not given
};

/// passage-cli evaluate --json: `route` is a route file's path (RTZ, GPX,
/// GeoJSON, CSV) or a list of waypoints, each (lat, lon) or {"lat", "lon",
/// "name"}.
pybind11::object evaluate(pybind11::handle route, VoyageSource source, const EvaluateOptions& options);

/// A prepared passage held for Python.
class Passage {
public:
    explicit Passage(const VoyageSource& source);
    explicit Passage(core::PreparedPassagePtr prepared) : prepared_(std::move(prepared)) {}
    /// The plan of `strategies` (the voyage's when None) within
    /// `timeLimit_h` (the voyage's when None), as passage.plan returns it.
    pybind11::object solve(pybind11::object strategies, pybind11::object timeLimit_h) const;
    /// The same passage departing at `iso` (ISO 8601 UTC).
    Passage withDeparture(const std::string& iso) const;
    /// The effective voyage document.
    pybind11::object voyage() const;

private:
    core::PreparedPassagePtr prepared_;
};

/// passage._passage.BatchCache and read_manifest (BatchBindings.cpp).
void bindBatch(pybind11::module_& m);

} // namespace passage::python
