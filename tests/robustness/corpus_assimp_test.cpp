// Real-world files: every OBJ, PLY, OFF and STL in Debian's assimp-testmodels (test models of
// another importer, including deliberately broken ones) through the celray command line. Each must
// render, or be refused with exit 1 and one error line "celray: <file>: <what is wrong>" (warning
// lines may come before it). A signal, any other exit code, a crash report or more than a few
// seconds fails. The refused files and their reasons are printed, grouped by reason.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <map>
#include <regex>

#include <gtest/gtest.h>

#include "tests/support/process.hpp"
#include "tests/support/test_support.hpp"
#include <celray/image_file.hpp>

using namespace celray;
using namespace celray::testing;

namespace fs = std::filesystem;

namespace {

constexpr double kSecondsPerFile = 10.0;  // "a few seconds", with room for a loaded machine and sanitizers

std::vector<std::string> corpusFiles(const std::string& root) {
    std::vector<std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        if (!entry.is_regular_file()) continue;
        std::string ext = entry.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (ext == ".obj" || ext == ".ply" || ext == ".off" || ext == ".stl") files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

// The reason with its numbers and quoted values blanked, so that files refused for the same cause
// group together.
std::string reasonClass(const std::string& reason) {
    std::string r = std::regex_replace(reason, std::regex("'[^']*'"), "'…'");
    r = std::regex_replace(r, std::regex("[0-9]+"), "N");
    return r;
}

}  // namespace

TEST(CorpusAssimp, EveryMeshRendersOrIsRefusedWithOneLine) {
    const std::string root = CELRAY_ASSIMP_MODELS;
    ASSERT_TRUE(fs::is_directory(root)) << root << " is missing: install Debian's assimp-testmodels (setup.sh does)";
    const std::vector<std::string> files = corpusFiles(root);
    ASSERT_GE(files.size(), 40u) << "fewer corpus files than the package holds";

    TempDir dir;
    const std::string output = dir.file("corpus.png");
    std::map<std::string, std::vector<std::string>> refused;  // reason class -> "file: reason"
    int rendered = 0;
    for (const std::string& file : files) {
        SCOPED_TRACE(file);
        fs::remove(output);
        const Outcome r = celray::testing::runShell("exec \"$CELRAY\" render '" + file + "' --size 64x48 -o " + output, 60);
        EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << ":\n" << r.output;
        EXPECT_LT(r.seconds, kSecondsPerFile) << "took " << r.seconds << " s";
        for (const char* crash : {"Assertion", "terminate called", "Sanitizer", "Segmentation", "Aborted", "stack trace"})
            EXPECT_EQ(r.output.find(crash), std::string::npos) << r.output;
        std::vector<std::string> errors;
        for (const std::string& line : r.lines())
            if (line.rfind("celray: warning: ", 0) != 0) errors.push_back(line);
        if (r.exitCode == 0) {
            ++rendered;
            EXPECT_TRUE(errors.empty()) << r.output;
            const Image8 image = readImage8(output);
            EXPECT_EQ(image.width, 64);
            EXPECT_EQ(image.height, 48);
        } else {
            EXPECT_EQ(r.exitCode, 1) << r.output;
            ASSERT_EQ(errors.size(), 1u) << "one error line:\n" << r.output;
            EXPECT_EQ(r.lines().back(), errors[0]) << "the error comes last:\n" << r.output;
            const std::string prefix = "celray: " + file + ": ";
            ASSERT_EQ(errors[0].rfind(prefix, 0), 0u) << errors[0];
            const std::string reason = errors[0].substr(prefix.size());
            EXPECT_FALSE(reason.empty());
            EXPECT_FALSE(fs::exists(output)) << "a refused file must not produce an image";
            refused[reasonClass(reason)].push_back(fs::relative(file, root).string() + ": " + reason);
        }
    }
    std::size_t refusedCount = 0;
    for (const auto& [reason, list] : refused) refusedCount += list.size();
    std::cout << "assimp-testmodels: " << files.size() << " files, " << rendered << " rendered, " << refusedCount << " refused\n";
    for (const auto& [reason, list] : refused) {
        std::cout << "  refused (" << list.size() << "): " << reason << "\n";
        for (const std::string& entry : list) std::cout << "      " << entry << "\n";
    }
    // The package's well-formed models must keep rendering; a loader change that refuses them fails here.
    EXPECT_GE(rendered, 30);
}
