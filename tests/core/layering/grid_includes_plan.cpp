// Layering probe, compiled only by the test layering_upward_include_fails:
// grid/ sits below plan/, so this include must not be found.
#include "plan/Plan.h"
