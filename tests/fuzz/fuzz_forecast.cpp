// libFuzzer harness: a forecast file opened through GDAL (GRIB1, GRIB2, NetCDF).
#include "FuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    passage::fuzz::forecast(data, size);
    return 0;
}
