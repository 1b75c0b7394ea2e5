// Reading images that lie: readImage8 and readChannelImage (behind Python's read_image and
// read_passes) refuse what is not a regular file before any reader opens it, and the PNG reader
// checks a header's claimed size before allocating for it, then takes memory only for the rows the
// file really holds (measured in a child process, whose peak is its own).
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include "toon/image/png_bytes.hpp"
#include <celray/channel_image.hpp>
#include <celray/error.hpp>
#include <celray/image_file.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for (const unsigned char byte : bytes) {
        crc ^= byte;
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

std::string be32(std::uint32_t v) { return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; }

std::string chunk(const std::string& type, const std::string& data) {
    return be32(std::uint32_t(data.size())) + type + data + be32(crc32(type + data));
}

// An 8-bit RGBA PNG claiming width x height, its IDAT `idat`.
std::vector<std::uint8_t> png(std::uint32_t width, std::uint32_t height, const std::string& idat) {
    const std::string s = std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", be32(width) + be32(height) + std::string("\x08\x06\0\0\0", 5)) +
                          chunk("IDAT", idat) + chunk("IEND", "");
    return std::vector<std::uint8_t>(s.begin(), s.end());
}

// `blocks` stored (uncompressed) deflate blocks of 65535 zero bytes, the stream left unfinished.
std::string unfinishedZeros(int blocks) {
    std::string s("\x78\x01", 2);
    for (int i = 0; i < blocks; ++i) s += std::string("\x00\xff\xff\x00\x00", 5) + std::string(65535, '\0');
    return s;
}

// The peak resident memory, in MiB, of a child process that runs `work`.
long childPeakMiB(void (*work)()) {
    const pid_t child = ::fork();
    if (child == 0) {
        work();
        ::_exit(0);
    }
    int status = 0;
    struct rusage usage {};
    ::wait4(child, &status, 0, &usage);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    return usage.ru_maxrss / 1024;  // KiB on Linux
}

}  // namespace

TEST(ImageReadLimits, ReadersRefuseFifosAndDevicesBeforeOpeningThem) {
    TempDir dir;
    ASSERT_EQ(::mkfifo(dir.file("pipe.png").c_str(), 0600), 0);
    ASSERT_EQ(::mkfifo(dir.file("pipe.exr").c_str(), 0600), 0);
    ASSERT_EQ(::symlink("/dev/zero", dir.file("zero.png").c_str()), 0);
    // A FIFO with no writer would block the open for ever, /dev/zero never ends: both come back
    // at once as one line naming the file.
    for (const std::string& path : {dir.file("pipe.png"), dir.file("zero.png"), std::string("/dev/zero"), dir.file("pipe.exr")}) {
        const std::string message = errorOf([&] { readImage8(path); });
        EXPECT_EQ(message.rfind(path + ": is not a regular file", 0), 0u) << message;
        const std::string passes = errorOf([&] { readChannelImage(path); });
        EXPECT_EQ(passes.rfind(path + ": is not a regular file", 0), 0u) << passes;
    }
}

TEST(ImageReadLimits, APngClaimIsCheckedBeforeItsPixelsAreAllocated) {
    std::string reason;
    // Over the size limit.
    Image8 image = decodePng(png(20000, 20000, unfinishedZeros(0)), reason);
    EXPECT_NE(reason.find("claims 20000 x 20000 pixels, more than celray reads"), std::string::npos) << reason;
    EXPECT_TRUE(image.pixels.empty());
    // Within it, but more than the file's bytes could inflate to.
    image = decodePng(png(16000, 16000, unfinishedZeros(0)), reason);
    EXPECT_NE(reason.find("more than its"), std::string::npos) << reason;
    // A claim the bytes could hold, whose data ends early: a reason, no pixels.
    image = decodePng(png(8000, 8000, unfinishedZeros(5)), reason);
    EXPECT_NE(reason.find("truncated or corrupt"), std::string::npos) << reason;
    EXPECT_TRUE(image.pixels.empty());
    const std::vector<std::uint8_t> cut = png(8000, 8000, unfinishedZeros(5));
    EXPECT_NE(pngDecodeProblem(cut.data(), cut.size()).find("truncated or corrupt"), std::string::npos);
}

TEST(ImageReadLimits, AShortPngTakesTheMemoryOfItsRowsNotOfItsClaim) {
    // 8000 x 8000 RGBA is 244 MiB; the file's 320 KiB of zeros are some ten rows. Zero-filling the
    // claimed image first made the peak the claim's size.
    const long peak = childPeakMiB([] {
        std::string reason;
        const Image8 image = decodePng(png(8000, 8000, unfinishedZeros(5)), reason);
        if (reason.empty() || !image.pixels.empty()) ::_exit(2);
    });
    EXPECT_LT(peak, 120) << "MiB at the peak";
}
