#include "util/AtomicFile.h"

#include "util/Error.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>

namespace passage::core {
namespace {

std::string temporaryNameFor(const std::string& path)
{
    static thread_local std::mt19937_64 rng{std::random_device{}()};
    std::filesystem::path p(path);
    std::string name = "." + p.filename().string() + ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(rng() % 1000000007ULL);
    return (p.parent_path() / name).string();
}

} // namespace

void writeFileAtomicallyWith(const std::string& path, const std::function<void(const std::string&)>& write)
{
    if (path.empty())
        throw InputError("output file: empty path");
    std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent))
        throw InputError("output file '" + path + "': directory '" + parent.string() + "' does not exist");
    const std::string tmp = temporaryNameFor(path);
    try {
        write(tmp);
    } catch (...) {
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        throw;
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        throw InputError("output file '" + path + "': cannot rename the temporary file into place: " + why);
    }
}

void writeFileAtomically(const std::string& path, const std::string& contents)
{
    writeFileAtomicallyWith(path, [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out)
            throw InputError("output file '" + path + "': cannot create '" + tmp + "': " + std::strerror(errno));
        out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
        out.flush();
        if (!out)
            throw InputError("output file '" + path + "': write failed: " + std::strerror(errno));
    });
}

} // namespace passage::core
