// Every .gltf and .glb of the glTF2 folder of Debian's assimp-testmodels (conformance samples and
// deliberately broken files of another importer) rendered as a bare scene through the command
// line. Each must render an image with pixels of a surface (not only the background), or be
// refused with exit 1 and one error line "celray: <file>: <what is wrong>" after any warnings. A
// signal, a crash report or any other exit fails. The outcome of every file is printed, grouped.
#include <algorithm>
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

std::vector<std::string> gltfFiles(const std::string& root) {
    std::vector<std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        const std::string ext = entry.path().extension().string();
        if (entry.is_regular_file() && (ext == ".gltf" || ext == ".glb")) files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

// Numbers, quoted names and file paths blanked so that refusals for the same cause group together.
std::string reasonClass(const std::string& reason) {
    std::string r = std::regex_replace(reason, std::regex("\"[^\"]*\""), "\"…\"");
    r = std::regex_replace(r, std::regex("'[^']*'"), "'…'");
    r = std::regex_replace(r, std::regex("[0-9]+"), "N");
    return r.substr(0, 90);
}

}  // namespace

TEST(CorpusGltf, EveryGltfRendersOrIsRefusedWithOneLine) {
    const std::string root = std::string(CELRAY_ASSIMP_MODELS) + "/glTF2";
    ASSERT_TRUE(fs::is_directory(root)) << root << " is missing: install Debian's assimp-testmodels (setup.sh does)";
    const std::vector<std::string> files = gltfFiles(root);
    ASSERT_GE(files.size(), 40u) << "fewer glTF files than the package holds";

    TempDir dir;
    const std::string output = dir.file("gltf.png");
    std::vector<std::string> rendered;
    std::map<std::string, std::vector<std::string>> refused;  // reason class -> "file: reason"
    for (const std::string& file : files) {
        SCOPED_TRACE(file);
        fs::remove(output);
        const Outcome r = runShell("exec \"$CELRAY\" render '" + file + "' --size 64x48 -o " + output, 60);
        EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << ":\n" << r.output;
        for (const char* crash : {"Assertion", "terminate called", "Sanitizer", "Segmentation", "Aborted", "stack trace"})
            EXPECT_EQ(r.output.find(crash), std::string::npos) << r.output;
        std::vector<std::string> errors;
        for (const std::string& line : r.lines())
            if (line.rfind("celray: warning: ", 0) != 0) errors.push_back(line);
        const std::string name = fs::relative(file, root).string();
        if (r.exitCode == 0) {
            EXPECT_TRUE(errors.empty()) << r.output;
            const Image8 image = readImage8(output);
            ASSERT_EQ(image.width, 64);
            ASSERT_EQ(image.height, 48);
            // The corner pixel is background in a framed view; some pixel must differ from it.
            std::size_t surface = 0;
            for (std::size_t i = 0; i < image.pixels.size(); ++i) surface += image.pixels[i] != image.pixels[i % std::size_t(image.channels)];
            EXPECT_GT(surface, 0u) << "a render without a surface pixel";
            rendered.push_back(name);
        } else {
            EXPECT_EQ(r.exitCode, 1) << r.output;
            ASSERT_EQ(errors.size(), 1u) << "one error line:\n" << r.output;
            EXPECT_EQ(r.lines().back(), errors[0]) << "the error comes last:\n" << r.output;
            const std::string prefix = "celray: " + file + ": ";
            ASSERT_EQ(errors[0].rfind(prefix, 0), 0u) << errors[0];
            EXPECT_FALSE(fs::exists(output)) << "a refused file must not produce an image";
            refused[reasonClass(errors[0].substr(prefix.size()))].push_back(name + ": " + errors[0].substr(prefix.size()));
        }
    }
    std::size_t refusedCount = 0;
    for (const auto& [reason, list] : refused) refusedCount += list.size();
    std::cout << "assimp-testmodels glTF2: " << files.size() << " files, " << rendered.size() << " rendered, " << refusedCount << " refused\n";
    std::cout << "  rendered (" << rendered.size() << "):\n";
    for (const std::string& name : rendered) std::cout << "      " << name << "\n";
    for (const auto& [reason, list] : refused) {
        std::cout << "  refused (" << list.size() << "): " << reason << "\n";
        for (const std::string& entry : list) std::cout << "      " << entry << "\n";
    }
    // The well-formed samples (boxes, cameras, the engine, primitive modes with triangles) must keep rendering.
    EXPECT_GE(rendered.size(), 20u);
}
