// Identical input gives identical bytes in every image format, run after run: TIFF and EXR record
// a date and time, which is the epoch, or SOURCE_DATE_EPOCH when set, never the wall clock.
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "tests/support/process.hpp"
#include "tests/support/test_support.hpp"

using namespace celray::testing;

namespace {

std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string render(const std::string& output, const std::string& environment = "") {
    const Outcome r = runShell(environment + "exec \"$CELRAY\" render " + sourceDir() + "/scenes/default.json --size 96x64 -o " + output);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return readBytes(output);
}

const char* const kFormats[] = {"png", "exr", "tif", "jpg"};

}  // namespace

TEST(ReproducibleOutput, TwoRendersAreByteIdenticalInEveryFormat) {
    TempDir dir;
    std::vector<std::string> first;
    for (const char* format : kFormats) first.push_back(render(dir.file(std::string("a.") + format)));
    // The file formats that record a time do so to the second: the second run is in another one.
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    for (std::size_t i = 0; i < std::size(kFormats); ++i) {
        const std::string second = render(dir.file(std::string("b.") + kFormats[i]));
        ASSERT_FALSE(second.empty()) << kFormats[i];
        EXPECT_TRUE(second == first[i]) << kFormats[i] << " differs from run to run";
    }
}

TEST(ReproducibleOutput, TiffAndExrRecordSourceDateEpoch) {
    TempDir dir;
    for (const char* format : {"tif", "exr"}) {
        // 1700000000 s after the epoch is 2023-11-14 22:13:20 UTC.
        const std::string stamped = render(dir.file(std::string("s.") + format), "SOURCE_DATE_EPOCH=1700000000 ");
        EXPECT_NE(stamped.find("2023:11:14 22:13:20"), std::string::npos) << format;
        const std::string plain = render(dir.file(std::string("p.") + format));
        EXPECT_NE(plain.find("1970:01:01 00:00:00"), std::string::npos) << format;
        // A value that is not a number of seconds is ignored, as if unset.
        EXPECT_TRUE(render(dir.file(std::string("x.") + format), "SOURCE_DATE_EPOCH=yesterday ") == plain) << format;
    }
}
