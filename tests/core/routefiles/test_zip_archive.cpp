// passage's own ZIP reader for RTZP packages (routefiles/ZipArchive.h): the
// forms of ZIP a package can take, damaged archives refused by place, and no
// file descriptor kept after a read, good or bad.
#include "RouteTestSupport.h"

#include "routefiles/RouteReader.h"
#include "routefiles/ZipArchive.h"
#include "util/Error.h"

#include <gtest/gtest.h>

#include <dirent.h>

#include <fstream>

using namespace passage::core;
using namespace passage::test;

namespace {

std::string readBytes(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

int openDescriptors()
{
    int n = 0;
    DIR* d = ::opendir("/proc/self/fd");
    while (::readdir(d))
        ++n;
    ::closedir(d);
    return n;
}

std::string errorOf(const std::string& path)
{
    try {
        readRoute(path);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError for " << path;
    return {};
}

const std::string kLoose = routeDataDir() + "/rtz/samples/Rtzp/Basic/DefaultWaypoint.rtz";

} // namespace

// Stored with an archive comment (Python's zipfile) and ZIP64 (by hand; both
// read by Python's zipfile and unzip -t, see tests/data/routefiles/rtzp):
// each gives the loose file's bytes, and its route.
TEST(ZipArchive, StoredDeflatedAndZip64EntriesGiveTheirBytes)
{
    const std::string want = readBytes(kLoose);
    for (const char* name : {"stored-with-comment.rtzp", "zip64.rtzp"}) {
        const std::string path = routeDataDir() + "/rtzp/" + name;
        const ZipArchive archive(path, name, "a package");
        ASSERT_EQ(archive.entries().size(), 1u) << name;
        const ZipEntry& e = archive.entries().front();
        EXPECT_EQ(e.name, "DefaultWaypoint.rtz") << name;
        EXPECT_EQ(e.method, std::string(name) == "zip64.rtzp" ? 8 : 0) << name;
        EXPECT_EQ(e.size, want.size()) << name;
        EXPECT_EQ(archive.read(e, 1u << 20, name), want) << name;
        expectSameRoute(readRoute(kLoose), readRoute(path), true, name);
    }
    // The sample with attachments lists them all; only the root .rtz is read.
    const ZipArchive withAttachments(routeDataDir() + "/rtz/samples/Rtzp/WithAttachments/rtzp_with_attachments.rtzp",
                                     "attachments", "a package");
    EXPECT_GT(withAttachments.entries().size(), 1u);
}

TEST(ZipArchive, ALimitAndDamageAreRefusedByPlace)
{
    const std::string stored = routeDataDir() + "/rtzp/stored-with-comment.rtzp";
    const ZipArchive archive(stored, "stored", "a package");
    try {
        (void)archive.read(archive.entries().front(), 1024, "stored entry");
        ADD_FAILURE() << "read past the limit";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "stored entry: decompresses to more than 1024 bytes; expected at most 1024 bytes");
    }
    ScratchDir dir;
    // The deflated data cut short: the end record is kept, the data is not.
    const std::string whole = readBytes(routeDataDir() + "/rtzp/zip64.rtzp");
    std::string cut = whole;
    for (std::size_t i = 100; i < 400; ++i)
        cut[i] = 0;  // inside the deflated data (local header 30 + 19 name + 20 extra bytes)
    const std::string damaged = dir.file("damaged.rtzp");
    std::ofstream(damaged, std::ios::binary) << cut;
    const std::string message = errorOf(damaged);
    EXPECT_NE(message.find(damaged), std::string::npos) << message;
    EXPECT_NE(message.find("entry 'DefaultWaypoint.rtz'"), std::string::npos) << message;
    EXPECT_TRUE(message.find("deflated data is damaged") != std::string::npos ||
                message.find("CRC-32") != std::string::npos || message.find("decompresses to") != std::string::npos)
        << message;
    // A file that ends before its directory says.
    const std::string shortFile = dir.file("short.rtzp");
    const std::string storedBytes = readBytes(stored);
    std::ofstream(shortFile, std::ios::binary) << storedBytes.substr(0, 60) + storedBytes.substr(storedBytes.rfind("PK\x05\x06"));
    EXPECT_NE(errorOf(shortFile).find("past the end of the file"), std::string::npos) << errorOf(shortFile);
    EXPECT_NE(errorOf(shortFile).find("expected an archive written whole"), std::string::npos);
}

// GDAL 3.6's /vsizip/, which read RTZP packages before, kept the archive
// open each time an entry's local header did not match its directory: these
// three files (fuzz_rtzp) each leaked a descriptor a read, and after about
// 100 000 the fuzzer had none left. Read 300 times, they keep none now.
TEST(ZipArchive, DamagedPackagesLeaveNoDescriptorOpen)
{
    const std::string fuzz = std::string(PASSAGE_SOURCE_DIR) + "/tests/data/fuzz/rtzp/";
    for (const char* name : {"entry-data-past-the-end-leaked-a-descriptor.rtzp",
                             "directory-damaged-leaked-a-descriptor.rtzp",
                             "local-header-mismatch-leaked-a-descriptor.rtzp"}) {
        const int before = openDescriptors();
        std::string message;
        for (int i = 0; i < 300; ++i)
            message = errorOf(fuzz + name);
        EXPECT_EQ(openDescriptors(), before) << name;
        EXPECT_NE(message.find(name), std::string::npos) << message;
        EXPECT_NE(message.find("expected"), std::string::npos) << message;
    }
    const int before = openDescriptors();
    for (int i = 0; i < 300; ++i)
        (void)readRoute(routeDataDir() + "/rtzp/zip64.rtzp");
    EXPECT_EQ(openDescriptors(), before);
}
