#pragma once
// A reader of ZIP archives for RTZP packages (IEC 61174 Ed. 4: a ZIP holding
// one .rtz and its attachments), written from PKWARE's APPNOTE 6.3.10.
// GDAL's /vsizip/ read them before; GDAL 3.6's leaks the archive's file
// descriptor each time an entry's local header does not match its directory
// (found by fuzz_rtzp: after about 100 000 such files the process had no
// descriptors left), so a long-lived process (the window, a batch, Python)
// cannot hand it files from other people. This reader keeps the file only
// while it reads, checks every offset against the file's size, and inflates
// with zlib to a stated limit.
#include <cstdint>
#include <string>
#include <vector>

namespace passage::core {

/// One file of a ZIP archive, as its central directory gives it.
struct ZipEntry {
    std::string name;                  ///< the path inside the archive, '/' between folders
    std::uint16_t method = 0;          ///< 0 stored, 8 deflated
    std::uint16_t flags = 0;           ///< general purpose bits; bit 0: encrypted
    std::uint32_t crc32 = 0;
    std::uint64_t compressedSize = 0;
    std::uint64_t size = 0;            ///< uncompressed, as the directory states it
    std::uint64_t localHeaderOffset = 0;
};

/// An open ZIP archive: its directory is read by the constructor.
class ZipArchive {
public:
    /// Reads the end record and the central directory of `path` (ZIP64
    /// too). Throws InputError naming `where` when the file is not a ZIP
    /// archive ("is not a ZIP archive, expected ...": `expected` says what)
    /// or its directory is damaged.
    ZipArchive(const std::string& path, const std::string& where, const std::string& expected);

    const std::vector<ZipEntry>& entries() const { return entries_; }
    std::uint64_t fileSize() const { return fileSize_; }

    /// The contents of `entry`, inflated to at most `maxBytes` bytes and
    /// checked against the directory's size and CRC-32. Throws InputError
    /// naming `where` for an encrypted entry, a method other than stored or
    /// deflated, damaged data, or more than `maxBytes` bytes ("decompresses
    /// to more than").
    std::string read(const ZipEntry& entry, std::uint64_t maxBytes, const std::string& where) const;

private:
    std::string path_;
    std::string where_;
    std::uint64_t fileSize_ = 0;
    std::vector<ZipEntry> entries_;
};

} // namespace passage::core
