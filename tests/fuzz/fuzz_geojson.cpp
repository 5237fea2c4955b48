// libFuzzer harness: a GeoJSON route.
#include "FuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    passage::fuzz::geoJson(data, size);
    return 0;
}
