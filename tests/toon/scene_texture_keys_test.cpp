// The material keys "texture", "textureWrap" and "textureFilter": paths relative to the scene file, the wrap
// modes one for both directions or [s, t], and strict errors naming the key.
#include <gtest/gtest.h>

#include <celray/error.hpp>
#include <celray/scene_file.hpp>

using namespace celray;

namespace {

std::string sceneWith(const std::string& material) {
    return R"({"objects": [{"mesh": "box.obj", "material": )" + material + "}]}";
}

Material materialOf(const std::string& material, const std::string& source = "/scenes/demo/scene.json") {
    return parseSceneDescription(sceneWith(material), source).scene.objects[0].material;
}

std::string errorOf(const std::string& material) {
    try {
        parseSceneDescription(sceneWith(material), "scene.json");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(SceneTextureKeys, TexturePathIsRelativeToTheSceneFile) {
    const Material m = materialOf(R"({"texture": "textures/wood.png"})");
    EXPECT_EQ(m.diffuseTexture.path, "/scenes/demo/textures/wood.png");
    EXPECT_EQ(m.diffuseTexture.wrapS, TextureWrap::Repeat);
    EXPECT_EQ(m.diffuseTexture.wrapT, TextureWrap::Repeat);
    EXPECT_EQ(materialOf(R"({"texture": "/abs/t.png"})").diffuseTexture.path, "/abs/t.png");
    EXPECT_EQ(materialOf(R"({"texture": "../t.png"})").diffuseTexture.path, "/scenes/t.png");
    EXPECT_TRUE(materialOf(R"({"diffuseColor": [1, 1, 1]})").diffuseTexture.empty());
}

TEST(SceneTextureKeys, WrapModes) {
    const Material one = materialOf(R"({"texture": "t.png", "textureWrap": "mirror"})");
    EXPECT_EQ(one.diffuseTexture.wrapS, TextureWrap::Mirror);
    EXPECT_EQ(one.diffuseTexture.wrapT, TextureWrap::Mirror);
    const Material two = materialOf(R"({"texture": "t.png", "textureWrap": ["clamp", "repeat"]})");
    EXPECT_EQ(two.diffuseTexture.wrapS, TextureWrap::Clamp);
    EXPECT_EQ(two.diffuseTexture.wrapT, TextureWrap::Repeat);
}

TEST(SceneTextureKeys, SlotMaterialsTakeTexturesToo) {
    const auto d = parseSceneDescription(
        R"({"objects": [{"mesh": "m.obj", "materials": [{"texture": "a.png"}, {"diffuseColor": [1, 0, 0]}]}]})", "/s/scene.json");
    EXPECT_EQ(d.scene.objects[0].materials[0].diffuseTexture.path, "/s/a.png");
    EXPECT_TRUE(d.scene.objects[0].materials[1].diffuseTexture.empty());
}

TEST(SceneTextureKeys, BadValuesNameTheKey) {
    EXPECT_NE(errorOf(R"({"texture": 3})").find("objects[0].material.texture"), std::string::npos);
    EXPECT_NE(errorOf(R"({"texture": ""})").find("objects[0].material.texture"), std::string::npos);
    EXPECT_NE(errorOf(R"({"texture": "t.png", "textureWrap": "wrap"})").find("objects[0].material.textureWrap"), std::string::npos);
    EXPECT_NE(errorOf(R"({"texture": "t.png", "textureWrap": ["clamp"]})").find("textureWrap"), std::string::npos);
    EXPECT_NE(errorOf(R"({"texture": "t.png", "textureWrap": ["clamp", 1]})").find("textureWrap"), std::string::npos);
    EXPECT_NE(errorOf(R"({"textureWrap": "clamp"})").find("needs \"texture\""), std::string::npos);
    EXPECT_NE(errorOf(R"({"texture": "t.png", "textureMode": "x"})").find("unknown key"), std::string::npos);
    EXPECT_EQ(errorOf(R"({"texture": "t.png", "textureWrap": "clamp"})"), "");
}

TEST(SceneTextureKeys, FilterTrilinearByDefaultAnisotropicOnRequest) {
    EXPECT_EQ(materialOf(R"({"texture": "t.png"})").diffuseTexture.filter, TextureFilter::Trilinear);
    EXPECT_EQ(materialOf(R"({"texture": "t.png", "textureFilter": "trilinear"})").diffuseTexture.filter, TextureFilter::Trilinear);
    const TextureRef a = materialOf(R"({"texture": "t.png", "textureFilter": "anisotropic"})").diffuseTexture;
    EXPECT_EQ(a.filter, TextureFilter::Anisotropic);
    EXPECT_EQ(a.maxAnisotropy, 16);
    EXPECT_EQ(materialOf(R"({"texture": "t.png", "textureFilter": "anisotropic", "textureMaxAnisotropy": 4})").diffuseTexture.maxAnisotropy, 4);
}

TEST(SceneTextureKeys, BadFilterValuesNameTheKey) {
    EXPECT_NE(errorOf(R"({"texture": "t.png", "textureFilter": "bilinear"})").find("objects[0].material.textureFilter: expected \"trilinear\" or \"anisotropic\""),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"texture": "t.png", "textureFilter": 2})").find("textureFilter"), std::string::npos);
    EXPECT_NE(errorOf(R"({"texture": "t.png", "textureMaxAnisotropy": 4})").find("needs \"textureFilter\": \"anisotropic\""), std::string::npos);
    for (const char* bad : {"0", "17", "2.5", "\"8\""})
        EXPECT_NE(errorOf(std::string(R"({"texture": "t.png", "textureFilter": "anisotropic", "textureMaxAnisotropy": )") + bad + "}")
                      .find("textureMaxAnisotropy"),
                  std::string::npos)
            << bad;
    EXPECT_NE(errorOf(R"({"textureFilter": "anisotropic"})").find("needs \"texture\""), std::string::npos);
}
