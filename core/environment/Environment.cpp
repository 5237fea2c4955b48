#include "environment/Environment.h"

#include "util/Error.h"

namespace passage::core {

Coverage Environment::coverage(const std::vector<LatLon>&, double, double) const { return {}; }

std::vector<std::string> Environment::requireCoverage(const std::vector<LatLon>& corridor, double fromTime_s,
                                                      double toTime_s) const
{
    Coverage c = coverage(corridor, fromTime_s, toTime_s);
    if (!c.ok)
        throw InputError(c.reason);
    return std::move(c.notes);
}

EnvironmentPtr Environment::atDeparture(UtcSeconds) const { return shared_from_this(); }

} // namespace passage::core
