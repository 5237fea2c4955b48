// passage-forecast-probe FILE: reads a NetCDF/HDF forecast file once, in a
// process of its own, for ForecastFile::open (core/environment/ForecastProbe.h):
// a file that crashes libhdf5 kills this process, not the planner.
// Exit status: 0 read, 2 bad input, 3 another error, 64 usage; a crash is
// death by a signal. Installed in <libexecdir>/passage, not on PATH.
#include "environment/ForecastProbe.h"

#include <cstdio>

// Under AddressSanitizer (the asan and fuzz presets) a SIGSEGV in the
// uninstrumented libhdf5 should end the probe by that signal, as in a release
// build, rather than by ASan's report and exit 1: the parent says which.
extern "C" __attribute__((used, visibility("default"))) const char* __asan_default_options()
{
    return "handle_segv=0:handle_sigbus=0:handle_abort=0:handle_sigfpe=0:handle_sigill=0:detect_leaks=0";
}

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: passage-forecast-probe FILE (run by passage, not by hand)\n");
        return 64;
    }
    return passage::core::probeForecastInThisProcess(argv[1]);
}
