#include "toon/mesh/gltf/gltf_files.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <celray/error.hpp>

namespace celray {

namespace {

namespace fs = std::filesystem;

// A buffer URI decoded as tinygltf decodes it before joining it to the folder ('+' a space, a '%'
// and the two characters after it one byte, a non-hex digit counting as 0), so that the path
// tinygltf asks for can be matched to the buffer that names it.
std::string decodedAsTinygltfDoes(const std::string& uri) {
    const auto digit = [](char c) -> unsigned {
        if (c >= '0' && c <= '9') return unsigned(c - '0');
        if (c >= 'a' && c <= 'f') return unsigned(c - 'a' + 10);
        if (c >= 'A' && c <= 'F') return unsigned(c - 'A' + 10);
        return 0;
    };
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '+') {
            out += ' ';
        } else if (uri[i] == '%' && i + 2 < uri.size()) {
            out += char((digit(uri[i + 1]) << 4) | digit(uri[i + 2]));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

bool isDataUri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

std::string quoted(const std::string& relative) { return "\"" + echoed(relative) + "\""; }

}  // namespace

std::string_view gltfJsonText(std::string_view bytes) {
    if (bytes.size() < 4 || bytes.compare(0, 4, "glTF") != 0) return bytes;
    if (bytes.size() < 20) return {};
    std::uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 12, 4);
    return bytes.substr(20, std::min<std::size_t>(length, bytes.size() - 20));
}

std::string outsideFolderReason(const std::string& folder, const std::string& relative) {
    if (relative.find('\0') != std::string::npos) return "holds a NUL byte";
    const fs::path path(relative);
    if (path.has_root_directory() || path.has_root_name()) return "is an absolute path";
    const fs::path normal = path.lexically_normal();
    if (normal.empty() || *normal.begin() == "..") return "leads outside the model's folder";
    // A symbolic link inside the folder may point anywhere: judge where the path really ends up.
    std::error_code error;
    const fs::path base = fs::weakly_canonical(folder.empty() ? "." : folder, error);
    if (error) return "cannot be resolved (" + error.message() + ")";
    const fs::path target = fs::weakly_canonical(base / normal, error);
    if (error) return "cannot be resolved (" + error.message() + ")";
    if (std::mismatch(base.begin(), base.end(), target.begin(), target.end()).first != base.end())
        return "leads outside the model's folder (through a symbolic link)";
    return "";
}

GltfFileAccess::GltfFileAccess(std::string folder, std::string_view document) : folder_(std::move(folder)), document_(document) {
    // tinygltf joins a URI to the folder as folder + "/" + uri, and tries "./" + uri after it.
    prefix_ = folder_.empty() || folder_.back() == '/' ? folder_ : folder_ + "/";
}

tinygltf::FsCallbacks GltfFileAccess::callbacks() {
    return tinygltf::FsCallbacks{&GltfFileAccess::exists, &tinygltf::ExpandFilePath, &GltfFileAccess::read, &tinygltf::WriteWholeFile, this};
}

bool GltfFileAccess::refuse(const std::string& why) {
    if (refusal_.empty()) refusal_ = why;
    return false;
}

std::optional<std::string> GltfFileAccess::relativePart(const std::string& path) const {
    // The fallback beside the working folder is never taken: a model reads from its own folder.
    if (folder_.empty() || path.size() <= prefix_.size() || path.compare(0, prefix_.size(), prefix_) != 0) return std::nullopt;
    return path.substr(prefix_.size());
}

bool GltfFileAccess::exists(const std::string& path, void* self) {
    auto& access = *static_cast<GltfFileAccess*>(self);
    if (access.folder_.empty()) return access.refuse("external buffer files are not read here (the glTF was given as bytes, with no folder)");
    const std::optional<std::string> relative = access.relativePart(path);
    if (!relative) return false;
    const std::string outside = outsideFolderReason(access.folder_, *relative);
    if (!outside.empty())
        return access.refuse("buffer file " + quoted(*relative) + " " + outside +
                             "; celray reads a glTF file's buffers and images from its folder and the folders under it");
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        if (errno == ENOENT || errno == ENOTDIR) return false;  // tinygltf says "File not found"
        return access.refuse("buffer file " + quoted(*relative) + " cannot be opened (" + std::strerror(errno) + ")");
    }
    if (!S_ISREG(st.st_mode)) return access.refuse("buffer file " + quoted(*relative) + " is not a regular file (a folder, pipe, socket or device)");
    return true;
}

std::optional<std::uint64_t> GltfFileAccess::declaredLength(const std::string& relative) {
    if (!declared_) {
        // Only the "buffers" list is kept: a document with large data URIs elsewhere stays cheap.
        const auto onlyBuffers = [](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
            return !(depth == 1 && event == nlohmann::json::parse_event_t::key && parsed != "buffers");
        };
        const nlohmann::json doc = nlohmann::json::parse(document_.begin(), document_.end(), onlyBuffers, false);
        declared_.emplace();
        if (doc.is_object() && doc.contains("buffers") && doc["buffers"].is_array())
            for (const nlohmann::json& b : doc["buffers"])
                if (b.is_object() && b.contains("uri") && b["uri"].is_string() && b.contains("byteLength") && b["byteLength"].is_number_unsigned() &&
                    !isDataUri(b["uri"].get<std::string>()))
                    declared_->emplace(decodedAsTinygltfDoes(b["uri"].get<std::string>()), b["byteLength"].get<std::uint64_t>());
    }
    const auto range = declared_->equal_range(relative);
    if (range.first == range.second) return std::nullopt;
    return range.first->second;
}

bool GltfFileAccess::read(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* self) {
    auto& access = *static_cast<GltfFileAccess*>(self);
    const std::optional<std::string> relative = access.relativePart(path);
    if (!relative || !exists(path, self)) return false;
    // O_NONBLOCK: should the file have been swapped for a FIFO since the check, opening it does
    // not wait for a writer; fstat then refuses it.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) return access.refuse("buffer file " + quoted(*relative) + " cannot be opened (" + std::strerror(errno) + ")");
    struct stat st {};
    const bool regular = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
    const auto size = std::uint64_t(st.st_size);
    const std::optional<std::uint64_t> declared = access.declaredLength(*relative);
    bool ok = regular && (!declared || *declared == size);
    if (!regular) {
        access.refuse("buffer file " + quoted(*relative) + " is not a regular file (a folder, pipe, socket or device)");
    } else if (!ok) {
        // Refused before reading: the file may be far larger than what the model needs.
        access.refuse("buffer file " + quoted(*relative) + " has " + std::to_string(size) + " bytes, but the glTF declares its byteLength as " +
                      std::to_string(*declared));
    } else {
        try {
            out->resize(std::size_t(size));
        } catch (const std::bad_alloc&) {
            ok = access.refuse("buffer file " + quoted(*relative) + " (" + std::to_string(size) + " bytes) does not fit in memory");
        }
        for (std::size_t done = 0; ok && done < out->size();) {
            const ssize_t got = ::read(fd, out->data() + done, out->size() - done);
            if (got < 0 && errno == EINTR) continue;
            if (got <= 0) ok = access.refuse("buffer file " + quoted(*relative) + " could not be read whole" + (got < 0 ? std::string(" (") + std::strerror(errno) + ")" : ""));
            done += got > 0 ? std::size_t(got) : 0;
        }
    }
    ::close(fd);
    if (!ok && err) *err += access.refusal_ + "\n";
    return ok;
}

}  // namespace celray
