#pragma once
// Runs a long C++ call without the GIL, and stops it on KeyboardInterrupt.
#include "plan/Plan.h"

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <future>

namespace passage::python {

/// Runs work(keepGoing) on a thread of its own with the GIL released; this
/// thread waits, taking the GIL back every 50 ms to call PyErr_CheckSignals.
/// On a signal whose handler raises (Ctrl-C: KeyboardInterrupt), keepGoing
/// (the ProgressCallback handed to the work) returns false from then on, the
/// work stops at its next progress report, and the Python exception is
/// raised here. The signals are checked here rather than in the callback
/// because the solves report progress from threads of their own, where
/// Python does not run signal handlers; and only the main thread sees them
/// at all, so elsewhere (a Dask worker's thread) this only releases the GIL.
template <class Work>
auto runInterruptibly(Work&& work) -> decltype(work(core::ProgressCallback{}))
{
    std::atomic<bool> interrupted{false};
    const core::ProgressCallback keepGoing = [&interrupted](double, const std::string&) { return !interrupted.load(); };
    auto running = std::async(std::launch::async, [&] { return work(keepGoing); });
    {
        pybind11::gil_scoped_release released;
        while (running.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready) {
            pybind11::gil_scoped_acquire held;
            if (PyErr_CheckSignals() != 0) {
                interrupted.store(true);
                break;
            }
        }
        running.wait();
    }
    if (interrupted.load()) {
        try {
            (void)running.get();
        } catch (...) {
            // The interrupt is the answer; what the stopped work threw is not.
        }
        throw pybind11::error_already_set();
    }
    return running.get();
}

} // namespace passage::python
