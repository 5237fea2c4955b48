#pragma once
// The message of the InputError a piece of code throws, for tests of what
// bad input is told; empty when it throws none.
#include "util/Error.h"

#include <functional>
#include <string>

namespace passage::test {

inline std::string inputErrorOf(const std::function<void()>& f)
{
    try {
        f();
    } catch (const core::InputError& e) {
        return e.what();
    }
    return "";
}

} // namespace passage::test
