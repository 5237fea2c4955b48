#pragma once

#include <QString>

namespace passage::ui {

/// Registers the bundled DejaVu Sans (resources/fonts) and makes it the
/// application font, so the window and the screenshot tests look the same
/// on every machine. Returns false when the font could not be loaded.
bool installBundledFonts(QString* error = nullptr);

} // namespace passage::ui
