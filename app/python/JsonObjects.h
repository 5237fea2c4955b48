#pragma once
// nlohmann::json <-> Python objects, numbers kept exact: a JSON double is the
// same Python float, an integer the same int.
#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include <string>

namespace passage::python {

/// dict, list, str, int, float, bool or None. A double that is not finite
/// becomes None, as nlohmann::json writes it (null) in the CLI's file.
pybind11::object toPython(const nlohmann::json& value);

/// The JSON of a Python value made of dict (str keys), list, tuple, str,
/// int, float, bool and None. Throws InputError naming `where` and the key
/// path ("voyage: grid.stages: ...") for anything else.
nlohmann::json toJson(pybind11::handle value, const std::string& where);

} // namespace passage::python
