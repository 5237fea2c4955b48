// libFuzzer harness: a GPX route.
#include "FuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    passage::fuzz::gpx(data, size);
    return 0;
}
