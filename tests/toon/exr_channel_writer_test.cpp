// celray's own EXR writer for the render passes, checked against OpenImageIO (which reads the
// files back) and Imath (whose half rounding it must match bit for bit).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/task_arena.h>
#include <zlib.h>

// Imath's half without its lookup table (a library this test does not link): the same values.
#define IMATH_HALF_NO_LOOKUP_TABLE
#include <Imath/half.h>

#include <celray/channel_image.hpp>
#include <celray/error.hpp>
#include "tests/support/test_support.hpp"
#include "toon/image/exr_channel_writer.hpp"
#include "toon/image/exr_chunk_codecs.hpp"

using namespace celray;
using celray::testing::TempDir;

namespace {

std::uint32_t bitsOf(float f) {
    std::uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return b;
}
float floatOf(std::uint32_t b) {
    float f;
    std::memcpy(&f, &b, sizeof f);
    return f;
}
float halfRounded(float f) { return float(Imath::half(f)); }

std::string bytesOf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Channels in no sorted order, half and float, smooth ramps (which compress), noise (which does
// not: its chunks are stored raw), and values half rounds, overflows or flushes.
ChannelImage testImage(int width, int height) {
    ChannelImage image;
    image.width = width;
    image.height = height;
    std::uint32_t state = 7u;
    const auto noise = [&] {
        state = state * 1664525u + 1013904223u;
        return floatOf((state & 0x807fffffu) | (std::uint32_t(100 + (state >> 24) % 50) << 23));
    };
    for (const char* name : {"Z", "N.Y", "A", "CryptoObject00.R", "N.X", "band", "noise", "noise.half"}) {
        const bool half = std::string(name).find('N') == 0 || std::string(name) == "A" || std::string(name) == "band" ||
                          std::string(name) == "noise.half";
        std::vector<float>& plane = image.add(name, half ? ChannelFormat::Half : ChannelFormat::Float);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                const std::size_t p = std::size_t(y) * std::size_t(width) + std::size_t(x);
                plane[p] = std::string(name).find("noise") == 0 ? noise() : std::sin(0.01f * float(x * (y + 3))) * float(y + 1);
            }
    }
    std::vector<float>& edge = image.planes[1];  // N.Y: values at half's edges
    const float edges[] = {65504.0f, 65519.0f, 65520.0f, 1e9f, -1e9f, 6.0e-8f, 2.9e-8f, 3.0e-8f, -0.0f, 1e-30f,
                           std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN(), 0.1f, 1.0f / 3.0f};
    for (std::size_t i = 0; i < std::size(edges); ++i) edge[i] = edges[i];
    image.attributes.emplace_back("cryptomatte/0123456/manifest", "{\"a\":\"3f800000\"}");
    image.attributes.emplace_back("a.header.attribute.name.longer.than.thirty.one.bytes", "long names set the flag");
    return image;
}

}  // namespace

TEST(ExrChannelWriter, HalfRoundsAsImathDoes) {
    // Every 2^32 / 65521 th float bit pattern and the neighbours of every half's rounding edge.
    std::size_t checked = 0;
    for (std::uint64_t b = 0; b < (std::uint64_t(1) << 32); b += 65521) {
        const float f = floatOf(std::uint32_t(b));
        const Imath::half h(f);
        if (std::isnan(f)) {
            EXPECT_TRUE(h.isNan()) << "Imath keeps NaN";
            EXPECT_EQ(halfBits(f) & 0x7c00u, 0x7c00u);
            EXPECT_NE(halfBits(f) & 0x3ffu, 0u) << "NaN stays NaN";
        } else {
            ASSERT_EQ(halfBits(f), h.bits()) << "float bits " << std::hex << b;
        }
        ++checked;
    }
    for (std::uint32_t h = 0; h < 0x7c00u; ++h)
        for (const float sign : {1.0f, -1.0f}) {
            Imath::half exact;
            exact.setBits(std::uint16_t(h));
            const float value = sign * float(exact);
            for (const std::uint32_t bits : {bitsOf(value) - 1u, bitsOf(value), bitsOf(value) + 1u, bitsOf(value) + 0x1000u, bitsOf(value) + 0xfffu}) {
                if (std::isnan(floatOf(bits))) continue;
                ASSERT_EQ(halfBits(floatOf(bits)), Imath::half(floatOf(bits)).bits()) << "float bits " << std::hex << bits;
                ++checked;
            }
        }
    EXPECT_GT(checked, 300000u);
}

TEST(ExrChannelWriter, OpenImageIoReadsEveryChannelAndAttributeBack) {
    TempDir dir;
    // 37 rows: two whole 16-row chunks and a short one; wide enough for several chunks per step.
    const ChannelImage written = testImage(301, 37);
    writeChannelImage(written, dir.file("a.exr"));
    const ChannelImage read = readChannelImage(dir.file("a.exr"));
    ASSERT_EQ(read.width, 301);
    ASSERT_EQ(read.height, 37);
    std::vector<std::string> names = written.names, readNames = read.names;
    std::sort(names.begin(), names.end());
    std::sort(readNames.begin(), readNames.end());
    EXPECT_EQ(readNames, names) << "every channel, by its name (OpenImageIO orders them its own way)";
    for (std::size_t c = 0; c < written.names.size(); ++c) {
        const std::vector<float>* got = read.find(written.names[c]);
        ASSERT_NE(got, nullptr) << written.names[c];
        const std::size_t at = std::size_t(std::find(read.names.begin(), read.names.end(), written.names[c]) - read.names.begin());
        EXPECT_EQ(read.format(at), written.format(c)) << written.names[c];
        const bool isHalf = written.format(c) == ChannelFormat::Half;
        for (std::size_t p = 0; p < got->size(); ++p) {
            const float expected = isHalf ? halfRounded(written.planes[c][p]) : written.planes[c][p];
            if (std::isnan(expected)) {
                ASSERT_TRUE(std::isnan((*got)[p])) << written.names[c] << " pixel " << p;
                continue;
            }
            ASSERT_EQ(bitsOf((*got)[p]), bitsOf(expected)) << written.names[c] << " pixel " << p << ": " << (*got)[p] << " for " << expected;
        }
    }
    EXPECT_EQ(read.attribute("cryptomatte/0123456/manifest"), "{\"a\":\"3f800000\"}");
    EXPECT_EQ(read.attribute("a.header.attribute.name.longer.than.thirty.one.bytes"), "long names set the flag");
    EXPECT_FALSE(read.attribute("DateTime").empty()) << "capDate reads back as OpenImageIO's DateTime";
}

TEST(ExrChannelWriter, BytesDoNotDependOnTheThreadCountAndLargeFramesStream) {
    TempDir dir;
    // 1024 x 700, 8 channels: 94 KiB of rows a chunk, 44 chunks, over several steps of chunks.
    const ChannelImage image = testImage(1024, 700);
    std::string first;
    for (const int threads : {1, 2, 7}) {
        const std::string path = dir.file("t" + std::to_string(threads) + ".exr");
        tbb::task_arena(threads).execute([&] { writeChannelImage(image, path); });
        const std::string bytes = bytesOf(path);
        if (first.empty()) first = bytes;
        EXPECT_EQ(bytes, first) << threads << " threads";
    }
    EXPECT_EQ(readChannelImage(dir.file("t2.exr")).planes[0].size(), std::size_t(1024 * 700));
}

TEST(ExrChannelWriter, RefusesWhatItCannotWriteAndLeavesNoFile) {
    TempDir dir;
    ChannelImage twice = testImage(4, 4);
    twice.names[1] = twice.names[0];
    try {
        writeChannelImage(twice, dir.file("twice.exr"));
        FAIL() << "a repeated channel name was written";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("twice.exr: write failed (channel name \"Z\""), std::string::npos) << e.what();
    }
    ChannelImage shortPlane = testImage(4, 4);
    shortPlane.planes[2].pop_back();
    EXPECT_THROW(writeChannelImage(shortPlane, dir.file("short.exr")), Error);
    ChannelImage reserved = testImage(4, 4);
    reserved.attributes.emplace_back("channels", "x");
    EXPECT_THROW(writeChannelImage(reserved, dir.file("reserved.exr")), Error);
    EXPECT_THROW(writeChannelImage(testImage(4, 4), dir.file("a.png")), Error);
    EXPECT_THROW(writeChannelImage(testImage(4, 4), dir.file("no/such/folder/a.exr")), Error);
    for (const char* name : {"twice.exr", "short.exr", "reserved.exr"})
        EXPECT_FALSE(std::ifstream(dir.file(name)).good()) << name << " left behind";
}

TEST(ExrChannelWriter, ChunksDeflateCannotShrinkAreStoredRawAndReadBack) {
    TempDir dir;
    ChannelImage image;
    image.width = 64;
    image.height = 20;  // a whole chunk and a short one
    std::uint32_t state = 99u;
    std::vector<float>& plane = image.add("noise");
    for (float& value : plane) {
        state = state * 1664525u + 1013904223u;
        const std::uint32_t bits = state ^ (state >> 13) * 2654435761u;
        value = floatOf((bits & 0x7f800000u) == 0x7f800000u ? bits & 0xbfffffffu : bits);  // no NaN or infinity
    }
    writeChannelImage(image, dir.file("raw.exr"));
    const std::string bytes = bytesOf(dir.file("raw.exr"));
    // Stored, not deflated: the first row's bytes are in the file as they lie in memory.
    const std::string firstRow(reinterpret_cast<const char*>(plane.data()), 64 * sizeof(float));
    EXPECT_NE(bytes.find(firstRow), std::string::npos) << "the incompressible chunk was not stored raw";
    const ChannelImage read = readChannelImage(dir.file("raw.exr"));
    ASSERT_EQ(read.planes.size(), 1u);
    for (std::size_t p = 0; p < plane.size(); ++p) ASSERT_EQ(bitsOf(read.planes[0][p]), bitsOf(plane[p])) << "pixel " << p;
}

// Channels made a row at a time as they are written (the render passes' path, which holds no
// plane for them) give the bytes of the same values held as planes, for any thread count; a row
// source that fails leaves no file, as a bad path does.
TEST(ExrChannelWriter, ChannelsMadeRowByRowWriteTheBytesOfTheirPlanes) {
    TempDir dir;
    const ChannelImage image = testImage(1024, 700);
    writeChannelImage(image, dir.file("planes.exr"));
    const std::string expected = bytesOf(dir.file("planes.exr"));
    ChannelImageData data;
    data.width = image.width;
    data.height = image.height;
    data.names = image.names;
    data.attributes = image.attributes;
    std::vector<ChannelRows> rows;
    for (std::size_t c = 0; c < image.planes.size(); ++c) {
        data.half.push_back(image.format(c) == ChannelFormat::Half);
        const bool byRow = c % 2 == 0;  // half of them, float and half among them
        data.planes.push_back(byRow ? nullptr : image.planes[c].data());
        rows.push_back(byRow ? ChannelRows([&image, c](int y, float* out) {
            std::copy_n(image.planes[c].data() + std::size_t(y) * std::size_t(image.width), image.width, out);
        })
                             : ChannelRows());
    }
    for (const int threads : {1, 2, 7}) {
        const std::string path = dir.file("rows" + std::to_string(threads) + ".exr");
        tbb::task_arena(threads).execute([&] { writeChannelImageData(path, data, rows); });
        EXPECT_TRUE(bytesOf(path) == expected) << threads << " threads";
    }

    std::vector<ChannelRows> failing = rows;
    failing[0] = [](int y, float*) {
        if (y == 500) throw Error("row 500 cannot be made");
    };
    EXPECT_THROW(writeChannelImageData(dir.file("failed.exr"), data, failing), Error);
    EXPECT_FALSE(std::ifstream(dir.file("failed.exr")).good()) << "a file was left where a row failed";
    std::vector<ChannelRows> missing = rows;
    missing[0] = ChannelRows();  // its plane is null too: nothing to write
    try {
        writeChannelImageData(dir.file("missing.exr"), data, missing);
        FAIL() << "a channel with no values was written";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("has no values"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::ifstream(dir.file("missing.exr")).good());
    EXPECT_THROW(writeChannelImageData(dir.file("no/such/folder/a.exr"), data, rows), Error);
}

// The zlib stream is compress2's at level 1 byte for byte (one deflate state reset per chunk, and
// Adler-32 summed 16 bytes at a time), on empty, tiny, run-length, noisy and large inputs, and
// where it does not fit its room.
TEST(ExrChannelWriter, ZlibLevelOneIsCompress2sBytesAndAdlerIsZlibs) {
    std::vector<unsigned char> data(3 << 20);
    std::uint32_t state = 5u;
    for (std::size_t i = 0; i < data.size(); ++i) {
        state = state * 1664525u + 1013904223u;
        data[i] = i < (1u << 20) ? 0xff : i < (2u << 20) ? static_cast<unsigned char>(state >> 24) : static_cast<unsigned char>((i / 300) & 7);
    }
    ZlibLevel1 zlib;
    for (const std::size_t size : {std::size_t(0), std::size_t(1), std::size_t(15), std::size_t(16), std::size_t(17), std::size_t(5552),
                                   std::size_t(32768 + 3), std::size_t(1) << 20, data.size()})
        for (const std::size_t offset : {std::size_t(0), std::size_t(1) << 20, std::size_t(2) << 20}) {
            const std::size_t n = std::min(size, data.size() - offset);
            EXPECT_EQ(adler32Of(data.data() + offset, n), std::uint32_t(adler32(1, data.data() + offset, uInt(n)))) << size << " at " << offset;
            std::vector<unsigned char> ours(ZlibLevel1::bound(n)), theirs(compressBound(uLong(n)));
            uLongf theirSize = uLongf(theirs.size());
            ASSERT_EQ(compress2(theirs.data(), &theirSize, data.data() + offset, uLong(n), 1), Z_OK);
            const std::size_t ourSize = zlib.compress(data.data() + offset, n, ours.data(), ours.size());
            ASSERT_EQ(ourSize, std::size_t(theirSize)) << size << " at " << offset;
            EXPECT_TRUE(std::equal(ours.begin(), ours.begin() + std::ptrdiff_t(ourSize), theirs.begin())) << size << " at " << offset;
            if (n > 1000) EXPECT_EQ(zlib.compress(data.data() + offset, n, ours.data(), 40), 0u) << "no room: not written as if it were";
        }
}

// Every codec the writer knows reads back through OpenImageIO as written (floats bit for bit,
// halves as Imath rounds them), with runs longer than RLE's 128 and literals longer than its 127.
TEST(ExrChannelWriter, EveryCodecReadsBackThroughOpenImageIo) {
    TempDir dir;
    ChannelImage written = testImage(301, 37);
    std::fill_n(written.add("flat", ChannelFormat::Half).begin(), 301 * 37, 0.5f);
    written.add("zero");
    for (const ExrCodec codec : {ExrCodec::Zip, ExrCodec::Zips, ExrCodec::Rle, ExrCodec::None}) {
        const std::string path = dir.file("codec" + std::to_string(int(codec)) + ".exr");
        ChannelImageData data;
        data.width = written.width;
        data.height = written.height;
        data.names = written.names;
        for (std::size_t c = 0; c < written.planes.size(); ++c) {
            data.planes.push_back(written.planes[c].data());
            data.half.push_back(written.format(c) == ChannelFormat::Half);
        }
        writeChannelImageData(path, data, {}, codec);
        const ChannelImage read = readChannelImage(path);
        ASSERT_EQ(read.planes.size(), written.planes.size());
        for (std::size_t c = 0; c < written.names.size(); ++c) {
            const std::vector<float>* got = read.find(written.names[c]);
            ASSERT_NE(got, nullptr) << written.names[c];
            for (std::size_t p = 0; p < got->size(); ++p) {
                const float expected = written.format(c) == ChannelFormat::Half ? halfRounded(written.planes[c][p]) : written.planes[c][p];
                if (std::isnan(expected))
                    ASSERT_TRUE(std::isnan((*got)[p]));
                else
                    ASSERT_EQ(bitsOf((*got)[p]), bitsOf(expected)) << int(codec) << " " << written.names[c] << " pixel " << p;
            }
        }
    }
}
