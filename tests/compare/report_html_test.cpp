// report.html in a real browser: headless Chromium opens it from disk, its inlined images (the
// unexplained pixels' crops too) load, and its A/B view swaps raster and trace on a click.
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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
    // And a failing one: another scene traced, so most pixels are unexplained.
    static void SetUpTestSuite() {
        report = new TempDir();
        failing = new TempDir();
        if (run("command -v chromium").exitCode != 0) {
            setupError = "chromium is not installed (setup.sh installs it)";
            return;
        }
        const Outcome r = runCelray("compare " + sourceDir() + "/scenes/default.json --size 640x360 -o " + report->path());
        if (r.exitCode != 0) setupError = "celray compare failed: " + r.output;
        const Outcome f = runCelray("compare " + sourceDir() + "/scenes/default.json --size 320x180 --trace-scene " + sourceDir() +
                                    "/scenes/many_objects.json -o " + failing->path());
        if (f.exitCode != 1) setupError = "celray compare of two scenes should fail: " + f.output;
    }
    static void TearDownTestSuite() {
        delete report;
        delete failing;
        report = failing = nullptr;
    }
    void SetUp() override { ASSERT_TRUE(setupError.empty()) << setupError; }
    static TempDir* report;
    static TempDir* failing;
    static std::string setupError;
};
TempDir* ReportHtml::report = nullptr;
TempDir* ReportHtml::failing = nullptr;
std::string ReportHtml::setupError;

std::size_t occurrences(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = 0; (p = text.find(what, p)) != std::string::npos; p += what.size()) ++n;
    return n;
}

// Runs the page with a script appended that, after the load event, writes `body` (a function
// returning a string) into <pre id="probe">; returns that text.
std::string runInChromium(const TempDir& folder, const std::string& body) {
    std::string html = readText(folder.file("report.html"));
    const std::string probe = "<script>window.addEventListener('load', function () { var pre = document.createElement('pre');"
                              " pre.id = 'probe'; pre.textContent = 'BEGIN ' + (function () {" + body +
                              "})() + ' END'; document.body.appendChild(pre); });</script>\n";
    const auto end = html.rfind("</body>");
    if (end == std::string::npos) return "no </body>";
    html.insert(end, probe);
    writeText(folder.file("probe.html"), html);
    TempDir profile;
    const Output out = run(chromium(profile) + "--virtual-time-budget=10000 --dump-dom file://" + folder.file("probe.html"));
    if (out.exitCode != 0) return "chromium failed: " + out.text.substr(0, 2000);
    // The element the script added (the script's own text holds the words too).
    const std::string marker = "<pre id=\"probe\">BEGIN ";
    const auto at = out.text.find(marker);
    if (at == std::string::npos) return "the load handler did not run: " + out.text.substr(0, 2000);
    const auto begin = at + marker.size();
    return out.text.substr(begin, out.text.find(" END", begin) - begin);
}

// Each <img>'s decoded size, in document order.
const char* const kImageSizes =
    "var out = []; document.querySelectorAll('img').forEach(function (img) {"
    " out.push(img.naturalWidth + 'x' + img.naturalHeight); }); return out.join(' ');";

}  // namespace

TEST_F(ReportHtml, IsSelfContained) {
    for (const TempDir* folder : {report, failing}) {
        const std::string html = readText(folder->file("report.html"));
        // One inline script (the A/B toggle), nothing it or anything else loads.
        EXPECT_EQ(occurrences(html, "<script"), 1u);
        EXPECT_EQ(occurrences(html, "<script>"), 1u);
        EXPECT_EQ(html.find("http://"), std::string::npos);
        EXPECT_EQ(html.find("https://"), std::string::npos);
        EXPECT_EQ(html.find("fetch("), std::string::npos);
        EXPECT_EQ(html.find("XMLHttpRequest"), std::string::npos);
        for (const char* text : {"coverage IoU", "silhouette-line IoU", "PSNR", "Band confusion", "unexplained", "band boundary",
                                 "depth precision", "A/B", "id=\"ab-image\"", "Unexplained pixels"})
            EXPECT_NE(html.find(text), std::string::npos) << text;
    }
    // raster, trace, diff; the failing page adds raster | trace | difference crops of the first 24
    // unexplained pixels and says how many more there are.
    const std::string passing = readText(report->file("report.html"));
    EXPECT_EQ(occurrences(passing, "src=\"data:image/png;base64,"), 3u);
    EXPECT_NE(passing.find("<p>None.</p>"), std::string::npos);
    const std::string html = readText(failing->file("report.html"));
    EXPECT_EQ(occurrences(html, "src=\"data:image/png;base64,"), 3u + 3u * 24u);
    EXPECT_EQ(occurrences(html, "<img class=\"crop\""), 3u * 24u);
    std::ifstream in(failing->file("report.json"));
    const nlohmann::json json = nlohmann::json::parse(in);
    const std::size_t count = json["unexplainedPixels"]["count"].get<std::size_t>();
    ASSERT_GT(count, 24u);
    EXPECT_NE(html.find("and " + std::to_string(count - 24) + " more, not shown here."), std::string::npos);
}

TEST_F(ReportHtml, ReportJsonListsTheUnexplainedPixelsWhereDiffPngIsRed) {
    std::ifstream in(failing->file("report.json"));
    const nlohmann::json json = nlohmann::json::parse(in);
    const nlohmann::json& list = json["unexplainedPixels"];
    const std::size_t count = list["count"].get<std::size_t>();
    EXPECT_EQ(count, json["classes"]["unexplained"].get<std::size_t>());
    EXPECT_EQ(count, json["unexplained"].get<std::size_t>());
    ASSERT_GT(count, 1000u);  // most of the picture: the list stops at 1000
    ASSERT_EQ(list["pixels"].size(), 1000u);
    const Image8 diff = readImage8(failing->file("diff.png"));
    int lastX = -1, lastY = -1;
    for (const nlohmann::json& pixel : list["pixels"]) {
        const int x = pixel[0].get<int>(), y = pixel[1].get<int>();
        ASSERT_TRUE(x >= 0 && y >= 0 && x < diff.width && y < diff.height) << x << ", " << y;
        EXPECT_TRUE(y > lastY || (y == lastY && x > lastX)) << "not in row order at " << x << ", " << y;
        lastX = x;
        lastY = y;
        // y from the top: the pixel in the file is the unexplained red.
        const std::uint8_t* p = diff.at(x, y);
        EXPECT_TRUE(p[0] == 255 && p[1] == 0 && p[2] == 0) << x << ", " << y;
    }
    // In the passing report the list is there and empty.
    std::ifstream passing(report->file("report.json"));
    const nlohmann::json ok = nlohmann::json::parse(passing);
    EXPECT_EQ(ok["unexplainedPixels"]["count"].get<int>(), 0);
    EXPECT_TRUE(ok["unexplainedPixels"]["pixels"].empty());
}

TEST_F(ReportHtml, ChromiumDecodesEveryInlinedImage) {
    // raster, trace, diff and the A/B view (which shows the raster first).
    EXPECT_EQ(runInChromium(*report, kImageSizes), "640x360 640x360 640x360 640x360");
    std::string expected = "320x180 320x180 320x180 320x180";
    for (int crop = 0; crop < 3 * 24; ++crop) expected += " 128x128";
    EXPECT_EQ(runInChromium(*failing, kImageSizes), expected);
}

TEST_F(ReportHtml, ClickingTheABViewSwapsRasterAndTrace) {
    // After each click: the label, and which figure's picture the A/B view shows.
    const char* const script =
        "var img = document.getElementById('ab-image'), label = document.getElementById('ab-label');"
        " var raster = document.getElementById('image-raster').src, trace = document.getElementById('image-trace').src;"
        " function state() { return label.textContent + '=' + (img.src === raster ? 'R' : img.src === trace ? 'T' : '?'); }"
        " var out = [state()]; img.click(); out.push(state()); img.click(); out.push(state());"
        " img.dispatchEvent(new KeyboardEvent('keydown', {key: 'Enter'})); out.push(state());"
        " return out.join(' ') + (raster === trace ? ' SAME' : '');";
    EXPECT_EQ(runInChromium(*report, script), "raster=R trace=T raster=R trace=T");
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
