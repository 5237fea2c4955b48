#include "cli/Commands.h"

#include "util/Error.h"

namespace passage::cli {

int runEvaluate(std::vector<std::string>)
{
    throw core::InputError("evaluate: not available in this build yet");
}

} // namespace passage::cli
