#include "routefiles/ZipArchive.h"

#include "util/Error.h"

#include <zlib.h>

#include <algorithm>
#include <fstream>
#include <limits>

namespace passage::core {
namespace {

constexpr std::uint32_t kEndSignature = 0x06054b50;        // APPNOTE 4.3.16
constexpr std::uint32_t kZip64LocatorSignature = 0x07064b50; // 4.3.15
constexpr std::uint32_t kZip64EndSignature = 0x06064b50;   // 4.3.14
constexpr std::uint32_t kCentralSignature = 0x02014b50;    // 4.3.12
constexpr std::uint32_t kLocalSignature = 0x04034b50;      // 4.3.7
constexpr std::size_t kEndSize = 22;
constexpr std::size_t kCentralSize = 46;
constexpr std::size_t kLocalSize = 30;
constexpr std::size_t kMaxComment = 65535;
/// More entries than any RTZP holds; a directory claiming more is refused
/// before it is read.
constexpr std::uint64_t kMaxEntries = 100000;

std::uint64_t little(const std::string& bytes, std::size_t at, int width)
{
    std::uint64_t v = 0;
    for (int i = width - 1; i >= 0; --i)
        v = (v << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)]);
    return v;
}

std::uint16_t u16(const std::string& b, std::size_t at) { return static_cast<std::uint16_t>(little(b, at, 2)); }
std::uint32_t u32(const std::string& b, std::size_t at) { return static_cast<std::uint32_t>(little(b, at, 4)); }
std::uint64_t u64(const std::string& b, std::size_t at) { return little(b, at, 8); }

/// `n` bytes of `in` from `offset`, all inside the file of `fileSize` bytes.
std::string readRange(std::ifstream& in, std::uint64_t fileSize, std::uint64_t offset, std::uint64_t n,
                      const std::string& where, const char* what)
{
    if (offset > fileSize || n > fileSize - offset)
        throw InputError(where + ": the ZIP " + what + " lies past the end of the file (byte " +
                         std::to_string(offset) + " + " + std::to_string(n) + " of " + std::to_string(fileSize) +
                         "); expected an archive written whole");
    std::string bytes(static_cast<std::size_t>(n), '\0');
    in.clear();
    in.seekg(static_cast<std::streamoff>(offset));
    if (n > 0 && !in.read(bytes.data(), static_cast<std::streamsize>(n)))
        throw InputError(where + ": cannot read the ZIP " + what + " at byte " + std::to_string(offset));
    return bytes;
}

std::string limitText(std::uint64_t bytes)
{
    return bytes >= 1024 * 1024 && bytes % (1024 * 1024) == 0 ? std::to_string(bytes / (1024 * 1024)) + " MiB"
                                                              : std::to_string(bytes) + " bytes";
}

[[noreturn]] void damaged(const std::string& where, const std::string& what)
{
    throw InputError(where + ": the ZIP directory is damaged (" + what + "); expected an archive written whole");
}

/// The ZIP64 extended information of a central header (APPNOTE 4.5.3): each
/// field that the fixed header gives as all ones is here, in this order.
void applyZip64Extra(const std::string& extra, ZipEntry& e, bool sizeMax, bool compressedMax, bool offsetMax,
                     const std::string& where)
{
    std::size_t at = 0;
    while (at + 4 <= extra.size()) {
        const std::uint16_t id = u16(extra, at);
        const std::uint16_t length = u16(extra, at + 2);
        if (at + 4 + length > extra.size())
            damaged(where, "an extra field of entry '" + e.name + "' runs past its header");
        if (id == 0x0001) {
            std::size_t p = at + 4;
            const std::size_t end = p + length;
            auto take = [&](std::uint64_t& field) {
                if (p + 8 > end)
                    damaged(where, "the ZIP64 field of entry '" + e.name + "' is too short");
                field = u64(extra, p);
                p += 8;
            };
            if (sizeMax)
                take(e.size);
            if (compressedMax)
                take(e.compressedSize);
            if (offsetMax)
                take(e.localHeaderOffset);
            return;
        }
        at += 4 + length;
    }
    if (sizeMax || compressedMax || offsetMax)
        damaged(where, "entry '" + e.name + "' has 32-bit fields set to ZIP64 but no ZIP64 field");
}

} // namespace

ZipArchive::ZipArchive(const std::string& path, const std::string& where, const std::string& expected)
    : path_(path), where_(where)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(where + ": cannot be opened for reading");
    in.seekg(0, std::ios::end);
    const std::streamoff end = in.tellg();
    if (end < 0)
        throw InputError(where + ": cannot be read");
    fileSize_ = static_cast<std::uint64_t>(end);
    const auto notZip = [&] { return InputError(where + ": is not a ZIP archive, expected " + expected); };
    if (fileSize_ < kEndSize)
        throw notZip();

    // The end record is the last 22 bytes, or earlier by a comment of at
    // most 64 KiB: the last signature whose comment reaches the file's end.
    const std::uint64_t tailSize = std::min<std::uint64_t>(fileSize_, kEndSize + kMaxComment);
    const std::string tail = readRange(in, fileSize_, fileSize_ - tailSize, tailSize, where, "end record");
    std::size_t endAt = std::string::npos;
    for (std::size_t i = tail.size() - kEndSize + 1; i-- > 0;)
        if (u32(tail, i) == kEndSignature && i + kEndSize + u16(tail, i + 20) == tail.size()) {
            endAt = i;
            break;
        }
    if (endAt == std::string::npos)
        throw notZip();
    const std::uint64_t endOffset = fileSize_ - tailSize + endAt;
    std::uint64_t count = u16(tail, endAt + 10);
    std::uint64_t directorySize = u32(tail, endAt + 12);
    std::uint64_t directoryOffset = u32(tail, endAt + 16);
    if (u16(tail, endAt + 4) != 0 || u16(tail, endAt + 6) != 0)
        throw InputError(where + ": is a ZIP archive split over several files; expected " + expected + " in one file");
    if (count == 0xFFFF || directorySize == 0xFFFFFFFF || directoryOffset == 0xFFFFFFFF) {
        if (endOffset < 20)
            damaged(where, "a ZIP64 archive without its ZIP64 locator");
        const std::string locator = readRange(in, fileSize_, endOffset - 20, 20, where, "ZIP64 locator");
        if (u32(locator, 0) != kZip64LocatorSignature)
            damaged(where, "a ZIP64 archive without its ZIP64 locator");
        const std::string record = readRange(in, fileSize_, u64(locator, 8), 56, where, "ZIP64 end record");
        if (u32(record, 0) != kZip64EndSignature)
            damaged(where, "the ZIP64 end record's signature is wrong");
        count = u64(record, 32);
        directorySize = u64(record, 40);
        directoryOffset = u64(record, 48);
    }
    if (count > kMaxEntries)
        damaged(where, std::to_string(count) + " entries; at most " + std::to_string(kMaxEntries) + " are read");
    if (directorySize < count * kCentralSize)
        damaged(where, std::to_string(count) + " entries in a directory of " + std::to_string(directorySize) + " bytes");
    const std::string directory = readRange(in, fileSize_, directoryOffset, directorySize, where, "central directory");

    std::size_t at = 0;
    for (std::uint64_t i = 0; i < count; ++i) {
        if (at + kCentralSize > directory.size() || u32(directory, at) != kCentralSignature)
            damaged(where, "entry " + std::to_string(i) + " of " + std::to_string(count) + " has no central header");
        const std::size_t nameLength = u16(directory, at + 28);
        const std::size_t extraLength = u16(directory, at + 30);
        const std::size_t commentLength = u16(directory, at + 32);
        if (at + kCentralSize + nameLength + extraLength + commentLength > directory.size())
            damaged(where, "entry " + std::to_string(i) + " runs past the directory's end");
        ZipEntry e;
        e.flags = u16(directory, at + 8);
        e.method = u16(directory, at + 10);
        e.crc32 = u32(directory, at + 16);
        e.compressedSize = u32(directory, at + 20);
        e.size = u32(directory, at + 24);
        e.localHeaderOffset = u32(directory, at + 42);
        e.name = directory.substr(at + kCentralSize, nameLength);
        applyZip64Extra(directory.substr(at + kCentralSize + nameLength, extraLength), e, e.size == 0xFFFFFFFF,
                        e.compressedSize == 0xFFFFFFFF, e.localHeaderOffset == 0xFFFFFFFF, where);
        entries_.push_back(std::move(e));
        at += kCentralSize + nameLength + extraLength + commentLength;
    }
}

std::string ZipArchive::read(const ZipEntry& entry, std::uint64_t maxBytes, const std::string& where) const
{
    if (entry.flags & 0x1)
        throw InputError(where + ": is encrypted; expected an entry stored or deflated without a password");
    if (entry.method != 0 && entry.method != 8)
        throw InputError(where + ": is compressed with ZIP method " + std::to_string(entry.method) +
                         "; expected 0 (stored) or 8 (deflated)");
    std::ifstream in(path_, std::ios::binary);
    if (!in)
        throw InputError(where_ + ": cannot be opened for reading");
    const std::string local = readRange(in, fileSize_, entry.localHeaderOffset, kLocalSize, where, "local header");
    if (u32(local, 0) != kLocalSignature)
        throw InputError(where + ": its local header at byte " + std::to_string(entry.localHeaderOffset) +
                         " has a wrong signature; expected an archive written whole");
    const std::uint64_t dataOffset = entry.localHeaderOffset + kLocalSize + u16(local, 26) + u16(local, 28);
    const std::string packed = readRange(in, fileSize_, dataOffset, entry.compressedSize, where, "entry data");

    std::string out;
    if (entry.method == 0) {
        if (packed.size() > maxBytes)
            throw InputError(where + ": decompresses to more than " + limitText(maxBytes) + "; expected at most " +
                             limitText(maxBytes));
        out = packed;
    } else {
        z_stream z{};
        if (inflateInit2(&z, -MAX_WBITS) != Z_OK) // raw deflate, as ZIP stores it
            throw InputError(where + ": zlib could not start inflating");
        z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(packed.data()));
        z.avail_in = static_cast<uInt>(std::min<std::uint64_t>(packed.size(), std::numeric_limits<uInt>::max()));
        char buffer[65536];
        int status = Z_OK;
        while (status == Z_OK) {
            z.next_out = reinterpret_cast<Bytef*>(buffer);
            z.avail_out = sizeof buffer;
            status = inflate(&z, Z_NO_FLUSH);
            out.append(buffer, sizeof buffer - z.avail_out);
            if (out.size() > maxBytes) {
                inflateEnd(&z);
                throw InputError(where + ": decompresses to more than " + limitText(maxBytes) + "; expected at most " +
                             limitText(maxBytes));
            }
            if (status == Z_BUF_ERROR && z.avail_in == 0)
                break; // the data ended before the deflate stream did
        }
        inflateEnd(&z);
        if (status != Z_STREAM_END)
            throw InputError(where + ": its deflated data is damaged (zlib: " +
                             std::string(status == Z_DATA_ERROR ? "invalid data" : "data cut short") +
                             "); expected an archive written whole");
    }
    if (out.size() != entry.size)
        throw InputError(where + ": decompresses to " + std::to_string(out.size()) + " bytes where the directory says " +
                         std::to_string(entry.size) + "; expected an archive written whole");
    const auto crc = static_cast<std::uint32_t>(
        crc32(0L, reinterpret_cast<const Bytef*>(out.data()), static_cast<uInt>(out.size())));
    if (crc != entry.crc32)
        throw InputError(where + ": its CRC-32 does not match the directory's; expected an archive written whole");
    return out;
}

} // namespace passage::core
