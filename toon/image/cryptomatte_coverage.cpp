// The Cryptomatte layers: each pixel's names ranked by coverage (cryptomatte.hpp says how coverage
// is weighed), written as (id, coverage) pairs.
#include "toon/image/cryptomatte.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "toon/base/fresh_memory.hpp"

namespace celray {

namespace {

// One name's weight in one pixel: a sample count (the pixel box) or a sum of filter weights.
template <class Weight>
struct NameWeight {
    std::uint32_t name;
    Weight weight;
};

// A rank past rank 0: only where names meet (at one sample, nowhere), so kept per row instead of
// as planes, until the ranking knows how many layers the frame needs.
using ExtraRank = CryptomatteRank;
using ExtraRanks = std::vector<ExtraRank>;

// Rank 0's planes (id, coverage) and what is needed to fill one pixel of them.
class RankWriter {
public:
    RankWriter(const std::vector<std::string>& names, const std::vector<float*>& rankZero, int levels)
        : ids_(names.size()), idBits_(names.size()), planes_(rankZero), levels_(std::size_t(levels)) {
        for (std::size_t i = 0; i < names.size(); ++i) {
            ids_[i] = cryptomatteId(names[i]);
            std::memcpy(&idBits_[i], &ids_[i], sizeof(float));
        }
    }

    // Sorts `weights` (heaviest first, equal weights by id bits) and writes the first `levels` of
    // them to pixel p, coverage = coverage(weight): rank 0 to the planes, the others to `extra`
    // (the pixel's row's).
    template <class Weight, class Coverage>
    void write(std::vector<NameWeight<Weight>>& weights, std::size_t p, ExtraRanks& extra, const Coverage& coverage) const {
        std::sort(weights.begin(), weights.end(), [&](const NameWeight<Weight>& a, const NameWeight<Weight>& b) {
            return a.weight != b.weight ? a.weight > b.weight : idBits_[a.name] < idBits_[b.name];
        });
        const std::size_t ranked = std::min(weights.size(), levels_);
        for (std::size_t rank = 0; rank < ranked; ++rank) {
            const float id = ids_[weights[rank].name], value = coverage(weights[rank].weight);
            if (rank == 0) {
                planes_[0][p] = id;
                planes_[1][p] = value;
            } else {
                extra.push_back({p, std::uint32_t(rank), id, value});
            }
        }
    }
    // The one name of a pixel whose every sample saw it: coverage 1 without sorting.
    void writeSole(std::uint32_t name, std::size_t p, float coverage) const {
        planes_[0][p] = ids_[name];
        planes_[1][p] = coverage;
    }

private:
    std::vector<float> ids_;
    std::vector<std::uint32_t> idBits_;
    std::vector<float*> planes_;
    std::size_t levels_;
};

// Adds `weight` to the entry of `name` (the background is not ranked; a pixel has a handful of names,
// so a linear search beats any map).
template <class Weight>
void addWeight(std::vector<NameWeight<Weight>>& weights, std::uint32_t name, Weight weight) {
    if (name == kNoCryptomatteName) return;
    for (NameWeight<Weight>& entry : weights)
        if (entry.name == name) {
            entry.weight += weight;
            return;
        }
    weights.push_back({name, weight});
}

class NameOf {
public:
    explicit NameOf(const CryptomatteSamples& s) : keys_(s.keys), table_(s.nameOfKey) {}
    std::uint32_t operator()(std::size_t sample) const {
        const std::uint32_t key = keys_[sample];
        return table_ == nullptr || key == kNoCryptomatteName ? key : table_[key];
    }

private:
    const std::uint32_t* keys_;
    const std::uint32_t* table_;
};

// Runs rankRow(y, scratch, extra[y]) over every row, in parallel; each worker keeps one scratch list.
template <class Weight, class RankRow>
void forEachRow(int height, std::vector<ExtraRanks>& extra, const RankRow& rankRow) {
    tbb::parallel_for(tbb::blocked_range<int>(0, height, 4), [&](const tbb::blocked_range<int>& rows) {
        std::vector<NameWeight<Weight>> scratch;
        for (int y = rows.begin(); y != rows.end(); ++y) rankRow(y, scratch, extra[std::size_t(y)]);
    });
}

// The pixel box: each of the pixel's own s^2 samples weighs 1/s^2.
void rankPixelBox(const CryptomatteSamples& samples, const RankWriter& writer, std::vector<ExtraRanks>& extra) {
    const std::size_t perPixel = std::size_t(samples.samples) * std::size_t(samples.samples);
    const std::size_t width = std::size_t(samples.width);
    const float weight = 1.0f / float(perPixel);
    const NameOf nameOf(samples);
    forEachRow<int>(samples.height, extra, [&](int y, std::vector<NameWeight<int>>& counts, ExtraRanks& rowExtra) {
        for (std::size_t p = std::size_t(y) * width; p < std::size_t(y + 1) * width; ++p) {
            const std::size_t first = p * perPixel;
            const std::uint32_t firstName = nameOf(first);
            std::size_t same = 1;
            while (same < perPixel && nameOf(first + same) == firstName) ++same;
            if (same == perPixel) {  // one name throughout (most pixels): nothing to sort
                if (firstName != kNoCryptomatteName) writer.writeSole(firstName, p, float(int(perPixel)) * weight);
                continue;
            }
            counts.clear();
            for (std::size_t k = first; k < first + perPixel; ++k) addWeight(counts, nameOf(k), 1);
            writer.write(counts, p, rowExtra, [&](int count) { return float(count) * weight; });
        }
    });
}

// A filter wider than the pixel, separable as resolveFilter applies it: sample (X, Y) of the
// supersampled frame weighs taps[X - startX] * taps[Y - startY] for the pixel whose footprint
// starts at (startX, startY), and the weights are normalised over the samples inside the frame.
void rankFiltered(const CryptomatteSamples& samples, const FilterTaps& taps, const RankWriter& writer, std::vector<ExtraRanks>& extra) {
    const int s = samples.samples;
    const int sampleWidth = samples.width * s, sampleHeight = samples.height * s;
    const std::size_t perPixel = std::size_t(s) * std::size_t(s);
    // Where sample column X and sample row Y put a sample in the per-pixel layout of the keys.
    std::vector<std::size_t> columnOffset(static_cast<std::size_t>(sampleWidth)), rowOffset(static_cast<std::size_t>(sampleHeight));
    for (int x = 0; x < sampleWidth; ++x) columnOffset[std::size_t(x)] = std::size_t(x / s) * perPixel + std::size_t(x % s);
    for (int y = 0; y < sampleHeight; ++y)
        rowOffset[std::size_t(y)] = std::size_t(y / s) * std::size_t(samples.width) * perPixel + std::size_t(y % s) * std::size_t(s);
    const int count = int(taps.weights.size());
    const NameOf nameOf(samples);
    forEachRow<double>(samples.height, extra, [&](int y, std::vector<NameWeight<double>>& weights, ExtraRanks& rowExtra) {
        const int startY = y * s + taps.first;
        const int rowBegin = std::max(0, -startY), rowEnd = std::min(count, sampleHeight - startY);
        double totalY = 0.0;
        for (int j = rowBegin; j < rowEnd; ++j) totalY += double(taps.weights[std::size_t(j)]);
        for (int x = 0; x < samples.width; ++x) {
            const int startX = x * s + taps.first;
            const int columnBegin = std::max(0, -startX), columnEnd = std::min(count, sampleWidth - startX);
            double totalX = 0.0;
            for (int i = columnBegin; i < columnEnd; ++i) totalX += double(taps.weights[std::size_t(i)]);
            weights.clear();
            for (int j = rowBegin; j < rowEnd; ++j) {
                const std::size_t row = rowOffset[std::size_t(startY + j)];
                const double weightY = double(taps.weights[std::size_t(j)]);
                // Runs of one name along the row add their horizontal weights before the search.
                std::uint32_t runName = nameOf(row + columnOffset[std::size_t(startX + columnBegin)]);
                double run = 0.0;
                for (int i = columnBegin; i < columnEnd; ++i) {
                    const std::uint32_t name = nameOf(row + columnOffset[std::size_t(startX + i)]);
                    if (name != runName) {
                        addWeight(weights, runName, run * weightY);
                        runName = name;
                        run = 0.0;
                    }
                    run += double(taps.weights[std::size_t(i)]);
                }
                addWeight(weights, runName, run * weightY);
            }
            const double total = totalX * totalY;  // > 0: every filter weighs the pixel's own samples
            writer.write(weights, std::size_t(y) * std::size_t(samples.width) + std::size_t(x), rowExtra,
                         [&](double weight) { return float(weight / total); });
        }
    });
}

}  // namespace

CryptomatteRanks rankCryptomatte(const std::string& typeName, const std::vector<std::string>& names, const CryptomatteSamples& samples,
                                 const FilterTaps* filter, int levels) {
    CryptomatteRanks out;
    out.typeName = typeName;
    out.width = samples.width;
    out.height = samples.height;
    const std::size_t pixels = std::size_t(std::max(samples.width, 0)) * std::size_t(std::max(samples.height, 0));
    allocatePlanes({&out.id, &out.coverage}, pixels);
    out.rows.resize(std::size_t(std::max(samples.height, 0)));
    const RankWriter writer(names, {out.id.data(), out.coverage.data()}, levels);
    if (filter)
        rankFiltered(samples, *filter, writer, out.rows);
    else
        rankPixelBox(samples, writer, out.rows);
    // As many layers as the frame's pixels need ranks (a reader takes a rank no layer holds for
    // an empty one), at least one.
    std::uint32_t ranks = 2;
    for (const ExtraRanks& row : out.rows)
        for (const ExtraRank& entry : row) ranks = std::max(ranks, entry.rank + 1);
    out.layers = int((ranks + 1) / 2);
    const std::string prefix = "cryptomatte/" + cryptomatteKey(typeName) + "/";
    out.attributes.emplace_back(prefix + "name", typeName);
    out.attributes.emplace_back(prefix + "hash", "MurmurHash3_32");
    out.attributes.emplace_back(prefix + "conversion", "uint32_to_float32");
    out.attributes.emplace_back(prefix + "manifest", cryptomatteManifest(names));
    return out;
}

std::string CryptomatteRanks::channelName(std::size_t channel) const {
    static const char* const kChannels[4] = {"R", "G", "B", "A"};
    char suffix[12];
    std::snprintf(suffix, sizeof suffix, "%02d", int(channel / 4));
    return typeName + suffix + "." + kChannels[channel % 4];
}

void CryptomatteRanks::row(std::size_t channel, int y, float* out) const {
    const std::size_t first = std::size_t(y) * std::size_t(width);
    const std::uint32_t rank = std::uint32_t(channel / 2);  // R, G: rank 2 layer; B, A: rank 2 layer + 1
    const bool isId = channel % 2 == 0;
    if (rank == 0) {
        std::copy_n((isId ? id : coverage).data() + first, std::size_t(width), out);
        return;
    }
    std::fill_n(out, std::size_t(width), 0.0f);
    for (const CryptomatteRank& entry : rows[std::size_t(y)])
        if (entry.rank == rank) out[entry.pixel - first] = isId ? entry.id : entry.coverage;
}

void addCryptomatte(ChannelImage& image, CryptomatteRanks&& ranks) {
    const std::size_t pixels = std::size_t(ranks.width) * std::size_t(ranks.height);
    std::vector<std::vector<float>> planes(std::size_t(ranks.layers) * 4);
    std::vector<std::vector<float>*> fresh;
    for (std::size_t c = 2; c < planes.size(); ++c) fresh.push_back(&planes[c]);
    allocatePlanes(fresh, pixels);
    planes[0] = std::move(ranks.id);
    planes[1] = std::move(ranks.coverage);
    for (const ExtraRanks& row : ranks.rows)
        for (const ExtraRank& entry : row) {
            planes[2 * entry.rank][entry.pixel] = entry.id;
            planes[2 * entry.rank + 1][entry.pixel] = entry.coverage;
        }
    for (std::size_t c = 0; c < planes.size(); ++c) image.add(ranks.channelName(c), std::move(planes[c]));
    for (auto& attribute : ranks.attributes) image.attributes.push_back(std::move(attribute));
}

int addCryptomatte(ChannelImage& image, const std::string& typeName, const std::vector<std::string>& names,
                   const CryptomatteSamples& samples, const FilterTaps* filter, int levels) {
    CryptomatteRanks ranks = rankCryptomatte(typeName, names, samples, filter, levels);
    const int layers = ranks.layers;
    addCryptomatte(image, std::move(ranks));
    return layers;
}

}  // namespace celray
