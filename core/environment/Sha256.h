#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace passage::core {

/// SHA-256 (FIPS 180-4), incremental: update() with any number of byte
/// chunks, then hexDigest() once. Used to record exactly which forecast file a
/// plan was computed from.
class Sha256 {
public:
    Sha256();
    void update(const void* data, std::size_t size);
    void update(std::string_view bytes) { update(bytes.data(), bytes.size()); }
    /// Lower-case hex of the 32-byte digest; finishes the hash.
    std::string hexDigest();

    /// Hex digest of a whole file; throws InputError naming the file when it
    /// cannot be read.
    static std::string ofFile(const std::string& path);
    static std::string ofBytes(std::string_view bytes);

private:
    void compressBlock(const std::uint8_t* block);

    std::array<std::uint32_t, 8> state_;
    std::array<std::uint8_t, 64> buffer_{};
    std::size_t bufferSize_ = 0;
    std::uint64_t totalBytes_ = 0;
    bool finished_ = false;
};

} // namespace passage::core
