// libFuzzer harness: an RTZ route (1.0, 1.1, 1.2).
#include "FuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    passage::fuzz::rtz(data, size);
    return 0;
}
