#include "toon/image/exr_channel_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <celray/error.hpp>

// The planes' floats are copied to the file as they lie in memory: OpenEXR is little-endian.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the EXR writer copies floats as little-endian bytes");

namespace celray {

std::uint16_t halfBits(float value) {
    std::uint32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    const std::uint32_t sign = (bits >> 16) & 0x8000u, magnitude = bits & 0x7fffffffu;
    if (magnitude > 0x7f800000u) return std::uint16_t(sign | 0x7e00u);  // NaN
    if (magnitude >= 0x477ff000u) return std::uint16_t(sign | 0x7c00u);  // 65520 and up round past 65504
    if (magnitude < 0x38800000u) {  // under 2^-14: a subnormal half, m * 2^-24
        if (magnitude < 0x33000000u) return std::uint16_t(sign);  // under 2^-25: rounds to zero
        const std::uint32_t exponent = magnitude >> 23, mantissa = (magnitude & 0x7fffffu) | 0x800000u;
        const std::uint32_t shift = 126u - exponent;  // 14 .. 24
        std::uint32_t m = mantissa >> shift;
        const std::uint32_t rest = mantissa & ((1u << shift) - 1u), halfway = 1u << (shift - 1u);
        if (rest > halfway || (rest == halfway && (m & 1u))) ++m;  // may carry into the smallest normal: right
        return std::uint16_t(sign | m);
    }
    std::uint32_t h = (magnitude - 0x38000000u) >> 13;  // exponent rebiased from 127 to 15
    const std::uint32_t rest = magnitude & 0x1fffu;
    if (rest > 0x1000u || (rest == 0x1000u && (h & 1u))) ++h;
    return std::uint16_t(sign | h);
}

namespace {

constexpr int kRowsPerChunk = 16;  // ZIP's block of scanlines
constexpr std::uint8_t kZipCompression = 3;
constexpr int kHalfType = 1, kFloatType = 2;
// Chunks compressed per step: two per worker keep every worker busy; at most some 16 MiB of rows,
// so the buffers stay small however large the frame (reused from step to step: no fresh pages
// after the first).
constexpr std::size_t kStepBytes = std::size_t(16) << 20;

void putInt(std::string& out, std::int32_t value) {
    const auto u = std::uint32_t(value);
    for (int i = 0; i < 4; ++i) out += char((u >> (8 * i)) & 0xffu);
}
void putFloat(std::string& out, float value) {
    std::int32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    putInt(out, bits);
}
void putAttribute(std::string& out, const std::string& name, const char* type, const std::string& value) {
    out += name;
    out += '\0';
    out += type;
    out += '\0';
    putInt(out, std::int32_t(value.size()));
    out += value;
}
std::string box(int x, int y, int width, int height) {
    std::string b;
    for (const int v : {x, y, x + width - 1, y + height - 1}) putInt(b, v);
    return b;
}

bool isHalf(const ChannelImageData& image, std::size_t c) { return c < image.half.size() && image.half[c]; }

// A byte buffer that keeps its storage from chunk to chunk and, unlike a vector, does not zero
// what it allocates: every byte is written before it is read, and zeroing tens of MiB of fresh
// pages was a tenth of a passes run.
class Bytes {
public:
    unsigned char* ensure(std::size_t size) {
        if (size > capacity_) {
            data_.reset(new unsigned char[size]);
            capacity_ = size;
        }
        return data_.get();
    }
    unsigned char* data() const { return data_.get(); }

private:
    std::unique_ptr<unsigned char[]> data_;
    std::size_t capacity_ = 0;
};

// One chunk being made: its rows interleaved as OpenEXR lays them out (row by row, each row every
// channel in name order), reordered for the predictor, and compressed.
struct ChunkBuffers {
    Bytes raw, predicted, packed, row;  // row: one row of a channel made as it is written
    std::size_t packedSize = 0;
    bool stored = false;  // compression did not make it smaller: the raw bytes are written
};

class Chunker {
public:
    Chunker(const ChannelImageData& image, const std::vector<ChannelRows>& rows, std::vector<std::size_t> order)
        : image_(image), rows_(rows), order_(std::move(order)) {
        for (const std::size_t c : order_) rowBytes_ += std::size_t(image.width) * (isHalf(image, c) ? 2 : 4);
    }
    std::size_t rowBytes() const { return rowBytes_; }

    void make(int firstRow, ChunkBuffers& chunk) const {
        const int rows = std::min(kRowsPerChunk, image_.height - firstRow);
        const std::size_t size = rowBytes_ * std::size_t(rows);
        chunk.raw.ensure(size);
        chunk.predicted.ensure(size);
        chunk.row.ensure(std::size_t(image_.width) * sizeof(float));
        interleave(firstRow, rows, chunk.raw.data(), chunk.row.data());
        // OpenEXR's ZIP filter: the even bytes, then the odd ones (the low and high bytes of the
        // values apart), then each byte as the difference from the one before, plus 128. Split
        // into `predicted` and differenced back into `raw` (loops without a carried dependency,
        // which the compiler vectorises); `raw` is interleaved again in the rare chunk that
        // compression does not make smaller.
        const unsigned char* from = chunk.raw.data();
        unsigned char* evenBytes = chunk.predicted.data();
        unsigned char* oddBytes = evenBytes + (size + 1) / 2;
        for (std::size_t i = 0; i < size / 2; ++i) {
            evenBytes[i] = from[2 * i];
            oddBytes[i] = from[2 * i + 1];
        }
        if (size % 2) evenBytes[size / 2] = from[size - 1];
        unsigned char* differences = chunk.raw.data();
        const unsigned char* split = chunk.predicted.data();
        if (size) differences[0] = split[0];
        for (std::size_t i = 1; i < size; ++i) differences[i] = static_cast<unsigned char>(split[i] - split[i - 1] + 128u);
        uLongf packed = compressBound(uLong(size));
        chunk.packed.ensure(packed);
        // Level 1, default strategy: deflating the planes is most of the file's cost; level 1 takes
        // about a third less time than the default level for a file about a tenth larger, and
        // zlib's run-length and Huffman-only strategies were slower still (their larger output
        // costs more than the matching they skip: 28 and 43 MB against 7 MB at 1080p).
        // Readers see plain ZIP.
        const bool packedOk = compress2(chunk.packed.data(), &packed, differences, uLong(size), 1) == Z_OK;
        chunk.stored = !packedOk || packed >= size;
        chunk.packedSize = chunk.stored ? size : std::size_t(packed);
        if (chunk.stored) interleave(firstRow, rows, chunk.raw.data(), chunk.row.data());
    }

private:
    // Rows [firstRow, firstRow + rows) as OpenEXR lays a chunk out: row by row, each row every
    // channel in name order, little-endian values. `scratch`: a row of floats for a channel made
    // row by row.
    void interleave(int firstRow, int rows, unsigned char* to, unsigned char* scratch) const {
        const std::size_t width = std::size_t(image_.width);
        float* made = reinterpret_cast<float*>(scratch);  // new[]'s storage: aligned for any scalar
        for (int y = firstRow; y < firstRow + rows; ++y)
            for (const std::size_t c : order_) {
                const bool byRow = c < rows_.size() && rows_[c];
                if (byRow) rows_[c](y, made);
                const float* from = byRow ? made : image_.planes[c] + std::size_t(y) * width;
                if (isHalf(image_, c)) {
                    for (std::size_t i = 0; i < width; ++i, to += 2) {
                        const std::uint16_t h = halfBits(from[i]);
                        to[0] = std::uint8_t(h & 0xffu), to[1] = std::uint8_t(h >> 8);
                    }
                } else {
                    std::memcpy(to, from, width * sizeof(float));  // little-endian, as every machine celray runs on
                    to += width * sizeof(float);
                }
            }
    }

    const ChannelImageData& image_;
    const std::vector<ChannelRows>& rows_;
    std::vector<std::size_t> order_;
    std::size_t rowBytes_ = 0;
};

class FileOut {
public:
    FileOut(const std::string& target, const std::string& file) : target_(target) {
        fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
        if (fd_ < 0) fail("cannot write");
    }
    ~FileOut() {
        if (fd_ >= 0) ::close(fd_);
    }
    FileOut(const FileOut&) = delete;
    FileOut& operator=(const FileOut&) = delete;

    void write(const void* data, std::size_t size) {
        const char* bytes = static_cast<const char*>(data);
        for (std::size_t done = 0; done < size;) {
            errno = 0;
            const ssize_t n = ::write(fd_, bytes + done, size - done);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) fail("write failed");
            done += std::size_t(n);
        }
        offset_ += size;
    }
    void writeAt(std::uint64_t at, const void* data, std::size_t size) {
        const char* bytes = static_cast<const char*>(data);
        for (std::size_t done = 0; done < size;) {
            errno = 0;
            const ssize_t n = ::pwrite(fd_, bytes + done, size - done, off_t(at + done));
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) fail("write failed");
            done += std::size_t(n);
        }
    }
    std::uint64_t offset() const { return offset_; }
    void finish() {
        if (::fsync(fd_) != 0) fail("write failed");
        const int fd = fd_;
        fd_ = -1;
        if (::close(fd) != 0) fail("write failed");
    }

private:
    [[noreturn]] void fail(const char* what) const {
        const int error = errno ? errno : EIO;
        throw fileError(target_, std::string(what) + " (" + std::strerror(error) + ")");
    }
    std::string target_;
    int fd_ = -1;
    std::uint64_t offset_ = 0;
};

std::string header(const ChannelImageData& image, const std::vector<std::size_t>& order) {
    bool longNames = false;
    for (const auto& [name, value] : image.attributes) longNames |= name.size() > 31;
    for (const std::string& name : image.names) longNames |= name.size() > 31;
    std::string out;
    putInt(out, 20000630);                     // OpenEXR's magic number
    putInt(out, 2 | (longNames ? 0x400 : 0));  // version 2, single-part scanlines
    std::string channels;
    for (const std::size_t c : order) {
        channels += image.names[c];
        channels += '\0';
        putInt(channels, isHalf(image, c) ? kHalfType : kFloatType);
        channels += std::string(4, '\0');  // pLinear, reserved
        putInt(channels, 1);               // x sampling
        putInt(channels, 1);               // y sampling
    }
    channels += '\0';
    putAttribute(out, "channels", "chlist", channels);
    putAttribute(out, "compression", "compression", std::string(1, char(kZipCompression)));
    // A tile of a frame (ImageWindow): its pixels are the data window inside the frame's display window.
    const ImageWindow& w = image.window;
    putAttribute(out, "dataWindow", "box2i", box(w.whole() ? 0 : w.x, w.whole() ? 0 : w.y, image.width, image.height));
    putAttribute(out, "displayWindow", "box2i", w.whole() ? box(0, 0, image.width, image.height) : box(0, 0, w.fullWidth, w.fullHeight));
    putAttribute(out, "lineOrder", "lineOrder", std::string(1, '\0'));  // increasing y
    std::string one, centre;
    putFloat(one, 1.0f);
    putFloat(centre, 0.0f);
    putFloat(centre, 0.0f);
    putAttribute(out, "pixelAspectRatio", "float", one);
    putAttribute(out, "screenWindowCenter", "v2f", centre);
    putAttribute(out, "screenWindowWidth", "float", one);
    if (!image.dateTime.empty()) putAttribute(out, "capDate", "string", image.dateTime);
    // Sorted by name, as OpenEXR's own header (a map) stores them: the bytes then do not depend on
    // the order a caller gathered them in (celray merge reads a tile's back in the reader's order).
    std::vector<std::pair<std::string, std::string>> attributes = image.attributes;
    std::sort(attributes.begin(), attributes.end());
    for (const auto& [name, value] : attributes) putAttribute(out, name, "string", value);
    out += '\0';
    return out;
}

void checkNames(const std::string& target, const ChannelImageData& image) {
    if (image.names.empty() || image.planes.size() != image.names.size()) throw fileError(target, "write failed (no channels to write)");
    if (image.width <= 0 || image.height <= 0) throw fileError(target, "write failed (an image of no pixels)");
    const ImageWindow& w = image.window;
    if (!w.whole() && (w.x < 0 || w.y < 0 || w.fullHeight <= 0 || w.x > w.fullWidth - image.width || w.y > w.fullHeight - image.height))
        throw fileError(target, "write failed (the tile's window does not lie inside its frame)");
    std::set<std::string> seen{"channels", "compression", "dataWindow", "displayWindow", "lineOrder", "pixelAspectRatio",
                               "screenWindowCenter", "screenWindowWidth", "capDate"};
    for (const auto& [name, value] : image.attributes)
        if (name.empty() || name.size() > 255 || name.find('\0') != std::string::npos || !seen.insert(name).second)
            throw fileError(target, "write failed (header attribute \"" + name + "\" is empty, repeated, reserved or over 255 bytes)");
    std::set<std::string> channels;
    for (const std::string& name : image.names)
        if (name.empty() || name.size() > 255 || name.find('\0') != std::string::npos || !channels.insert(name).second)
            throw fileError(target, "write failed (channel name \"" + name + "\" is empty, repeated or over 255 bytes)");
}

}  // namespace

void writeExrChannels(const std::string& target, const std::string& file, const ChannelImageData& image,
                      const std::vector<ChannelRows>& rows) {
    checkNames(target, image);
    for (std::size_t c = 0; c < image.names.size(); ++c)
        if (!image.planes[c] && !(c < rows.size() && rows[c])) throw fileError(target, "write failed (channel \"" + image.names[c] + "\" has no values)");
    // OpenEXR keeps the channels sorted by name (byte order), and readers list them so.
    std::vector<std::size_t> order(image.names.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return image.names[a] < image.names[b]; });
    const Chunker chunker(image, rows, order);
    const int chunks = (image.height + kRowsPerChunk - 1) / kRowsPerChunk;
    const std::size_t chunkBytes = chunker.rowBytes() * kRowsPerChunk;
    const std::size_t workers = std::size_t(std::max(1, tbb::this_task_arena::max_concurrency()));
    const std::size_t byBytes = std::max<std::size_t>(kStepBytes / std::max<std::size_t>(chunkBytes, 1), 1);
    const int perStep = int(std::min({byBytes, 2 * workers, std::size_t(chunks)}));

    FileOut out(target, file);
    const std::string head = header(image, order);
    out.write(head.data(), head.size());
    const std::uint64_t tableAt = out.offset();
    std::vector<unsigned char> table(std::size_t(chunks) * 8, 0);  // the offsets, filled in as the chunks are written
    out.write(table.data(), table.size());
    std::vector<ChunkBuffers> step(static_cast<std::size_t>(perStep));
    for (int first = 0; first < chunks; first += perStep) {
        const int count = std::min(perStep, chunks - first);
        tbb::parallel_for(0, count, [&](int k) { chunker.make((first + k) * kRowsPerChunk, step[std::size_t(k)]); });
        for (int k = 0; k < count; ++k) {
            const ChunkBuffers& chunk = step[std::size_t(k)];
            const std::uint64_t at = out.offset();
            for (int b = 0; b < 8; ++b) table[std::size_t(first + k) * 8 + std::size_t(b)] = std::uint8_t((at >> (8 * b)) & 0xffu);
            std::string prefix;
            putInt(prefix, (image.window.whole() ? 0 : image.window.y) + (first + k) * kRowsPerChunk);  // the chunk's first row, in the frame
            putInt(prefix, std::int32_t(chunk.packedSize));
            out.write(prefix.data(), prefix.size());
            out.write(chunk.stored ? chunk.raw.data() : chunk.packed.data(), chunk.packedSize);
        }
    }
    out.writeAt(tableAt, table.data(), table.size());
    out.finish();
}

}  // namespace celray
