#pragma once

// A plan's pieces: Leg, LimitReport and StrategyResult live with the
// strategies that produce them (strategy/StrategyResult.h); the Plan that
// gathers them is in plan/Planner.h.
#include "strategy/StrategyResult.h"
