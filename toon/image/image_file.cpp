#include <celray/image_file.hpp>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <celray/error.hpp>
#include "toon/base/atomic_file.hpp"
#include "toon/base/paths.hpp"

namespace celray {

namespace fs = std::filesystem;

namespace {

// OpenImageIO's reason for a failure, or a plain statement when it gives none (an empty
// "write failed ()" tells the user nothing).
std::string reasonOr(const std::string& reason, const char* fallback) { return reason.empty() ? fallback : reason; }

// The time an image file records (TIFF and EXR store one, and their writers insert the wall clock
// when none is given, so no two runs would write the same bytes): SOURCE_DATE_EPOCH when set (the
// reproducible-builds convention), otherwise the epoch itself. Format: "YYYY:MM:DD HH:MM:SS", UTC.
std::string recordedDateTime() {
    std::time_t seconds = 0;
    if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH")) {
        char* end = nullptr;
        errno = 0;
        const long long value = std::strtoll(epoch, &end, 10);
        if (errno == 0 && end != epoch && *end == '\0' && value >= 0 && value <= 253402300799LL) seconds = std::time_t(value);
    }
    std::tm utc{};
    gmtime_r(&seconds, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y:%m:%d %H:%M:%S", &utc);
    return text;
}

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
void verifyReadsBack(const std::string& target, const std::string& temporary, int width, int height) {
    auto in = OIIO::ImageInput::open(temporary);
    if (!in)
        throw fileError(target, "write failed (the written file does not read back: " +
                                    reasonOr(OIIO::geterror(), "the image library gave no reason") + ")");
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<float> pixels(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(spec.nchannels));
    const bool ok = spec.width == width && spec.height == height && in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
    in->close();
    if (!ok) throw fileError(target, "write failed (the written file does not read back whole)");
}

// `xstride`: bytes from one pixel to the next in memory, when the file keeps fewer channels than
// memory holds (RGB of RGBA).
void writePixels(const std::string& target, const std::string& temporary, int width, int height, int channels,
                 OIIO::TypeDesc fileType, OIIO::TypeDesc memoryType, const void* pixels, OIIO::stride_t xstride = OIIO::AutoStride) {
    std::unique_ptr<CheckedFileOutput> file;  // outlives `out`, which points at it
    auto out = OIIO::ImageOutput::create(temporary);
    if (!out) throw fileError(target, "cannot write this image format (" + OIIO::geterror() + ")");
    if (out->supports("ioproxy")) {
        file = std::make_unique<CheckedFileOutput>(temporary);
        if (!file->failure().empty()) throw fileError(target, "cannot write (" + file->failure() + ")");
        out->set_ioproxy(file.get());
    }
    OIIO::ImageSpec spec(width, height, channels, fileType);
    if (channels == 4) spec.alpha_channel = 3;
    spec.attribute("DateTime", recordedDateTime());  // identical input, identical bytes
    if (!out->open(temporary, spec))
        throw fileError(target, "cannot write (" + reasonOr(out->geterror(), "the image library gave no reason") + ")");
    if (!out->write_image(memoryType, pixels, xstride)) {
        const std::string reason = file && !file->failure().empty() ? file->failure() : out->geterror();
        out->close();
        throw fileError(target, "write failed (" + reasonOr(reason, "the image library gave no reason") + ")");
    }
    if (!out->close()) {
        const std::string reason = file && !file->failure().empty() ? file->failure() : out->geterror();
        throw fileError(target, "write failed while closing (" + reasonOr(reason, "the image library gave no reason") + ")");
    }
    if (file) {
        const std::string failure = file->finish();
        if (!failure.empty()) throw fileError(target, "write failed (" + failure + ")");
    } else {
        verifyReadsBack(target, temporary, width, height);
    }
}

}  // namespace

bool isFloatFormat(const std::string& path) {
    const std::string ext = lowerExtension(path);
    return ext == ".exr" || ext == ".hdr" || ext == ".pfm";
}

void checkWritableImagePath(const std::string& path) {
    const std::string ext = lowerExtension(path);
    if (ext.empty()) throw fileError(path, "output has no extension; name the format, e.g. .png or .exr");
    auto probe = OIIO::ImageOutput::create(path);
    // OpenImageIO's "null" format discards the pixels: no file would be written.
    if (probe && std::string(probe->format_name()) == "null") probe.reset();
    if (!probe) throw fileError(path, "no image format writes \"" + ext + "\" (try .png, .exr, .tif, .jpg)");
    fs::path folder = fs::path(path).parent_path();
    if (folder.empty()) folder = ".";
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) throw fileError(path, "the folder " + folder.string() + " does not exist");
    if (::access(folder.c_str(), W_OK) != 0) throw fileError(path, "the folder " + folder.string() + " is not writable");
    if (fs::is_directory(path, ec)) throw fileError(path, "is a folder, not an image file");
}

void writeImage(const Image& image, const std::string& path) {
    const std::string ext = lowerExtension(path);
    if (ext == ".hdr") {
        // Radiance HDR holds RGB only, and no negative value (its shared exponent makes one
        // garbage): the colour, with a negative channel written as 0.
        std::vector<float> rgb(image.color.size() * 3);
        for (std::size_t i = 0; i < image.color.size(); ++i)
            for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = std::max(image.color[i][c], 0.0f);
        writeAtomically(path, [&](const std::string& temporary) {
            writePixels(path, temporary, image.width, image.height, 3, OIIO::TypeDesc::FLOAT, OIIO::TypeDesc::FLOAT, rgb.data());
        });
        return;
    }
    if (isFloatFormat(path)) {
        // EXR keeps the alpha (coverage); PFM holds RGB only: the first three floats of each pixel.
        const int channels = ext == ".exr" ? 4 : 3;
        writeAtomically(path, [&](const std::string& temporary) {
            writePixels(path, temporary, image.width, image.height, channels, OIIO::TypeDesc::FLOAT, OIIO::TypeDesc::FLOAT,
                        image.color.data(), OIIO::stride_t(sizeof(glm::vec4)));
        });
        return;
    }
    writeImage(toImage8(image, 3), path);
}

void writeImage(const Image8& image, const std::string& path) {
    // A float format gets what a render writes there (float RGBA in .exr, alpha 1), not OpenImageIO's
    // conversion of 8-bit data (half-float EXR), so the two back ends' files compare like for like.
    if (isFloatFormat(path)) {
        writeImage(toImage(image), path);
        return;
    }
    writeAtomically(path, [&](const std::string& temporary) {
        writePixels(path, temporary, image.width, image.height, image.channels, OIIO::TypeDesc::UINT8, OIIO::TypeDesc::UINT8,
                    image.pixels.data());
    });
}

Image8 readImage8(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw fileError(path, "cannot read image (" + OIIO::geterror() + ")");
    const OIIO::ImageSpec& spec = in->spec();
    Image8 image;
    image.width = spec.width;
    image.height = spec.height;
    image.channels = spec.nchannels;
    image.pixels.resize(std::size_t(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, image.pixels.data())) throw fileError(path, "cannot read image (" + in->geterror() + ")");
    in->close();
    return image;
}

}  // namespace celray
