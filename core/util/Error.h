#pragma once

#include <stdexcept>
#include <string>

namespace passage::core {

/// A bad input: names what was wrong, where, and what was expected.
/// The CLI maps it to exit status 2.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// No route meets the constraints. The CLI maps it to exit status 3.
class InfeasibleError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace passage::core
