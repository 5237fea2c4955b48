#pragma once
// Forecast options from an "environment" object, read as a voyage file's is:
// through the voyage reader (core/voyage), the one reader of voyage JSON.
#include "plan/PreparedPassage.h"
#include "util/Error.h"
#include "voyage/Voyage.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace passage::test {

/// `environment` as a voyage's "environment" (source "files" implied by
/// "files"), relative file names from `baseDirectory`, departing at
/// `departureTime` when given. Throws InputError as the voyage reader does,
/// naming "environment.<key>".
inline core::GriddedEnvironmentOptions forecastOptions(const nlohmann::json& environment,
                                                       const std::string& baseDirectory = "",
                                                       const std::optional<std::string>& departureTime = std::nullopt)
{
    nlohmann::json voyage = {{"departure", {{"lat", 30.0}, {"lon", -160.0}}},
                             {"arrival", {{"lat", 30.0}, {"lon", -150.0}}},
                             {"time_limit_h", 36.0},
                             {"environment", environment}};
    if (departureTime)
        voyage["departure_time"] = *departureTime;
    core::Voyage v = core::voyageFromJson(voyage, "test voyage");
    v.baseDirectory = baseDirectory;
    if (!v.environment.files())
        throw core::InputError("test voyage: environment: expected forecast files");
    return core::griddedOptions(*v.environment.files(), v);
}

} // namespace passage::test
