// libFuzzer harness: a KML route.
#include "FuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    passage::fuzz::kml(data, size);
    return 0;
}
