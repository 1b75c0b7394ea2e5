#include "tracer/cli/render_identity.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <set>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include <celray/error.hpp>

namespace celray::cli {

namespace {

class Fnv1a {
public:
    void bytes(const void* data, std::size_t size) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < size; ++i) hash_ = (hash_ ^ p[i]) * 1099511628211ull;
    }
    void text(const std::string& s) {
        const std::uint64_t size = s.size();
        bytes(&size, sizeof size);  // the length first: "ab"+"c" and "a"+"bc" differ
        bytes(s.data(), s.size());
    }
    template <typename T>
    void values(const std::vector<T>& v) {
        const std::uint64_t size = v.size();
        bytes(&size, sizeof size);
        if (!v.empty()) bytes(v.data(), v.size() * sizeof(T));
    }
    std::string hex() const {
        char out[17];
        std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(hash_));
        return out;
    }

private:
    std::uint64_t hash_ = 14695981039346656037ull;
};

}  // namespace

std::string renderIdentity(const CLI::App& command, const std::string& sceneFile, const Scene& frame, int frameNumber) {
    Fnv1a hash;
    hash.text("celray render identity 1");
    // Options that name where outputs go, pick the tile or the frames, or only change how the work
    // is run: every tile of one render differs in some of them.
    static const std::set<std::string> ignored = {"--output", "--aov", "--svg", "--tile", "--crop", "--threads", "--skip-existing",
                                                  "--frame", "--frames", "--verbose", "--help"};
    for (const CLI::Option* option : command.get_options()) {
        if (option->count() == 0) continue;
        const std::string name = option->get_name(false, true);
        bool skip = false;
        for (const std::string& n : ignored)
            if (name.find(n) != std::string::npos) skip = true;
        if (skip) continue;
        hash.text(name);
        for (const std::string& value : option->results()) hash.text(value);
    }
    std::ifstream in(sceneFile, std::ios::binary);
    std::vector<char> buffer(1 << 16);
    while (in.read(buffer.data(), std::streamsize(buffer.size())) || in.gcount() > 0) hash.bytes(buffer.data(), std::size_t(in.gcount()));
    hash.bytes(&frameNumber, sizeof frameNumber);
    const glm::mat4 view = frame.camera.view(), projection = frame.camera.projection(frame.image.width, frame.image.height);
    hash.bytes(glm::value_ptr(view), sizeof view);
    hash.bytes(glm::value_ptr(projection), sizeof projection);
    const int image[3] = {frame.image.width, frame.image.height, frame.image.samples};
    hash.bytes(image, sizeof image);
    for (const SceneObject& object : frame.objects) {
        hash.bytes(glm::value_ptr(object.model), sizeof object.model);
        hash.text(object.name);
        if (!object.mesh) continue;
        hash.values(object.mesh->positions);
        hash.values(object.mesh->normals);
        hash.values(object.mesh->texcoords);
        hash.values(object.mesh->triangles);
        hash.values(object.mesh->materialSlots);
    }
    return hash.hex();
}

}  // namespace celray::cli
