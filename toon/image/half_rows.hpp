#pragma once
// Floats to OpenEXR's 16-bit half, a row at a time: the passes' normals, intensity and the like are
// written as half, and converting them one value at a time (halfBits) was some 4 % of an --aov run.
// Where the CPU has F16C (AVX2 or AVX-512 machines), the conversion instruction rounds to nearest
// even as halfBits does; it is picked at run time, as the tile kernel's lane kernels are, and the
// baseline build keeps halfBits. Every variant gives halfBits' bits for every float, with the
// flush-to-zero and denormals-are-zero bits off or on (checked over all 2^32 float patterns when it
// was written; tests/toon/half_rows_test.cpp keeps a dense set of them): NaNs become the one quiet
// NaN halfBits writes (sign kept), where the instruction would keep part of the payload.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace celray {

// Writes halfBits(from[i]) to to[i] for i < count. `to` need not be aligned.
using HalfRowFunction = void (*)(const float* from, std::size_t count, std::uint16_t* to);

// The variant this CPU runs (the widest it supports).
void halfRow(const float* from, std::size_t count, std::uint16_t* to);

// Every variant this CPU can run, widest first, the baseline (halfBits) last: for the tests.
std::vector<HalfRowFunction> halfRowVariants();

// The float a half stands for, exactly (every half is a float; a NaN stays a NaN of the same sign),
// so halfBits(floatOfHalf(h)) == h for every h that halfBits makes: a record held as half gives
// the file the bytes it would have had as float.
float floatOfHalf(std::uint16_t h);
// to[i] = floatOfHalf(from[i]) for i < count (F16C where the CPU has it).
void floatRow(const std::uint16_t* from, std::size_t count, float* to);

}  // namespace celray
