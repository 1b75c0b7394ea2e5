// report.html in a real browser: headless Chromium opens it from disk and its inlined images load.
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/image_file.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

struct Output {
    int exitCode = -1;
    std::string text;
};

// stdout only: the tools' stderr chatter (Chromium's) is not part of what the tests read.
Output run(const std::string& command) {
    const Outcome outcome = runShell(command + " 2>/dev/null", 120.0);
    return {outcome.exitCode, outcome.output};
}

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// No network, no first-run work, a profile of its own that the TempDir removes.
std::string chromium(const TempDir& profile) {
    return "timeout -s KILL 90 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
           "--disable-background-networking --disable-component-update --disable-sync --user-data-dir=" +
           profile.path() + " ";
}

class ReportHtml : public ::testing::Test {
protected:
    // One report for all cases; a failure here fails each case (with the reason) rather than skipping it.
    static void SetUpTestSuite() {
        report = new TempDir();
        if (run("command -v chromium").exitCode != 0) {
            setupError = "chromium is not installed (setup.sh installs it)";
            return;
        }
        const Outcome r = runCelray("compare " + sourceDir() + "/scenes/default.json --size 640x360 -o " + report->path());
        if (r.exitCode != 0) setupError = "celray compare failed: " + r.output;
    }
    static void TearDownTestSuite() {
        delete report;
        report = nullptr;
    }
    void SetUp() override { ASSERT_TRUE(setupError.empty()) << setupError; }
    static TempDir* report;
    static std::string setupError;
};
TempDir* ReportHtml::report = nullptr;
std::string ReportHtml::setupError;

}  // namespace

TEST_F(ReportHtml, IsSelfContained) {
    const std::string html = readText(report->file("report.html"));
    EXPECT_EQ(html.find("<script"), std::string::npos);
    EXPECT_EQ(html.find("http://"), std::string::npos);
    EXPECT_EQ(html.find("https://"), std::string::npos);
    std::size_t images = 0;
    for (std::size_t p = 0; (p = html.find("src=\"data:image/png;base64,", p)) != std::string::npos; ++p) ++images;
    EXPECT_EQ(images, 3u);
    for (const char* text : {"coverage IoU", "silhouette-line IoU", "PSNR", "Band confusion", "unexplained", "band boundary"})
        EXPECT_NE(html.find(text), std::string::npos) << text;
}

TEST_F(ReportHtml, ChromiumDecodesEveryInlinedImage) {
    // A copy of the page with a script that, once everything has loaded, writes each image's decoded
    // size into the DOM; --dump-dom prints the DOM after the load event.
    std::string html = readText(report->file("report.html"));
    const std::string probe =
        "<script>window.addEventListener('load', function () { var out = [];"
        " document.querySelectorAll('img').forEach(function (img) { out.push(img.naturalWidth + 'x' + img.naturalHeight); });"
        " var pre = document.createElement('pre'); pre.id = 'probe'; pre.textContent = 'IMAGES ' + out.join(' ') + ' END';"
        " document.body.appendChild(pre); });</script>\n";
    const auto end = html.rfind("</body>");
    ASSERT_NE(end, std::string::npos);
    html.insert(end, probe);
    writeText(report->file("probe.html"), html);

    TempDir profile;
    const Output out = run(chromium(profile) + "--virtual-time-budget=10000 --dump-dom file://" + report->file("probe.html"));
    ASSERT_EQ(out.exitCode, 0) << out.text.substr(0, 2000);
    // The element the script added (the script's own text holds the words too).
    const std::string marker = "<pre id=\"probe\">";
    const auto at = out.text.find(marker);
    ASSERT_NE(at, std::string::npos) << "the load handler did not run: " << out.text.substr(0, 2000);
    const auto begin = at + marker.size();
    EXPECT_EQ(out.text.substr(begin, out.text.find(" END", begin) - begin), "IMAGES 640x360 640x360 640x360");
}

TEST_F(ReportHtml, AScreenshotOfTheUntouchedPageShowsThePictures) {
    TempDir profile;
    const std::string shot = profile.file("shot.png");
    const Output out = run(chromium(profile) + "--window-size=1400,900 --hide-scrollbars --screenshot=" + shot + " file://" +
                           report->file("report.html"));
    ASSERT_EQ(out.exitCode, 0) << out.text;
    const Image8 image = readImage8(shot);
    ASSERT_GT(image.width, 0);
    // The scene's sky, (0.82, 0.86, 0.92) -> (209, 219, 235), is on no part of the page but the
    // raster and traced pictures; the diff dims it to a quarter.
    std::size_t sky = 0, dimmedSky = 0;
    auto near = [](const std::uint8_t* p, int r, int g, int b) {
        return std::abs(p[0] - r) <= 6 && std::abs(p[1] - g) <= 6 && std::abs(p[2] - b) <= 6;
    };
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            sky += near(p, 209, 219, 235);
            dimmedSky += near(p, 52, 54, 58);
        }
    EXPECT_GT(sky, 2u * 20000u) << "the raster and traced images are not on the screenshot";
    EXPECT_GT(dimmedSky, 20000u) << "the diff image is not on the screenshot";
}
