#include "cli/Commands.h"

#include "util/Error.h"

namespace passage::cli {

int runSweep(std::vector<std::string>)
{
    throw core::InputError("sweep: not available in this build yet");
}

} // namespace passage::cli
