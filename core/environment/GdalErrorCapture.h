#pragma once

#include <cpl_error.h>

#include <string>

namespace passage::core {

/// While alive, collects GDAL's error and warning messages on this thread
/// instead of printing them, so that a failure can be reported as an
/// InputError that says what GDAL said (CPLErrorHandlerPusher, as GDAL's own
/// apps do).
class GdalErrorCapture {
public:
    GdalErrorCapture() : pusher_(&GdalErrorCapture::handler, this) { CPLErrorReset(); }
    GdalErrorCapture(const GdalErrorCapture&) = delete;
    GdalErrorCapture& operator=(const GdalErrorCapture&) = delete;

    /// Everything GDAL reported, "; "-separated.
    const std::string& messages() const { return messages_; }

private:
    static void CPL_STDCALL handler(CPLErr level, CPLErrorNum, const char* message)
    {
        if (level == CE_Debug || !message)
            return;
        auto* self = static_cast<GdalErrorCapture*>(CPLGetErrorHandlerUserData());
        if (!self)
            return;
        if (!self->messages_.empty())
            self->messages_ += "; ";
        self->messages_ += message;
    }

    std::string messages_;
    CPLErrorHandlerPusher pusher_;
};

} // namespace passage::core
