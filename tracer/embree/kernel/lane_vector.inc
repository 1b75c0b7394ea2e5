// The lane helpers the kernels are written in: sixteen-lane values of the GCC/Clang vector
// extension and the handful of operations on them (loads, stores, select, sqrt, gathers,
// normalisation as glm does it). Included by lane_kernels.inc, inside each instruction set's
// namespace, so they are compiled for that set too. No include guard: included several times.

typedef float Float __attribute__((vector_size(4 * kShadeLanes)));
typedef int Int __attribute__((vector_size(4 * kShadeLanes)));  // masks: -1 true, 0 false
typedef double Double __attribute__((vector_size(8 * kShadeLanes)));

#define CELRAY_LANE inline __attribute__((always_inline))

CELRAY_LANE Float load(const float* p) {
    Float v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
CELRAY_LANE Int load(const int* p) {
    Int v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
CELRAY_LANE Double load(const double* p) {
    Double v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
CELRAY_LANE void store(float* p, Float v) { std::memcpy(p, &v, sizeof v); }
CELRAY_LANE void store(int* p, Int v) { std::memcpy(p, &v, sizeof v); }
CELRAY_LANE Float splat(float x) { return Float{} + x; }

// mask ? a : b, lane by lane: a blend, no arithmetic on the values.
CELRAY_LANE Float select(Int mask, Float a, Float b) { return (Float)((mask & (Int)a) | (~mask & (Int)b)); }

// One vector square root, correctly rounded like sqrtf (-fno-math-errno lets it vectorise).
CELRAY_LANE Float sqrtLanes(Float x) {
    Float r;
    for (int i = 0; i < kShadeLanes; ++i) r[i] = std::sqrt(x[i]);
    return r;
}

CELRAY_LANE Float toFloat(Double x) { return __builtin_convertvector(x, Float); }  // round to nearest

CELRAY_LANE bool anyLane(Int mask) {
    int bits = 0;
    for (int i = 0; i < kShadeLanes; ++i) bits |= mask[i];
    return bits != 0;
}

// base[index] in the lanes where mask is set, 0 elsewhere (where index is not read).
CELRAY_LANE Float gatherLanes(const float* base, Int index, Int mask) {
#if CELRAY_STREAM_BYTES == 64
    const __mmask16 on = _mm512_cmpneq_epi32_mask((__m512i)mask, _mm512_setzero_si512());
    return (Float)_mm512_mask_i32gather_ps(_mm512_setzero_ps(), on, (__m512i)index, base, 4);
#elif CELRAY_STREAM_BYTES == 32
    Float out;
    for (int half = 0; half < 2; ++half) {
        __m256i i8, m8;
        std::memcpy(&i8, reinterpret_cast<const int*>(&index) + 8 * half, sizeof i8);
        std::memcpy(&m8, reinterpret_cast<const int*>(&mask) + 8 * half, sizeof m8);
        const __m256 g8 = _mm256_mask_i32gather_ps(_mm256_setzero_ps(), base, i8, _mm256_castsi256_ps(m8), 4);
        std::memcpy(reinterpret_cast<float*>(&out) + 8 * half, &g8, sizeof g8);
    }
    return out;
#else
    Float out;
    for (int i = 0; i < kShadeLanes; ++i) out[i] = mask[i] ? base[index[i]] : 0.0f;
    return out;
#endif
}

struct Vec3Lanes {
    Float x, y, z;
};

// glm::normalize(v): v * (1 / sqrt(dot(v, v))).
CELRAY_LANE Vec3Lanes glmNormalize(Float x, Float y, Float z) {
    const Float inverse = splat(1.0f) / sqrtLanes(x * x + y * y + z * z);
    return {x * inverse, y * inverse, z * inverse};
}

// What the shading source (toon/shading/shade_point.inc) asks of its value type beyond these.
CELRAY_LANE Int maskNot(Int mask) { return ~mask; }
CELRAY_LANE Float floorLanes(Float x) {
    Float r;
    for (int i = 0; i < kShadeLanes; ++i) r[i] = std::floor(x[i]);
    return r;
}
// std::pow lane by lane: the scalar reference's own function, so the lanes agree with it bit for bit.
CELRAY_LANE Float powLanes(Float x, float y) {
    Float r;
    for (int i = 0; i < kShadeLanes; ++i) r[i] = std::pow(x[i], y);
    return r;
}
// base[index] where the mask is set, 0 elsewhere; index holds small non-negative integers.
CELRAY_LANE Float gatherAt(const float* base, Float index, Int mask) {
    return gatherLanes(base, __builtin_convertvector(index, Int), mask);
}

// Lane l of a packet is column l % 4 and row l / 4 of its block.
CELRAY_LANE Double byColumn(const double* v) {
    return Double{v[0], v[1], v[2], v[3], v[0], v[1], v[2], v[3], v[0], v[1], v[2], v[3], v[0], v[1], v[2], v[3]};
}
CELRAY_LANE Double byRow(const double* v) {
    return Double{v[0], v[0], v[0], v[0], v[1], v[1], v[1], v[1], v[2], v[2], v[2], v[2], v[3], v[3], v[3], v[3]};
}
