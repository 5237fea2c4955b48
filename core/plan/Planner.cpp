#include "plan/Planner.h"

#include <stdexcept>

namespace passage::core {

const StrategyResult* Plan::find(Strategy strategy) const
{
    for (const auto& r : results)
        if (r.importedName.empty() && r.strategy == strategy)
            return &r;
    return nullptr;
}

const StrategyResult* Plan::find(const std::string& name) const
{
    for (const auto& r : results)
        if (r.name() == name)
            return &r;
    return nullptr;
}

Planner::Planner(Voyage voyage) : passage_(PreparedPassage::prepare(voyage)) {}

Planner::Planner(Voyage voyage, EnvironmentPtr environment)
    : passage_(PreparedPassage::prepare(voyage, std::move(environment)))
{
}

Planner::Planner(PreparedPassagePtr passage) : passage_(std::move(passage))
{
    if (!passage_)
        throw std::invalid_argument("Planner: no prepared passage");
}

} // namespace passage::core
