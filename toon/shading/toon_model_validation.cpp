// The general toon model's rules, held by the data rather than by the scene file's reader: the
// ranges are the field tables' (toon_model.hpp), the rules between fields are written here. The
// reader checks each key's shape and type and then calls this, and every entry point that takes a
// Scene built in code (render, TraceScene, renderRaster, compare, the passes) calls it through
// validateSettings, so a host program meets the same limits and the same messages as a file.
#include <celray/toon_model.hpp>

#include <cmath>
#include <string>

#include <celray/error.hpp>
#include "toon/shading/field_check.hpp"

namespace celray {

namespace {

struct ModelChecker {
    const std::string& source;
    std::string path;

    std::string join(const std::string& key) const { return path.empty() ? key : path + "." + key; }
    [[noreturn]] void fail(const std::string& key, const std::string& what) const { throw fileError(source, join(key) + ": " + what); }

    void color(const std::string& key, const glm::vec3& c) const {
        for (int i = 0; i < 3; ++i)
            if (!(c[i] >= 0.0f && std::isfinite(c[i]))) fail(key, "components must be 0 or more");
    }
};

void checkBands(const ModelChecker& m, const ToonModel& model) {
    if (model.bands.size() > std::size_t(kMaxToonBands))
        m.fail("bands", "expected an array of 1 to " + std::to_string(kMaxToonBands) + " bands, got " +
                            std::to_string(model.bands.size()) + " bands");
    for (std::size_t k = 0; k < model.bands.size(); ++k) {
        const ToonModelBand& band = model.bands[k];
        const ModelChecker b{m.source, m.join("bands") + "[" + std::to_string(k) + "]"};
        checkFields(kBandFields, band, b.source, b.path);
        if (k == 0 && band.above != 0.0f) b.fail("above", "the first band starts at 0");
        if (k > 0 && !(band.above > model.bands[k - 1].above))
            b.fail("above", "must be above the previous band's (bands go from dark to bright)");
    }
}

void checkRamp(const ModelChecker& m, const ToonModel& model) {
    if (!model.bands.empty()) m.fail("ramp", "give either \"bands\" or \"ramp\", not both");
    // The texels are read from rampPath when the scene is loaded (or by setToonRamp); a host may
    // give them directly. Renders only read them (validateSettings refuses a ramp never read).
    if (model.ramp.size() > std::size_t(kMaxRampTexels))
        m.fail("ramp", "a toon ramp has 1 to " + std::to_string(kMaxRampTexels) + " texels, this one " + std::to_string(model.ramp.size()));
    for (const glm::vec3& texel : model.ramp) m.color("ramp", texel);
}

}  // namespace

void validateToonModel(const ToonModel& model, const std::string& source, const std::string& path) {
    const ModelChecker m{source, path};
    if (model.bands.empty() && !usesRamp(model))
        m.fail("bands", "the general toon model needs \"bands\" or \"ramp\" (or a preset that has them: cel, soft)");
    if (usesRamp(model))
        checkRamp(m, model);
    else
        checkBands(m, model);
    for (const Field<ToonModel>& f : kToonModelFields)
        if (f.number) checkField(f, model, source, path);
    // Neighbouring blends must not overlap: each edge's blend ends before the next one starts.
    for (std::size_t i = 2; i < model.bands.size(); ++i)
        if (!(model.bands[i].above - model.bands[i - 1].above >= model.softness))
            m.fail("softness", "is wider than the gap between bands " + std::to_string(i - 1) + " and " + std::to_string(i));
    // shadowColor and shadowTint share one member; the message names the key that set it.
    if (model.shadowMode != ShadowColorMode::None)
        checkField(kToonModelFields[3], model, source, path, model.shadowMode == ShadowColorMode::Color ? "shadowColor" : "shadowTint");
    if (model.highlight.enabled) checkFields(kHighlightFields, model.highlight, source, m.join("highlight"));
    if (model.rim.enabled) checkFields(kRimFields, model.rim, source, m.join("rim"));
    if (model.ao.enabled) validateAmbientOcclusion(model.ao, source, m.join("ao"));
}

}  // namespace celray
