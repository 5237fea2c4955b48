#pragma once

#include <functional>
#include <string>

namespace passage::core {

/// Writes a file whole or not at all: `write` fills a temporary file beside
/// `path`, which is renamed over `path` only when `write` returns without
/// throwing and the data reached the disk. Throws InputError naming the path
/// on failure; the temporary file is removed.
void writeFileAtomically(const std::string& path, const std::string& contents);

/// For writers that need a file name (GDAL drivers): `write(tmpPath)` must
/// create tmpPath; it is renamed to `path` on success, removed otherwise.
void writeFileAtomicallyWith(const std::string& path, const std::function<void(const std::string& tmpPath)>& write);

} // namespace passage::core
