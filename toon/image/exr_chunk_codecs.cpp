#include "toon/image/exr_chunk_codecs.hpp"

#include <algorithm>
#include <cstring>

#include <zlib.h>

namespace celray {

std::uint32_t adler32Of(const unsigned char* data, std::size_t size) {
    // Adler-32 (RFC 1950): a = 1 + the sum of the bytes, b = the sum of a after each byte, both
    // mod 65521. Blocks of 16-byte groups summed in 16 lanes (a loop the compiler vectorises; zlib's
    // own sums one byte at a time): over a block of G groups, lane j's sum s_j and the running sum
    // of its sums t_j give the block's sum Σ s_j and its weighted sum Σ (L - i) x_i as
    // 16 Σ t_j - Σ j s_j (L = 16 G). 2048 groups keep every lane's t_j under 2^32.
    constexpr std::uint64_t kBase = 65521;
    constexpr std::size_t kGroups = 2048;
    std::uint64_t a = 1, b = 0;
    while (size >= 16) {
        const std::size_t groups = std::min(size / 16, kGroups), length = groups * 16;
        std::uint32_t sums[16] = {}, running[16] = {};
        for (std::size_t g = 0; g < groups; ++g)
            for (int j = 0; j < 16; ++j) {
                sums[j] += data[g * 16 + std::size_t(j)];
                running[j] += sums[j];
            }
        std::uint64_t sum = 0, weighted = 0;
        for (int j = 0; j < 16; ++j) sum += sums[j], weighted += 16 * std::uint64_t(running[j]) - std::uint64_t(j) * sums[j];
        b = (b + length * a + weighted) % kBase;
        a = (a + sum) % kBase;
        data += length;
        size -= length;
    }
    for (std::size_t i = 0; i < size; ++i) a = (a + data[i]) % kBase, b = (b + a) % kBase;
    return std::uint32_t(b << 16 | a);
}

ZlibLevel1::ZlibLevel1() : stream_(new z_stream{}) {
    // A raw deflate stream with compress2's parameters at level 1 (window 2^15, memory level 8,
    // default strategy): the same deflated bytes; the wrapper is written here.
    if (deflateInit2(stream_.get(), 1, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) stream_.reset();
}
ZlibLevel1::~ZlibLevel1() {
    if (stream_) deflateEnd(stream_.get());
}
std::size_t ZlibLevel1::bound(std::size_t size) { return compressBound(uLong(size)); }

std::size_t ZlibLevel1::compress(const unsigned char* in, std::size_t size, unsigned char* out, std::size_t room) {
    if (!stream_ || room < 6 || deflateReset(stream_.get()) != Z_OK) return 0;
    out[0] = 0x78, out[1] = 0x01;  // deflate, 32 KiB window; level 1's flags and the check bits (RFC 1950)
    z_stream& z = *stream_;
    z.next_in = const_cast<unsigned char*>(in);
    z.avail_in = uInt(size);
    z.next_out = out + 2;
    z.avail_out = uInt(room - 6);
    if (deflate(&z, Z_FINISH) != Z_STREAM_END) return 0;
    const std::size_t length = 2 + std::size_t(z.total_out);
    const std::uint32_t check = adler32Of(in, size);
    for (int i = 0; i < 4; ++i) out[length + std::size_t(i)] = std::uint8_t(check >> (24 - 8 * i));
    return length + 4;
}

// OpenEXR's run-length code (RLE compression): a signed count byte, then for n >= 0 one byte
// repeated n + 1 times (runs of 3 to 128), for n < 0 the -n bytes that follow (1 to 127).
// Returns the bytes written to `out` (room for size + size / 127 + 1).
std::size_t runLengthCode(const unsigned char* in, std::size_t size, unsigned char* out) {
    std::size_t i = 0, o = 0;
    while (i < size) {
        std::size_t run = 1;
        while (i + run < size && run < 128 && in[i + run] == in[i]) ++run;
        if (run >= 3) {
            out[o++] = static_cast<unsigned char>(run - 1);
            out[o++] = in[i];
            i += run;
            continue;
        }
        const std::size_t start = i;  // literals up to the next run of three, at most 127
        while (i < size && i - start < 127 && !(i + 2 < size && in[i] == in[i + 1] && in[i] == in[i + 2])) ++i;
        out[o++] = static_cast<unsigned char>(256 - (i - start));
        std::memcpy(out + o, in + start, i - start);
        o += i - start;
    }
    return o;
}

// OpenEXR's filter before ZIP and RLE: the even bytes, then the odd ones (the low and high bytes
// of the values apart), then each byte as the difference from the one before, plus 128. Split
// into `split` and differenced into `out` (loops without a carried dependency, which the compiler
// vectorises).
void predict(const unsigned char* from, std::size_t size, unsigned char* split, unsigned char* out) {
    unsigned char* evenBytes = split;
    unsigned char* oddBytes = evenBytes + (size + 1) / 2;
    for (std::size_t i = 0; i < size / 2; ++i) {
        evenBytes[i] = from[2 * i];
        oddBytes[i] = from[2 * i + 1];
    }
    if (size % 2) evenBytes[size / 2] = from[size - 1];
    if (size) out[0] = split[0];
    for (std::size_t i = 1; i < size; ++i) out[i] = static_cast<unsigned char>(split[i] - split[i - 1] + 128u);
}

}  // namespace celray
