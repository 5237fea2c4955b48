// House style: dependencies point one way (app → ui → core); core has no Qt.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

TEST(Layering, CoreIncludesNoQtHeader)
{
    const std::regex qtInclude(R"(^\s*#\s*include\s*[<"]Q[A-Za-z]|^\s*#\s*include\s*[<"]Qt)");
    int files = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(PASSAGE_SOURCE_DIR) + "/core")) {
        if (!entry.is_regular_file())
            continue;
        const auto ext = entry.path().extension().string();
        if (ext != ".h" && ext != ".cpp")
            continue;
        ++files;
        std::ifstream in(entry.path());
        std::string line;
        int n = 0;
        while (std::getline(in, line)) {
            ++n;
            EXPECT_FALSE(std::regex_search(line, qtInclude)) << entry.path() << ":" << n << ": " << line;
        }
    }
    EXPECT_GT(files, 20);
}
