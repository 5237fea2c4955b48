// libFuzzer harness: a CSV route.
#include "FuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    passage::fuzz::csv(data, size);
    return 0;
}
