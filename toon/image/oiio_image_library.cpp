// libcelray_oiio.so: the ImageLibrary (toon/image/image_library.hpp) through OpenImageIO. This file
// is built into that module only, never into libcelray or the celray program, so that OpenImageIO's
// dependency tree is loaded by the runs that write or read a format other than PNG, and no other.
// It uses nothing of celray but the interface header: errors are returned as reasons, not thrown.
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "toon/image/image_library.hpp"
#include "toon/image/oiio_bounded_read.hpp"
#include "toon/image/oiio_window.hpp"
#include "toon/image/oiio_channel_image.hpp"
#include "toon/image/oiio_textures.hpp"

namespace celray {

namespace {

// OpenImageIO's reason for a failure, or a plain statement when it gives none (an empty
// "write failed ()" tells the user nothing).
std::string reasonOr(const std::string& reason, const char* fallback) { return reason.empty() ? fallback : reason; }
std::string firstLineOf(const std::string& message) { return message.substr(0, message.find('\n')); }

// The file OpenImageIO writes through, when the format allows it: every write is checked, and the
// data is synced before close. OpenImageIO's own stdio output loses short writes for some formats
// (a full disk or a file-size limit left a truncated PNG and a success).
class CheckedFileOutput final : public OIIO::Filesystem::IOProxy {
public:
    explicit CheckedFileOutput(const std::string& path) : IOProxy(path, Write) {
        fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
        if (fd_ < 0) fail();
    }
    ~CheckedFileOutput() override { finish(); }
    CheckedFileOutput(const CheckedFileOutput&) = delete;
    CheckedFileOutput& operator=(const CheckedFileOutput&) = delete;

    const char* proxytype() const override { return "celray-checked-file"; }
    void close() override { finish(); }
    bool seek(int64_t offset) override {
        if (offset < 0) return false;
        m_pos = offset;
        return true;
    }
    size_t read(void*, size_t) override { return 0; }
    size_t pread(void*, size_t, int64_t) override { return 0; }
    size_t write(const void* buf, size_t size) override {
        const size_t n = pwrite(buf, size, m_pos);
        m_pos += int64_t(n);
        return n;
    }
    size_t pwrite(const void* buf, size_t size, int64_t offset) override {
        std::lock_guard<std::mutex> lock(mutex_);
        if (fd_ < 0 || !failure_.empty()) return 0;
        size_t done = 0;
        while (done < size) {
            const ssize_t n = ::pwrite(fd_, static_cast<const char*>(buf) + done, size - done, off_t(offset + int64_t(done)));
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                fail();
                break;
            }
            done += size_t(n);
        }
        size_ = std::max(size_, offset + int64_t(done));
        return done;
    }
    size_t size() const override { return size_t(size_); }

    // Syncs and closes; returns the first failure, empty when every byte reached the disk.
    std::string finish() {
        std::lock_guard<std::mutex> lock(mutex_);
        if (fd_ >= 0) {
            if (::fsync(fd_) != 0 && failure_.empty()) failure_ = std::strerror(errno);
            if (::close(fd_) != 0 && failure_.empty()) failure_ = std::strerror(errno);
            fd_ = -1;
            m_mode = Closed;
        }
        return failure_;
    }
    const std::string& failure() const { return failure_; }

private:
    void fail() {
        if (failure_.empty()) failure_ = errno == 0 ? "short write" : std::strerror(errno);
    }

    int fd_ = -1;
    int64_t size_ = 0;
    std::string failure_;
    std::mutex mutex_;
};

// For a format that cannot write through the checked file: the finished file must read back whole.
std::string verifyReadsBack(const std::string& path, int width, int height) {
    auto in = OIIO::ImageInput::open(path);
    if (!in)
        return "write failed (the written file does not read back: " + reasonOr(OIIO::geterror(), "the image library gave no reason") + ")";
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<float> pixels(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(spec.nchannels));
    const bool ok = spec.width == width && spec.height == height && in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
    in->close();
    return ok ? std::string() : std::string("write failed (the written file does not read back whole)");
}

class OpenImageIOLibrary final : public ImageLibrary {
public:
    std::string version() const override {
        const int v = OIIO::openimageio_version();  // 10000 * major + 100 * minor + patch
        return std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." + std::to_string(v % 100);
    }

    std::string checkWritable(const std::string& path) const override {
        auto probe = OIIO::ImageOutput::create(path);
        // OpenImageIO's "null" format discards the pixels: no file would be written.
        if (!probe || std::string(probe->format_name()) == "null") return "no image format writes this extension";
        return {};
    }

    std::string write(const ImageWriteRequest& r) const override {
        const OIIO::TypeDesc type = r.floatPixels ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
        std::unique_ptr<CheckedFileOutput> file;  // outlives `out`, which points at it
        auto out = OIIO::ImageOutput::create(r.path);
        if (!out) return "cannot write this image format (" + OIIO::geterror() + ")";
        if (out->supports("ioproxy")) {
            file = std::make_unique<CheckedFileOutput>(r.path);
            if (!file->failure().empty()) return "cannot write (" + file->failure() + ")";
            out->set_ioproxy(file.get());
        }
        OIIO::ImageSpec spec(r.width, r.height, r.fileChannels, type);
        if (r.fileChannels == 4) spec.alpha_channel = 3;
        spec.attribute("DateTime", r.dateTime);  // identical input, identical bytes
        if (r.linearRec709) {
            // Rec.709 / sRGB primaries and D65 white (x, y of red, green, blue, white), and the name
            // OpenImageIO gives linear data with those primaries.
            const float chromaticities[8] = {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};
            spec.attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8), chromaticities);
            spec.attribute("oiio:ColorSpace", "Linear");
        }
        setWindow(spec, r.window);
        for (const auto& [name, value] : r.attributes) spec.attribute(name, value);
        if (!out->open(r.path, spec)) return "cannot write (" + reasonOr(out->geterror(), "the image library gave no reason") + ")";
        if (!out->write_image(type, r.pixels, OIIO::stride_t(r.pixelStride))) {
            const std::string reason = file && !file->failure().empty() ? file->failure() : out->geterror();
            out->close();
            return "write failed (" + reasonOr(reason, "the image library gave no reason") + ")";
        }
        if (!out->close()) {
            const std::string reason = file && !file->failure().empty() ? file->failure() : out->geterror();
            return "write failed while closing (" + reasonOr(reason, "the image library gave no reason") + ")";
        }
        if (!file) return verifyReadsBack(r.path, r.width, r.height);
        const std::string failure = file->finish();
        return failure.empty() ? std::string() : "write failed (" + failure + ")";
    }

    std::string read8(const std::string& path, ImageRead8& image) const override {
        auto in = OIIO::ImageInput::open(path);
        if (!in) return "cannot read image (" + reasonOr(firstLineOf(OIIO::geterror()), "not an image OpenImageIO reads") + ")";
        std::error_code ec;
        const std::string claim = claimProblem(*in, std::filesystem::file_size(path, ec));
        if (!claim.empty()) return "cannot read image: " + claim;
        const OIIO::ImageSpec& spec = in->spec();
        image.width = spec.width;
        image.height = spec.height;
        image.channels = spec.nchannels;
        const std::string failure = readPixelsGrowing(*in, image.pixels);
        if (!failure.empty()) return "cannot read image (" + failure + ")";
        in->close();
        return {};
    }
    std::string readChannels(const std::string& path, ChannelImageRead& image) const override { return readOiioChannels(path, image); }
    std::string readTextureImage(const TextureRef& texture, TextureImage& image) const override {
        return readOiioTextureImage(texture, image);
    }
};

}  // namespace

}  // namespace celray

extern "C" __attribute__((visibility("default"))) const celray::ImageLibrary* CELRAY_IMAGE_LIBRARY_FACTORY() {
    // OpenImageIO's debug messages ("OIIO DEBUG: ...", e.g. for an image closed with an error not
    // yet fetched) go to stderr beside celray's one line; every failure celray meets comes back
    // as a reason instead.
    static const bool quiet = OIIO::attribute("debug", 0);
    (void)quiet;
    static const celray::OpenImageIOLibrary library;
    return &library;
}
