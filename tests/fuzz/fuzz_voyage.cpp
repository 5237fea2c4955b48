// libFuzzer harness: a voyage file with one --set (first line KEY=VALUE, then the file).
#include "FuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    passage::fuzz::voyageWithSetting(data, size);
    return 0;
}
