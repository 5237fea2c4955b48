// libFuzzer harness: an RTZP package (ZIP, through routefiles/ZipArchive).
#include "FuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    passage::fuzz::rtzp(data, size);
    return 0;
}
