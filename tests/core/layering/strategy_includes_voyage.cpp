// Layering probe, compiled only by the test layering_upward_include_fails:
// strategy/ sits below voyage/, so this include must not be found.
#include "voyage/Voyage.h"
