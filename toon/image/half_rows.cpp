#include "toon/image/half_rows.hpp"

#include "toon/image/exr_channel_writer.hpp"

#include <cstring>

#if defined(__x86_64__) && defined(__GNUC__)
#include <cpuid.h>
#include <immintrin.h>
#define CELRAY_HALF_X86 1
#endif

namespace celray {
namespace {

void halfRowBaseline(const float* from, std::size_t count, std::uint16_t* to) {
    for (std::size_t i = 0; i < count; ++i) to[i] = halfBits(from[i]);
}

#if defined(CELRAY_HALF_X86)
// The instruction turns a NaN into a quiet NaN that keeps the payload's top bits; halfBits writes
// sign | 0x7e00 for every NaN. A half is NaN exactly where the float was, so the fix-up looks at
// the halves only.
__attribute__((target("avx2,f16c"))) __m128i quietNaNs8(__m128i h) {
    const __m128i magnitude = _mm_and_si128(h, _mm_set1_epi16(0x7fff));
    const __m128i nan = _mm_cmpgt_epi16(magnitude, _mm_set1_epi16(0x7c00));  // both under 0x8000: signed compare is right
    const __m128i quiet = _mm_or_si128(_mm_and_si128(h, _mm_set1_epi16(short(0x8000))), _mm_set1_epi16(0x7e00));
    return _mm_blendv_epi8(h, quiet, nan);
}

__attribute__((target("avx2,f16c"))) void halfRowF16c(const float* from, std::size_t count, std::uint16_t* to) {
    std::size_t i = 0;
    for (; i + 8 <= count; i += 8) {
        const __m128i h = _mm256_cvtps_ph(_mm256_loadu_ps(from + i), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(to + i), quietNaNs8(h));
    }
    halfRowBaseline(from + i, count - i, to + i);
}

__attribute__((target("avx512f,avx512bw,avx512vl,avx2,f16c"))) void halfRowAvx512(const float* from, std::size_t count,
                                                                                   std::uint16_t* to) {
    std::size_t i = 0;
    const __m256i magnitudeBits = _mm256_set1_epi16(0x7fff), infinity = _mm256_set1_epi16(0x7c00);
    const __m256i signBit = _mm256_set1_epi16(short(0x8000)), quietNaN = _mm256_set1_epi16(0x7e00);
    for (; i + 16 <= count; i += 16) {
        // The masked form with every lane set: the unmasked one leaves GCC warning of an
        // uninitialised source inside its own header.
        const __m256i h = _mm512_maskz_cvtps_ph(__mmask16(0xffff), _mm512_loadu_ps(from + i), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
        const __mmask16 nan = _mm256_cmpgt_epu16_mask(_mm256_and_si256(h, magnitudeBits), infinity);
        const __m256i quiet = _mm256_or_si256(_mm256_and_si256(h, signBit), quietNaN);
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(to + i), _mm256_mask_blend_epi16(nan, h, quiet));
    }
    halfRowF16c(from + i, count - i, to + i);
}
#endif

void floatRowBaseline(const std::uint16_t* from, std::size_t count, float* to) {
    for (std::size_t i = 0; i < count; ++i) to[i] = floatOfHalf(from[i]);
}

#if defined(CELRAY_HALF_X86)
// Widening is exact: no rounding mode or MXCSR bit changes it (no half is a float subnormal).
__attribute__((target("avx2,f16c"))) void floatRowF16c(const std::uint16_t* from, std::size_t count, float* to) {
    std::size_t i = 0;
    for (; i + 8 <= count; i += 8) _mm256_storeu_ps(to + i, _mm256_cvtph_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(from + i))));
    floatRowBaseline(from + i, count - i, to + i);
}
#endif

#if defined(CELRAY_HALF_X86)
// F16C from CPUID leaf 1 (ECX bit 29): clang's __builtin_cpu_supports does not know "f16c". AVX2
// is asked of the builtin, which also checks that the system saves the vector registers.
bool hasF16c() {
    unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
    return __builtin_cpu_supports("avx2") && __get_cpuid(1, &eax, &ebx, &ecx, &edx) && (ecx & bit_F16C) != 0;
}
bool hasAvx512Halves() {
    return hasF16c() && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl");
}
#endif

HalfRowFunction pick() {
#if defined(CELRAY_HALF_X86)
    if (hasAvx512Halves()) return &halfRowAvx512;
    if (hasF16c()) return &halfRowF16c;
#endif
    return &halfRowBaseline;
}

}  // namespace

float floatOfHalf(std::uint16_t h) {
    const std::uint32_t sign = std::uint32_t(h & 0x8000u) << 16, exponent = (h >> 10) & 0x1fu, mantissa = h & 0x3ffu;
    std::uint32_t bits;
    if (exponent == 0x1fu) {
        // inf; a NaN quiet with its payload kept, as the conversion instruction makes it
        bits = sign | 0x7f800000u | (mantissa << 13) | (mantissa ? 0x400000u : 0u);
    } else if (exponent != 0) {
        bits = sign | ((exponent + 112u) << 23) | (mantissa << 13);  // rebiased from 15 to 127
    } else if (mantissa == 0) {
        bits = sign;
    } else {  // a subnormal half, mantissa * 2^-24: a normal float
        int shift = 0;
        std::uint32_t m = mantissa;
        while (!(m & 0x400u)) m <<= 1, ++shift;
        bits = sign | ((113u - std::uint32_t(shift)) << 23) | ((m & 0x3ffu) << 13);
    }
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

void floatRow(const std::uint16_t* from, std::size_t count, float* to) {
#if defined(CELRAY_HALF_X86)
    static const bool f16c = hasF16c();
    if (f16c) return floatRowF16c(from, count, to);
#endif
    floatRowBaseline(from, count, to);
}

void halfRow(const float* from, std::size_t count, std::uint16_t* to) {
    static const HalfRowFunction chosen = pick();
    chosen(from, count, to);
}

std::vector<HalfRowFunction> halfRowVariants() {
    std::vector<HalfRowFunction> variants;
#if defined(CELRAY_HALF_X86)
    if (hasAvx512Halves()) variants.push_back(&halfRowAvx512);
    if (hasF16c()) variants.push_back(&halfRowF16c);
#endif
    variants.push_back(&halfRowBaseline);
    return variants;
}

}  // namespace celray
