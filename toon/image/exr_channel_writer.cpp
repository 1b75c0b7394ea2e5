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

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <celray/error.hpp>
#include "toon/image/exr_chunk_codecs.hpp"
#include "toon/image/half_rows.hpp"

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

// A job is a ZIP chunk: 16 rows (ZIP's block of scanlines); RLE and no compression write a chunk
// per row, 16 of them a job.
constexpr int kRowsPerJob = 16;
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

// One job of kRowsPerJob rows: interleaved as OpenEXR lays them out (row by row, each row every
// channel in name order), then filtered and compressed as one ZIP chunk or one chunk per row.
struct ChunkBuffers {
    Bytes raw, predicted, filtered, packed, row;  // row: one row of a channel made as it is written
    ZlibLevel1 zlib;                              // its state kept from chunk to chunk
    std::vector<const unsigned char*> data;       // per chunk: its bytes as written (packed, or raw where
    std::vector<std::size_t> sizes;               // compression did not make them smaller, as OpenEXR does)
};

class Chunker {
public:
    Chunker(const ChannelImageData& image, const std::vector<ChannelRows>& rows, std::vector<std::size_t> order, ExrCodec codec)
        : image_(image), rows_(rows), order_(std::move(order)), codec_(codec) {
        for (const std::size_t c : order_) rowBytes_ += std::size_t(image.width) * (isHalf(image, c) ? 2 : 4);
    }
    std::size_t rowBytes() const { return rowBytes_; }

    void make(int firstRow, ChunkBuffers& job) const {
        const int rows = std::min(kRowsPerJob, image_.height - firstRow);
        const std::size_t size = rowBytes_ * std::size_t(rows);
        job.raw.ensure(size);
        job.row.ensure(std::size_t(image_.width) * sizeof(float));
        interleave(firstRow, rows, job.raw.data(), job.row.data());
        job.data.clear();
        job.sizes.clear();
        if (codec_ == ExrCodec::None) {
            for (int r = 0; r < rows; ++r) job.data.push_back(job.raw.data() + std::size_t(r) * rowBytes_), job.sizes.push_back(rowBytes_);
            return;
        }
        job.predicted.ensure(size);
        job.filtered.ensure(size);
        const std::size_t chunkBytes = codec_ == ExrCodec::Zip ? size : rowBytes_;
        const std::size_t chunks = size / chunkBytes;
        const bool zlib = codec_ == ExrCodec::Zip || codec_ == ExrCodec::Zips;
        const std::size_t bound = zlib ? ZlibLevel1::bound(chunkBytes) : chunkBytes + chunkBytes / 127 + 1;
        job.packed.ensure(bound * chunks);
        for (std::size_t k = 0; k < chunks; ++k) {
            const unsigned char* raw = job.raw.data() + k * chunkBytes;
            unsigned char* filtered = job.filtered.data() + k * chunkBytes;
            unsigned char* packed = job.packed.data() + k * bound;
            predict(raw, chunkBytes, job.predicted.data() + k * chunkBytes, filtered);
            std::size_t packedSize = 0;
            if (zlib) {
                // Level 1, default strategy: deflating the planes is most of the file's cost; level
                // 1 takes about a third less time than the default level for a file about a tenth
                // larger, and zlib's run-length and Huffman-only strategies were slower still
                // (their larger output costs more than the matching they skip: 28 and 43 MB against
                // 7 MB at 1080p). Readers see plain ZIP.
                packedSize = job.zlib.compress(filtered, chunkBytes, packed, bound);
                if (packedSize == 0) packedSize = chunkBytes;  // not smaller: stored
            } else {
                packedSize = runLengthCode(filtered, chunkBytes, packed);
            }
            const bool stored = packedSize >= chunkBytes;
            job.data.push_back(stored ? raw : packed);
            job.sizes.push_back(stored ? chunkBytes : packedSize);
        }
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
                    // Little-endian halves, as the floats; every channel's row is an even number
                    // of bytes into new[]'s storage, so the halves are aligned.
                    halfRow(from, width, reinterpret_cast<std::uint16_t*>(to));
                    to += width * 2;
                } else {
                    std::memcpy(to, from, width * sizeof(float));  // little-endian, as every machine celray runs on
                    to += width * sizeof(float);
                }
            }
    }

    const ChannelImageData& image_;
    const std::vector<ChannelRows>& rows_;
    std::vector<std::size_t> order_;
    ExrCodec codec_;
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

std::string header(const ChannelImageData& image, const std::vector<std::size_t>& order, ExrCodec codec) {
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
    const char compression = codec == ExrCodec::Zip ? 3 : codec == ExrCodec::Zips ? 2 : codec == ExrCodec::Rle ? 1 : 0;  // OpenEXR's numbers
    putAttribute(out, "compression", "compression", std::string(1, compression));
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
                      const std::vector<ChannelRows>& rows, ExrCodec codec) {
    checkNames(target, image);
    for (std::size_t c = 0; c < image.names.size(); ++c)
        if (!image.planes[c] && !(c < rows.size() && rows[c])) throw fileError(target, "write failed (channel \"" + image.names[c] + "\" has no values)");
    // OpenEXR keeps the channels sorted by name (byte order), and readers list them so.
    std::vector<std::size_t> order(image.names.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return image.names[a] < image.names[b]; });
    const Chunker chunker(image, rows, order, codec);
    const int rowsPerChunk = codec == ExrCodec::Zip ? kRowsPerJob : 1;
    const int chunks = (image.height + rowsPerChunk - 1) / rowsPerChunk;
    const int jobs = (image.height + kRowsPerJob - 1) / kRowsPerJob;
    const std::size_t jobBytes = chunker.rowBytes() * kRowsPerJob;
    const std::size_t workers = std::size_t(std::max(1, tbb::this_task_arena::max_concurrency()));
    const std::size_t byBytes = std::max<std::size_t>(kStepBytes / std::max<std::size_t>(jobBytes, 1), 1);
    const int perStep = int(std::min({byBytes, 2 * workers, std::size_t(jobs)}));

    FileOut out(target, file);
    const std::string head = header(image, order, codec);
    out.write(head.data(), head.size());
    const std::uint64_t tableAt = out.offset();
    std::vector<unsigned char> table(std::size_t(chunks) * 8, 0);  // the offsets, filled in as the chunks are written
    out.write(table.data(), table.size());
    std::vector<ChunkBuffers> step(static_cast<std::size_t>(perStep));
    int chunk = 0;
    for (int first = 0; first < jobs; first += perStep) {
        const int count = std::min(perStep, jobs - first);
        tbb::parallel_for(0, count, [&](int k) { chunker.make((first + k) * kRowsPerJob, step[std::size_t(k)]); });
        for (int k = 0; k < count; ++k)
            for (std::size_t j = 0; j < step[std::size_t(k)].sizes.size(); ++j, ++chunk) {
                const std::uint64_t at = out.offset();
                for (int b = 0; b < 8; ++b) table[std::size_t(chunk) * 8 + std::size_t(b)] = std::uint8_t((at >> (8 * b)) & 0xffu);
                std::string prefix;
                putInt(prefix, (image.window.whole() ? 0 : image.window.y) + chunk * rowsPerChunk);  // the chunk's first row, in the frame
                putInt(prefix, std::int32_t(step[std::size_t(k)].sizes[j]));
                out.write(prefix.data(), prefix.size());
                out.write(step[std::size_t(k)].data[j], step[std::size_t(k)].sizes[j]);
            }
    }
    out.writeAt(tableAt, table.data(), table.size());
    out.finish();
}

}  // namespace celray
