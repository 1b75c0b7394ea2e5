#include "toon/mesh/obj/obj_materials.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <unordered_set>

#include <sys/stat.h>

#include <tiny_obj_loader.h>

#include "toon/mesh/mapped_file.hpp"
#include "toon/mesh/obj/mtl_pieces.hpp"

namespace celray {

namespace {

// An MTL file is a few kilobytes; a larger one is not a material library.
constexpr std::size_t kMaxMtlBytes = std::size_t(64) << 20;

std::string folderOf(const std::string& path) {
    const auto slash = path.rfind('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

bool finite3(const tinyobj::real_t* v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }
glm::vec3 vec3(const tinyobj::real_t* v) { return glm::vec3(float(v[0]), float(v[1]), float(v[2])); }

// Exporters on Windows write texture paths with backslashes.
std::string texturePath(std::string name, const std::string& folder) {
    std::replace(name.begin(), name.end(), '\\', '/');
    return !name.empty() && name[0] != '/' ? folder + name : name;
}

std::string shownName(const std::string& s) {
    std::string out = s.substr(0, 60);
    for (char& c : out)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    return out;
}

// The file's text, or the reason it cannot be had. Only regular files are opened: "mtllib /dev/zero"
// or a FIFO would be read without end.
std::string readLibrary(const std::string& path, std::string& text) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return std::strerror(errno);
    if (!S_ISREG(st.st_mode)) return "not a regular file";
    if (std::size_t(st.st_size) > kMaxMtlBytes) return "larger than " + std::to_string(kMaxMtlBytes >> 20) + " MiB, not a material library";
    const MappedFile file(path);
    if (!file.regular()) return "cannot be opened";
    if (file.size() > 0 && !file.data()) return "cannot be read";
    text.assign(file.data() ? file.data() : "", file.size());
    if (text.find('\0') != std::string::npos) return "binary data, not a material library";
    return "";
}

// The same string for every spelling of one file's path ("a.mtl", "./a.mtl", a link to it).
std::string libraryIdentity(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return "path " + path;
    return "file " + std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino);
}

// The names on an "mtllib" line: the whole line when it names a file (names with spaces), else
// each word, as the format lists several files on one line.
std::vector<std::string> libraryNames(const std::string& line, const std::string& folder) {
    struct stat st {};
    if (line.find_first_of(" \t") == std::string::npos || ::stat((folder + line).c_str(), &st) == 0) return {line};
    std::vector<std::string> names;
    std::istringstream words(line);
    for (std::string w; words >> w;) names.push_back(w);
    return names;
}

// One piece (mtl_pieces.hpp) through tinyobjloader, its materials added to `known`.
void readMtlPiece(const std::string& text, const std::string& folder, NamedMaterials& known, std::string& warning, std::string& error) {
    std::map<std::string, int> byName;
    std::vector<tinyobj::material_t> read;
    std::istringstream in(text);
    tinyobj::LoadMtl(&byName, &read, &in, &warning, &error);
    for (const tinyobj::material_t& m : read) {
        // tinyobjloader ends a library without "newmtl" with an unnamed material: no material at all.
        if (m.name.empty() && &m == &read.back()) continue;
        if (!known.indexOf.emplace(m.name, known.names.size()).second) continue;  // first definition wins
        Material material;
        const bool usable = finite3(m.diffuse) && finite3(m.ambient) && finite3(m.specular) && finite3(m.emission) &&
                            std::isfinite(m.shininess) && std::isfinite(m.dissolve);
        if (!usable) {
            known.problems.push_back("material " + shownName(m.name) + " has a non-finite value; the default material used");
        } else {
            material.diffuseColor = vec3(m.diffuse);
            material.ambientColor = vec3(m.ambient);
            material.specularColor = vec3(m.specular);
            material.emissionColor = vec3(m.emission);
            material.shininess = std::max(0.0f, float(m.shininess));
            // d, or 1 - Tr where only Tr is given (tinyobjloader's rule).
            material.opacity = std::clamp(float(m.dissolve), 0.0f, 1.0f);
            if (!m.diffuse_texname.empty()) {
                material.diffuseTexture.path = texturePath(m.diffuse_texname, folder);
                const TextureWrap wrap = m.diffuse_texopt.clamp ? TextureWrap::Clamp : TextureWrap::Repeat;
                material.diffuseTexture.wrapS = material.diffuseTexture.wrapT = wrap;
            }
        }
        known.names.push_back(m.name);
        known.materials.push_back(material);
    }
}

}  // namespace

std::string readMtlText(const std::string& text, const std::string& folder, NamedMaterials& known) {
    // A UTF-8 byte-order mark (Windows editors write one) would hide the first statement.
    const std::string_view body = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? std::string_view(text).substr(3) : std::string_view(text);
    std::string said;
    for (const std::string& piece : mtlPieces(body)) {
        std::string warning, error;
        readMtlPiece(piece, folder, known, warning, error);
        said += error.empty() ? warning : error;
    }
    return said;
}

std::vector<Material> loadObjMaterials(const std::string& objPath, const std::vector<std::string>& libraries,
                                       const std::vector<std::string>& slotNames, std::vector<std::string>& warnings) {
    const std::string objFolder = folderOf(objPath);
    NamedMaterials known;
    bool anyRead = false;
    // A library named twice (on one line or two, or by two spellings of its path) is read once: read
    // again, its materials would all be known already and it would seem to define none.
    std::unordered_set<std::string> seen;
    for (const std::string& line : libraries) {
        for (const std::string& name : libraryNames(line, objFolder)) {
            const std::string path = !name.empty() && name[0] == '/' ? name : objFolder + name;
            if (!name.empty() && !seen.insert(libraryIdentity(path)).second) continue;
            std::string text;
            const std::string why = name.empty() ? std::string("no file named") : readLibrary(path, text);
            if (!why.empty()) {
                warnings.push_back(objPath + ": mtllib " + shownName(name) + ": " + why + "; default materials used");
                continue;
            }
            const std::size_t before = known.names.size();
            readMtlText(text, folderOf(path), known);
            if (known.names.size() == before)
                warnings.push_back(objPath + ": mtllib " + shownName(name) + ": defines no materials; default materials used");
            anyRead = true;
        }
    }
    // A library of thousands of broken materials is a few lines, not one per material.
    constexpr std::size_t kProblemsShown = 5;
    for (std::size_t i = 0; i < known.problems.size() && i < kProblemsShown; ++i) warnings.push_back(objPath + ": " + known.problems[i]);
    if (known.problems.size() > kProblemsShown)
        warnings.push_back(objPath + ": " + std::to_string(known.problems.size() - kProblemsShown) +
                           " more materials have a non-finite value; the default material used for them");
    if (!anyRead || slotNames.empty()) return {};
    std::vector<Material> perSlot(slotNames.size());
    std::vector<std::string> missing;
    for (std::size_t slot = 0; slot < slotNames.size(); ++slot) {
        if (slotNames[slot].empty()) continue;  // faces before any usemtl: the default material
        const auto it = known.indexOf.find(slotNames[slot]);
        if (it != known.indexOf.end()) perSlot[slot] = known.materials[it->second];
        else missing.push_back(shownName(slotNames[slot]));
    }
    if (!missing.empty()) {
        std::string list;
        for (std::size_t i = 0; i < missing.size() && i < 5; ++i) list += (i ? ", " : "") + missing[i];
        if (missing.size() > 5) list += " and " + std::to_string(missing.size() - 5) + " more";
        warnings.push_back(objPath + ": usemtl " + list + (missing.size() == 1 ? " is" : " are") +
                           " in no material library; the default material used");
    }
    return perSlot;
}

}  // namespace celray
