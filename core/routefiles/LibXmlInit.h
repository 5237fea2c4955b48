#pragma once

#include <libxml/parser.h>

namespace passage::core {

/// libxml2 must be initialised once before threads use it (its own lazy
/// initialisation races); a function-local static makes that happen once.
inline void ensureLibXmlInitialised()
{
    static const bool initialised = [] {
        xmlInitParser();
        return true;
    }();
    (void)initialised;
}

} // namespace passage::core
