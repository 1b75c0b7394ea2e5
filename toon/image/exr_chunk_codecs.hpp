#pragma once
// Private to the image module: the byte codecs of celray's EXR writer (exr_channel_writer.hpp),
// apart from its chunking and file layout: OpenEXR's filter before ZIP and RLE, its run-length
// code, and zlib's format made from one deflate state per worker.
#include <cstddef>
#include <cstdint>
#include <memory>

struct z_stream_s;  // zlib's, which this header does not include

namespace celray {

// OpenEXR's filter before ZIP and RLE: the even bytes, then the odd ones (the low and high bytes
// of the values apart), then each byte as the difference from the one before, plus 128. Split
// into `split` and differenced into `out` (size bytes each).
void predict(const unsigned char* from, std::size_t size, unsigned char* split, unsigned char* out);

// OpenEXR's run-length code (RLE compression) of in[0, size) into `out` (room for
// size + size / 127 + 1); returns the bytes written.
std::size_t runLengthCode(const unsigned char* in, std::size_t size, unsigned char* out);

// zlib's format (RFC 1950) at level 1: the bytes compress2(..., 1) makes, from one deflate state
// kept from call to call (reset, not made again: compress2 allocates and clears some 260 KiB
// each time) and with an Adler-32 that sums 16 bytes at a time (zlib's sums one).
class ZlibLevel1 {
public:
    ZlibLevel1();
    ~ZlibLevel1();
    ZlibLevel1(const ZlibLevel1&) = delete;
    ZlibLevel1& operator=(const ZlibLevel1&) = delete;
    static std::size_t bound(std::size_t size);  // room enough for any `size` bytes
    // Compresses in[0, size) to out (`room` bytes); returns the compressed size, or 0 when it
    // does not fit (or zlib fails).
    std::size_t compress(const unsigned char* in, std::size_t size, unsigned char* out, std::size_t room);

private:
    std::unique_ptr<z_stream_s> stream_;
};

// Adler-32 of data[0, size) (RFC 1950), as zlib's adler32(1, data, size) computes it.
std::uint32_t adler32Of(const unsigned char* data, std::size_t size);

}  // namespace celray
