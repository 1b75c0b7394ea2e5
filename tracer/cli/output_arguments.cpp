#include "tracer/cli/output_arguments.hpp"

#include "toon/scene/image_output_names.hpp"
#include "tracer/cli/usage_error.hpp"

namespace celray::cli {

void addOutputArguments(CLI::App& command, OutputArguments& args) {
    command.add_flag("--alpha", args.alpha,
                     "coverage alpha over a transparent background: straight alpha in PNG, premultiplied in EXR (image.alpha)");
    command.add_option("--color-space", args.colorSpace,
                       "raw (default: values written as computed) or srgb (values are linear, 8-bit files get the sRGB curve)");
    command.add_option("--filter", args.filter,
                       "reconstruction filter of --samples: box (default), gaussian or blackman-harris, optionally :WIDTH in pixels");
}

void applyOutputArguments(const OutputArguments& args, Scene& scene) {
    if (args.alpha) scene.image.alpha = true;
    if (!args.colorSpace.empty() && !parseColorSpace(args.colorSpace, scene.image.colorSpace))
        throw UsageError("--color-space " + args.colorSpace + ": expected raw or srgb");
    if (!args.filter.empty()) {
        const std::string bad = parsePixelFilter(args.filter, scene.image.filter);
        if (!bad.empty()) throw UsageError("--filter " + args.filter + ": " + bad);
    }
}

ImageEncoding imageEncoding(const Scene& scene) {
    ImageEncoding encoding;
    encoding.alpha = scene.image.alpha;
    encoding.colorSpace = scene.image.colorSpace;
    return encoding;
}

}  // namespace celray::cli
