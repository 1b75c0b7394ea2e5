// Input quoted in a message cannot break the one-line error or reach the terminal as control
// sequences: a newline in a path, escape sequences in a mesh file, a NUL in a scene string, a key or
// path of megabytes. celray::printable / celray::echoed are checked on their own, then through the
// command line as a user meets them.
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/process.hpp"
#include "tests/support/test_support.hpp"
#include <celray/error.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

// A message as the terminal gets it: one line, and no byte that a terminal takes as a control.
void expectOneSafeLine(const Outcome& r, const std::string& what) {
    EXPECT_EQ(r.exitCode, 1) << what << ": " << r.output;
    ASSERT_FALSE(r.output.empty()) << what;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << what << ": " << r.output;
    EXPECT_EQ(r.output.back(), '\n') << what;
    for (std::size_t i = 0; i + 1 < r.output.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(r.output[i]);
        EXPECT_FALSE(c < 0x20 || c == 0x7F) << what << ": control byte " << int(c) << " at " << i;
    }
    EXPECT_EQ(r.output.rfind("celray: ", 0), 0u) << what;
}

Outcome runInBackground(const std::vector<std::string>& arguments) {
    Background celray(arguments);
    Outcome r;
    EXPECT_TRUE(celray.wait(60, r));
    return r;
}

}  // namespace

TEST(EchoedInput, ControlCharactersAreEscapedAndValidUtf8Kept) {
    EXPECT_EQ(printable("a\nb\rc\td"), "a\\nb\\rc\\td");
    EXPECT_EQ(printable(std::string("a\0b", 3)), "a\\0b");
    EXPECT_EQ(printable("\x1b]0;title\x07\x1b[2J"), "\\x1b]0;title\\x07\\x1b[2J");
    EXPECT_EQ(printable("\x7f"), "\\x7f");
    EXPECT_EQ(printable("\xc2\x9b"), "\\xc2\\x9b") << "C1 control (CSI) in UTF-8";
    EXPECT_EQ(printable("\x9b"), "\\x9b") << "a lone byte that is not UTF-8";
    EXPECT_EQ(printable("\xe2\x82"), "\\xe2\\x82") << "a cut sequence";
    EXPECT_EQ(printable("\xc0\xaf"), "\\xc0\\xaf") << "an overlong form";
    EXPECT_EQ(printable("caf\xc3\xa9 \xe2\x9c\x93 \xf0\x9f\x99\x82"), "caf\xc3\xa9 \xe2\x9c\x93 \xf0\x9f\x99\x82");
}

TEST(EchoedInput, LongInputIsCutAtACharacterWithAnEllipsis) {
    EXPECT_EQ(echoed(std::string(kEchoedCharacters, 'a')), std::string(kEchoedCharacters, 'a'));
    EXPECT_EQ(echoed(std::string(kEchoedCharacters + 1, 'a')), std::string(kEchoedCharacters, 'a') + "\xE2\x80\xA6");
    // Counted in characters, so a multi-byte one is never split.
    std::string accents;
    for (std::size_t i = 0; i < kEchoedCharacters + 5; ++i) accents += "\xc3\xa9";
    EXPECT_EQ(echoed(accents), accents.substr(0, 2 * kEchoedCharacters) + "\xE2\x80\xA6");
    EXPECT_EQ(echoed(std::string(5'000'000, 'k')).size(), kEchoedCharacters + 3);
    EXPECT_EQ(fileError("a\nb", "what").what(), std::string("a\\nb: what"));
}

TEST(EchoedInput, ANewlineInAPathCannotForgeASecondLine) {
    TempDir dir;
    const std::string scene = dir.file("a\ncelray: forged \x1b[31mred.json");
    const Outcome r = runInBackground({"render", scene, "-o", dir.file("out.png")});
    expectOneSafeLine(r, "newline path");
    EXPECT_NE(r.output.find("a\\ncelray: forged \\x1b[31mred.json"), std::string::npos) << r.output;
}

TEST(EchoedInput, EscapeSequencesInAMeshFileNeverReachTheTerminal) {
    TempDir dir;
    // A PLY header whose element name is an OSC (window title) and a clear-screen sequence, with a
    // count the reader refuses, so the refusal quotes the name.
    const std::string mesh = dir.file("title.ply");
    writeText(mesh, "ply\nformat ascii 1.0\nelement \x1b]0;TITLE\x07\x1b[2J 99999999999999\nend_header\n");
    const Outcome r = runInBackground({"render", mesh, "-o", dir.file("out.png")});
    expectOneSafeLine(r, "PLY element name");
    EXPECT_NE(r.output.find("\\x1b]0;TITLE\\x07\\x1b[2J"), std::string::npos) << r.output;
}

TEST(EchoedInput, ANulInASceneStringIsRefusedWholeAndNamed) {
    TempDir dir;
    writeText(dir.file("a"), "not a mesh, and not the file the scene names");
    const std::string scene = dir.file("scene.json");
    writeText(scene, R"({"objects": [{"mesh": "a\u0000b.obj"}]})");
    const Outcome r = runInBackground({"render", scene, "-o", dir.file("out.png")});
    expectOneSafeLine(r, "NUL");
    EXPECT_EQ(r.output, "celray: " + scene + ": objects[0].mesh: contains a NUL character (\\u0000)\n");
}

TEST(EchoedInput, AHugeKeyOrPathIsQuotedCut) {
    TempDir dir;
    const std::string key(5'000'000, 'k');
    const std::string scene = dir.file("key.json");
    writeText(scene, R"({"objects": [{"mesh": "m.obj"}], ")" + key + R"(": 1})");
    Outcome r = runInBackground({"render", scene, "-o", dir.file("out.png")});
    expectOneSafeLine(r, "5 MB key");
    EXPECT_LT(r.output.size(), 1000u) << r.output.substr(0, 300);
    EXPECT_NE(r.output.find(std::string(kEchoedCharacters, 'k') + "\xE2\x80\xA6"), std::string::npos) << r.output.substr(0, 300);

    const std::string path(10'000'000, 'p');
    const std::string pathScene = dir.file("path.json");
    writeText(pathScene, R"({"objects": [{"mesh": ")" + path + R"(.obj"}]})");
    r = runInBackground({"render", pathScene, "-o", dir.file("out.png")});
    expectOneSafeLine(r, "10 MB path");
    EXPECT_LT(r.output.size(), 1000u) << r.output.substr(0, 300);
    EXPECT_NE(r.output.find("\xE2\x80\xA6"), std::string::npos) << r.output.substr(0, 300);
}
