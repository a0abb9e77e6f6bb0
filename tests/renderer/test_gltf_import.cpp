// glTF import features, on small files each test writes itself.
#include "facet/error.hpp"
#include "facet/renderer/gltf_loader.hpp"
#include "gltf_test_files.hpp"
#include "temp_dir.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>

using namespace facet;
using namespace facet::renderer;

namespace {

std::filesystem::path write(const test::TempDir& dir, const std::string& name, const std::string& json,
                            const test::Bytes& bin = {}) {
    if (!bin.data.empty()) {
        std::ofstream out(dir.path / (name + ".bin"), std::ios::binary);
        out.write(reinterpret_cast<const char*>(bin.data.data()),
                  static_cast<std::streamsize>(bin.data.size()));
    }
    const std::filesystem::path file = dir.path / (name + ".gltf");
    std::ofstream(file) << json;
    return file;
}

// One triangle: positions (float) interleaved with UVs (normalised ushort), colours (normalised ubyte),
// indices.
test::Bytes triangleBytes() {
    test::Bytes b;
    const float p[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const uint16_t uv[3][2] = {{0, 0}, {65535, 0}, {0, 32768}};
    for (int i = 0; i < 3; ++i) { // 12 bytes position + 4 bytes uv: stride 16
        for (float c : p[i]) b.put(c);
        b.put(uv[i][0]).put(uv[i][1]);
    }
    const uint8_t color[3][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 128}};
    for (const auto& c : color)
        for (uint8_t v : c) b.put(v);                                // offset 48
    for (uint8_t i : {uint8_t(0), uint8_t(1), uint8_t(2)}) b.put(i); // offset 60
    b.put(uint8_t(0));
    return b;
}

const char* kTriangleJson = R"({
  "asset": {"version": "2.0"},
  "buffers": [{"uri": "NAME.bin", "byteLength": 64}],
  "bufferViews": [
    {"buffer": 0, "byteOffset": 0, "byteLength": 48, "byteStride": 16},
    {"buffer": 0, "byteOffset": 48, "byteLength": 12},
    {"buffer": 0, "byteOffset": 60, "byteLength": 3}],
  "accessors": [
    {"bufferView": 0, "byteOffset": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]},
    {"bufferView": 0, "byteOffset": 12, "componentType": 5123, "normalized": true, "count": 3, "type": "VEC2"},
    {"bufferView": 1, "componentType": 5121, "normalized": true, "count": 3, "type": "VEC4"},
    {"bufferView": 2, "componentType": 5121, "count": 3, "type": "SCALAR"}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1, "COLOR_0": 2}, "indices": 3}]}],
  "nodes": [{"mesh": 0}],
  "scenes": [{"nodes": [0]}],
  "scene": 0
})";

std::string triangleJson(const std::string& name) {
    std::string json = kTriangleJson;
    json.replace(json.find("NAME"), 4, name);
    return json;
}

// Replaces the one occurrence of `from` in `text`.
void substitute(std::string& text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
}

} // namespace

TEST_CASE("interleaved, normalised and small-integer accessors decode as the spec says", "[gltf]") {
    test::TempDir dir("gltf-test");
    const GltfLoadResult r = loadGltf(write(dir, "triangle", triangleJson("triangle"), triangleBytes()));
    REQUIRE(r.scene.meshes.size() == 1);
    const Primitive& p = r.scene.meshes[0].primitives.at(0);
    // No NORMAL: flat normals, one vertex per corner.
    REQUIRE(p.positions.size() == 3);
    CHECK(p.positions[1] == glm::vec3(1, 0, 0));
    CHECK(p.uv0[1].x == 1.0f);
    CHECK(p.uv0[2].y == Approx(32768.0f / 65535.0f));
    CHECK(p.colors[2].a == Approx(128.0f / 255.0f));
    CHECK(p.indices == std::vector<uint32_t>{0, 1, 2});
    for (const glm::vec3& n : p.normals) CHECK(n == glm::vec3(0, 0, 1));
    CHECK(r.scene.worldBounds().max == glm::vec3(1, 1, 0));
}

TEST_CASE("32-bit indices are read exactly, beyond what a float holds", "[gltf]") {
    test::TempDir dir("gltf-test");
    test::Bytes bin;
    for (float c : {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f}) bin.put(c);
    for (uint32_t i : {0u, 1u, 16777217u}) bin.put(i); // 2^24 + 1: a float rounds it to 2^24
    const std::string json = R"({
  "asset": {"version": "2.0"},
  "buffers": [{"uri": "big-index.bin", "byteLength": 48}],
  "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 12}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]},
    {"bufferView": 1, "componentType": 5125, "count": 3, "type": "SCALAR"}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
  "nodes": [{"mesh": 0}]
})";
    CHECK(test::gltfError(write(dir, "big-index", json, bin))
              .find("index 16777217 is out of range for 3 vertices") != std::string::npos);
}

TEST_CASE("KHR_materials_variants maps each variant to a material, and unknown names are errors", "[gltf]") {
    test::TempDir dir("gltf-test");
    std::string json = triangleJson("variants");
    substitute(json, R"("indices": 3}]}])",
               R"("indices": 3, "material": 0, "extensions": {"KHR_materials_variants": {"mappings": [
                   {"material": 1, "variants": [0]}, {"material": 2, "variants": [1, 2]}]}}}]}],
  "materials": [{"name": "plain"}, {"name": "red"}, {"name": "blue"}],
  "extensionsUsed": ["KHR_materials_variants"],
  "extensions": {"KHR_materials_variants": {"variants": [{"name": "red"}, {"name": "blue"}, {"name": "navy"}]}})");
    GltfLoadResult r = loadGltf(write(dir, "variants", json, triangleBytes()));
    CHECK(r.warnings.empty());
    Scene& scene = r.scene;
    CHECK(scene.materialVariants == std::vector<std::string>{"red", "blue", "navy"});
    Primitive& p = scene.meshes[0].primitives[0];
    CHECK(p.material == 0);
    selectMaterialVariant(scene, "navy");
    CHECK(p.material == 2);
    selectMaterialVariant(scene, "red");
    CHECK(p.material == 1);
    selectMaterialVariant(scene, "");
    CHECK(p.material == 0);
    try {
        selectMaterialVariant(scene, "green");
        FAIL("an unknown variant was accepted");
    } catch (const Error& e) {
        CHECK(std::string(e.what()) == "no material variant 'green'; the scene has 'red', 'blue', 'navy'");
    }
    std::string wrong = json;
    substitute(wrong, R"("variants": [1, 2])", R"("variants": [1, 7])");
    const std::filesystem::path file = write(dir, "wrong-variant", wrong, triangleBytes());
    CHECK(test::gltfError(file) ==
          file.string() +
              ": mesh 0 primitive 0 KHR_materials_variants mapping 1 names variant 7 (the file has 3)");
}

TEST_CASE("texture coordinate sets beyond TEXCOORD_1 are carried by the renderer's two UV streams",
          "[gltf]") {
    // TEXCOORD_2 reads the positions' x and y (distinct from TEXCOORD_0's normalised shorts). A material
    // reading sets 0 and 2 (the latter through KHR_texture_transform's texCoord) gets stream 1 for set 2.
    test::TempDir dir("gltf-test");
    test::writePixelPng(dir.path / "pixel.png");
    const std::string images = R"(, "textures": [{"source": 0}], "images": [{"uri": "pixel.png"}])";
    auto file = [&](const std::string& name, const std::string& materials,
                    const std::string& primitiveExtra) {
        std::string json = triangleJson(name);
        substitute(json, R"({"bufferView": 2, "componentType": 5121, "count": 3, "type": "SCALAR"}])",
                   R"({"bufferView": 2, "componentType": 5121, "count": 3, "type": "SCALAR"},
                      {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC2"}])");
        substitute(
            json, R"("TEXCOORD_0": 1, "COLOR_0": 2}, "indices": 3})",
            R"("TEXCOORD_0": 1, "TEXCOORD_1": 1, "TEXCOORD_2": 4, "COLOR_0": 2}, "indices": 3, "material": 0)" +
                primitiveExtra + "}");
        substitute(json, R"("scene": 0)", R"("scene": 0, "materials": [)" + materials + "]" + images);
        return write(dir, name, json, triangleBytes());
    };
    const std::string zeroAndTwo = R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}},
        "emissiveTexture": {"index": 0, "extensions": {"KHR_texture_transform": {"texCoord": 2}}}})";
    const Scene s = loadGltf(file("sets", zeroAndTwo, "")).scene;
    CHECK(s.materials[0].baseColor.texCoord == 0);
    CHECK(s.materials[0].emissive.texCoord == 1);
    const Primitive& p = s.meshes[0].primitives[0];
    CHECK(p.uv1 == std::vector<glm::vec2>{{0, 0}, {1, 0}, {0, 1}});
    REQUIRE(p.uv0.size() == 3);
    CHECK(p.uv0[2].y == Approx(32768.0 / 65535.0));
    // Three sets in one material, or two materials of one primitive wanting different sets in one stream.
    const std::filesystem::path three =
        file("three", R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
        "metallicRoughnessTexture": {"index": 0, "texCoord": 1}}, "emissiveTexture": {"index": 0, "texCoord": 2}})",
             "");
    CHECK(test::gltfError(three) ==
          three.string() +
              ": material 0 reads texture coordinate sets 0, 1, 2: the renderer gives a material two");
    const std::filesystem::path clash = file(
        "clash", zeroAndTwo + R"(, {"emissiveTexture": {"index": 0, "texCoord": 1}})",
        R"(, "extensions": {"KHR_materials_variants": {"mappings": [{"material": 1, "variants": [0]}]}})");
    std::string withVariants;
    {
        std::ifstream in(clash);
        withVariants.assign(std::istreambuf_iterator<char>(in), {});
    }
    substitute(withVariants, R"("scene": 0,)",
               R"("scene": 0, "extensionsUsed": ["KHR_materials_variants"],
                  "extensions": {"KHR_materials_variants": {"variants": [{"name": "other"}]}},)");
    std::ofstream(clash) << withVariants;
    CHECK(test::gltfError(clash) ==
          clash.string() + ": mesh 0 primitive 0: its materials read both TEXCOORD_2 and TEXCOORD_1 "
                           "through UV stream 1 (the renderer gives a primitive two streams)");
}

TEST_CASE("a buffer URI that names a folder is an error, not a read of 2^63 bytes", "[gltf][errors]") {
    test::TempDir dir("gltf-test");
    // tinygltf's reader takes a folder's size as -1. "%00" percent-decodes to a NUL, which ends the path at
    // the model's own folder (the fuzzer's "%ormals..." did the same).
    for (const char* uri : {".", "%00"}) {
        INFO(uri);
        std::string json = triangleJson("folder");
        substitute(json, "folder.bin", uri);
        const std::filesystem::path file = write(dir, "folder", json);
        const std::string message = test::gltfError(file);
        CHECK(message.rfind(file.string() + ": ", 0) == 0);
        CHECK(message.find("not a regular file") != std::string::npos);
    }
}

TEST_CASE("a data URI buffer loads like an external one", "[gltf]") {
    test::TempDir dir("gltf-test");
    const test::Bytes bin = triangleBytes();
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string base64;
    for (size_t i = 0; i < bin.data.size(); i += 3) {
        const uint32_t v = uint32_t(bin.data[i]) << 16 |
                           uint32_t(i + 1 < bin.data.size() ? bin.data[i + 1] : 0) << 8 |
                           uint32_t(i + 2 < bin.data.size() ? bin.data[i + 2] : 0);
        base64 += table[v >> 18 & 63];
        base64 += table[v >> 12 & 63];
        base64 += i + 1 < bin.data.size() ? table[v >> 6 & 63] : '=';
        base64 += i + 2 < bin.data.size() ? table[v & 63] : '=';
    }
    std::string json = triangleJson("unused");
    json.replace(json.find("unused.bin"), 10, "data:application/octet-stream;base64," + base64);
    const GltfLoadResult embedded = loadGltf(write(dir, "embedded", json));
    const GltfLoadResult external = loadGltf(write(dir, "external", triangleJson("external"), bin));
    CHECK(embedded.scene.meshes[0].primitives[0].positions ==
          external.scene.meshes[0].primitives[0].positions);
    CHECK(embedded.scene.meshes[0].primitives[0].colors == external.scene.meshes[0].primitives[0].colors);
}

TEST_CASE("sparse accessors replace the listed elements", "[gltf]") {
    test::TempDir dir("gltf-test");
    test::Bytes b;
    for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) b.put(v); // 36 bytes of base positions
    b.put(uint16_t(2)).put(uint16_t(0));                                    // sparse index 2, padding
    for (float v : {5.f, 6.f, 7.f}) b.put(v);                               // its replacement
    const std::string json = R"({"asset": {"version": "2.0"},
      "buffers": [{"uri": "sparse.bin", "byteLength": 52}],
      "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 2},
                      {"buffer": 0, "byteOffset": 40, "byteLength": 12}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [5,6,7],
                     "sparse": {"count": 1, "indices": {"bufferView": 1, "componentType": 5123},
                                "values": {"bufferView": 2}}}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})";
    const GltfLoadResult r = loadGltf(write(dir, "sparse", json, b));
    CHECK(r.scene.meshes[0].primitives[0].positions[2] == glm::vec3(5, 6, 7));
}

TEST_CASE("node hierarchies compose TRS and matrices, and cameras, lights and material extensions are read",
          "[gltf]") {
    test::TempDir dir("gltf-test");
    const std::string json = R"({"asset": {"version": "2.0"},
      "extensionsUsed": ["KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_materials_unlit",
                         "KHR_texture_transform", "EXT_made_up"],
      "extensions": {"KHR_lights_punctual": {"lights": [
          {"type": "spot", "color": [1, 0.5, 0.25], "intensity": 40, "range": 10, "spot": {"innerConeAngle": 0.1, "outerConeAngle": 0.5}}]}},
      "cameras": [{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1, "zfar": 100}},
                  {"type": "orthographic", "orthographic": {"xmag": 2, "ymag": 1, "znear": 0.1, "zfar": 10}}],
      "materials": [{"emissiveFactor": [1, 1, 1], "alphaMode": "MASK", "alphaCutoff": 0.3, "doubleSided": true,
                     "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 5}},
                     "pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform":
                         {"offset": [0.5, 0.25], "rotation": 1.5, "scale": [2, 3], "texCoord": 1}}}}},
                    {"extensions": {"KHR_materials_unlit": {}}}],
      "textures": [{"source": 0, "sampler": 0}],
      "samplers": [{"magFilter": 9728, "minFilter": 9984, "wrapS": 33071, "wrapT": 33648}],
      "images": [{"uri": "pixel.png"}],
      "nodes": [{"translation": [1, 2, 3], "children": [1]},
                {"matrix": [2,0,0,0, 0,2,0,0, 0,0,2,0, 10,0,0,1], "camera": 0, "children": [2]},
                {"rotation": [0, 0.7071068, 0, 0.7071068], "extensions": {"KHR_lights_punctual": {"light": 0}}}],
      "scenes": [{"nodes": [0]}]})";
    test::writePixelPng(dir.path / "pixel.png");
    const GltfLoadResult r = loadGltf(write(dir, "hierarchy", json));
    const Scene& s = r.scene;
    REQUIRE(s.nodes.size() == 3);
    CHECK(s.nodes[1].parent == 0);
    // child world = T(1,2,3) * [scale 2, translate (10,0,0)]: its origin lands at (11, 2, 3).
    CHECK(glm::vec3(s.world(1)[3]) == glm::vec3(11, 2, 3));
    CHECK(s.world(2)[0][0] == Approx(0.0f).margin(1e-5)); // rotated 90 degrees about Y, scaled by 2
    CHECK(s.world(2)[0][2] == Approx(-2.0f).margin(1e-5));
    REQUIRE(s.cameras.size() == 2);
    CHECK(s.cameras[0].yfov == Approx(0.7f));
    CHECK(s.cameras[1].type == Camera::Type::Orthographic);
    REQUIRE(s.lights.size() == 1);
    CHECK(s.lights[0].type == Light::Type::Spot);
    CHECK(s.lights[0].outerConeAngle == Approx(0.5f));
    CHECK(s.nodes[2].light == 0);
    const Material& m = s.materials.at(0);
    CHECK(m.emissiveStrength == 5.0f);
    CHECK(m.type == "pbr");
    CHECK(s.materials.at(1).type == "unlit");
    CHECK(m.alphaMode == AlphaMode::Mask);
    CHECK(m.alphaCutoff == Approx(0.3f));
    CHECK(m.doubleSided);
    CHECK(m.baseColor.texCoord == 1);
    CHECK(m.baseColor.transform.offset == glm::vec2(0.5f, 0.25f));
    CHECK(m.baseColor.transform.scale == glm::vec2(2, 3));
    CHECK(s.textures[0].sampler.wrapU == WrapMode::ClampToEdge);
    CHECK(s.textures[0].sampler.wrapV == WrapMode::MirroredRepeat);
    CHECK(s.textures[0].sampler.mipFilter == MipFilter::Nearest);
    CHECK(s.images.at(0).width == 1);
    // The unknown optional extension is reported once, not fatal.
    REQUIRE(r.warnings.size() == 1);
    CHECK_THAT(r.warnings[0], Catch::Matchers::Contains("EXT_made_up"));
    // KHR_texture_transform: the offset moves uv (0,0) to (0.5, 0.25).
    const glm::vec3 moved = m.baseColor.transform.matrix() * glm::vec3(0, 0, 1);
    CHECK(glm::vec2(moved) == glm::vec2(0.5f, 0.25f));
}

TEST_CASE("malformed files are errors that name the file and the problem", "[gltf][errors]") {
    test::TempDir dir("gltf-test");
    auto variant = [&](const std::string& name, const std::string& from, const std::string& to) {
        std::string json = triangleJson(name);
        const auto at = json.find(from);
        REQUIRE(at != std::string::npos);
        json.replace(at, from.size(), to);
        return write(dir, name, json, triangleBytes());
    };
    CHECK_THAT(test::gltfError(dir.path / "absent.gltf"),
               Catch::Matchers::Contains("absent.gltf: cannot open the file"));
    std::ofstream(dir.path / "empty.gltf") << "";
    CHECK_THAT(test::gltfError(dir.path / "empty.gltf"), Catch::Matchers::Contains("empty.gltf:"));
    CHECK_THAT(
        test::gltfError(variant(
            "required", R"("asset": {"version": "2.0"},)",
            R"("asset": {"version": "2.0"}, "extensionsRequired": ["KHR_texture_basisu"], "extensionsUsed": ["KHR_texture_basisu"],)")),
        Catch::Matchers::Contains("requires the extension KHR_texture_basisu"));
    CHECK_THAT(test::gltfError(variant("overrun", R"("count": 3, "type": "VEC3", "min")",
                                       R"("count": 4, "type": "VEC3", "min")")),
               Catch::Matchers::Contains("reaches beyond bufferView 0"));
    CHECK_THAT(test::gltfError(variant("badindex", R"("indices": 3)", R"("indices": 7)")),
               Catch::Matchers::Contains("badindex.gltf: ") && Catch::Matchers::Contains("accessor"));
    CHECK_THAT(test::gltfError(variant("cycle", R"("nodes": [{"mesh": 0}])",
                                       R"("nodes": [{"mesh": 0, "children": [1]}, {"children": [0]}])")),
               Catch::Matchers::Contains("the node hierarchy has a cycle"));
    // Bytes the parser quotes from a corrupt file come back escaped, never as raw invalid UTF-8.
    std::ofstream(dir.path / "bytes.gltf", std::ios::binary) << "{\"asset\": {\"ver\xfe\x01sion\": \"2.0\"}}";
    const std::string quoted = test::gltfError(dir.path / "bytes.gltf");
    CHECK_THAT(quoted, Catch::Matchers::Contains("bytes.gltf: ") && Catch::Matchers::Contains("\\xfe"));
    CHECK(std::none_of(quoted.begin(), quoted.end(),
                       [](char c) { return (unsigned char)c >= 0x80 || c == 1; }));
    // A primitive without positions is valid glTF and is skipped, with a warning.
    const GltfLoadResult noPositions = loadGltf(variant("nostream", R"("POSITION": 0, )", ""));
    CHECK(noPositions.scene.meshes.at(0).primitives.empty());
    REQUIRE(noPositions.warnings.size() == 1);
    CHECK_THAT(noPositions.warnings[0],
               Catch::Matchers::Contains("has no POSITION attribute and is skipped"));
    // An index beyond the vertices: the byte 2 of the last index becomes 9.
    test::Bytes bad = triangleBytes();
    bad.data[62] = 9;
    CHECK_THAT(test::gltfError(write(dir, "outofrange", triangleJson("outofrange"), bad)),
               Catch::Matchers::Contains("index 9 is out of range for 3 vertices"));
}

TEST_CASE("byte, short and unsigned-int accessors (KHR_mesh_quantization style) decode", "[gltf]") {
    test::TempDir dir("gltf-test");
    test::Bytes b;
    // Positions as normalised shorts (x, y, z, pad), normals as normalised bytes (x, y, z, pad), UINT
    // indices.
    const int16_t positions[3][4] = {{0, 0, 0, 0}, {32767, 0, 0, 0}, {0, -32767, 0, 0}};
    for (const auto& p : positions)
        for (int16_t v : p) b.put(v); // 24 bytes, stride 8
    const int8_t normals[3][4] = {{0, 0, 127, 0}, {0, 0, 127, 0}, {0, 0, -128, 0}};
    for (const auto& n : normals)
        for (int8_t v : n) b.put(v);          // 12 bytes at 24, stride 4
    for (uint32_t i : {0u, 2u, 1u}) b.put(i); // 12 bytes at 36
    const std::string json = R"({"asset": {"version": "2.0"}, "extensionsUsed": ["KHR_mesh_quantization"],
      "extensionsRequired": ["KHR_mesh_quantization"],
      "buffers": [{"uri": "quantized.bin", "byteLength": 48}],
      "bufferViews": [{"buffer": 0, "byteLength": 24, "byteStride": 8}, {"buffer": 0, "byteOffset": 24, "byteLength": 12, "byteStride": 4},
                      {"buffer": 0, "byteOffset": 36, "byteLength": 12}],
      "accessors": [{"bufferView": 0, "componentType": 5122, "normalized": true, "count": 3, "type": "VEC3", "min": [0,-1,0], "max": [1,0,0]},
                    {"bufferView": 1, "componentType": 5120, "normalized": true, "count": 3, "type": "VEC3"},
                    {"bufferView": 2, "componentType": 5125, "count": 3, "type": "SCALAR"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})";
    const GltfLoadResult r = loadGltf(write(dir, "quantized", json, b));
    const Primitive& p = r.scene.meshes.at(0).primitives.at(0);
    CHECK(p.positions[1] == glm::vec3(1, 0, 0));
    CHECK(p.positions[2] == glm::vec3(0, -1, 0));
    CHECK(p.normals[0] == glm::vec3(0, 0, 1));
    CHECK(p.normals[2].z == -1.0f); // -128 clamps to -1, as the spec's max(c / 127, -1)
    CHECK(p.indices == std::vector<uint32_t>{0, 2, 1});
    CHECK(r.warnings.empty());
}

TEST_CASE("EXT_mesh_gpu_instancing draws the node's mesh once per instance, each TRS before the node's",
          "[gltf]") {
    test::TempDir dir("gltf-test");
    test::Bytes bin = triangleBytes();
    // Three instances: translations (float VEC3), rotations (normalised short VEC4), scales (float VEC3).
    for (float t : {1.f, 0.f, 0.f, 0.f, 2.f, 0.f, 0.f, 0.f, 3.f}) bin.put(t); // offset 64
    const int16_t identity[4] = {0, 0, 0, 32767}, quarterTurnY[4] = {0, 23170, 0, 23170};
    for (const int16_t* q : {identity, quarterTurnY, identity})
        for (int k = 0; k < 4; ++k) bin.put(q[k]);                            // offset 100
    for (float s : {1.f, 1.f, 1.f, 2.f, 2.f, 2.f, 1.f, 1.f, 1.f}) bin.put(s); // offset 124
    std::string json = triangleJson("instanced");
    substitute(json, R"("byteLength": 64)", R"("byteLength": 160)");
    substitute(json, R"({"buffer": 0, "byteOffset": 60, "byteLength": 3}])",
               R"({"buffer": 0, "byteOffset": 60, "byteLength": 3},
    {"buffer": 0, "byteOffset": 64, "byteLength": 36}, {"buffer": 0, "byteOffset": 100, "byteLength": 24},
    {"buffer": 0, "byteOffset": 124, "byteLength": 36}])");
    substitute(json, R"({"bufferView": 2, "componentType": 5121, "count": 3, "type": "SCALAR"}])",
               R"({"bufferView": 2, "componentType": 5121, "count": 3, "type": "SCALAR"},
    {"bufferView": 3, "componentType": 5126, "count": 3, "type": "VEC3"},
    {"bufferView": 4, "componentType": 5122, "normalized": true, "count": 3, "type": "VEC4"},
    {"bufferView": 5, "componentType": 5126, "count": 3, "type": "VEC3"}])");
    substitute(json, R"("nodes": [{"mesh": 0}])", R"("extensionsUsed": ["EXT_mesh_gpu_instancing"],
  "nodes": [{"mesh": 0, "translation": [0, 0, 10], "extensions": {"EXT_mesh_gpu_instancing":
            {"attributes": {"TRANSLATION": 4, "ROTATION": 5, "SCALE": 6}}}}])");
    const GltfLoadResult r = loadGltf(write(dir, "instanced", json, bin));
    const Scene& s = r.scene;
    CHECK(r.warnings.empty());
    REQUIRE(s.nodes.size() == 4);
    CHECK(s.nodes[0].mesh == -1); // the node itself is drawn only through its instances
    REQUIRE(s.nodes[0].children == std::vector<int>{1, 2, 3});
    for (int i = 1; i <= 3; ++i) CHECK(s.nodes[size_t(i)].mesh == 0);
    // world = node (translate z by 10) * instance TRS.
    CHECK(glm::vec3(s.world(1)[3]) == glm::vec3(1, 0, 10));
    CHECK(glm::vec3(s.world(2)[3]) == glm::vec3(0, 2, 10));
    CHECK(glm::vec3(s.world(3)[3]) == glm::vec3(0, 0, 13));
    // The second instance: a quarter turn about Y, then scaled by 2: +x maps to -2z.
    CHECK(s.world(2)[0][0] == Approx(0.0f).margin(1e-3));
    CHECK(s.world(2)[0][2] == Approx(-2.0f).margin(1e-3));

    std::string mismatched = json;
    substitute(mismatched, R"({"bufferView": 5, "componentType": 5126, "count": 3)",
               R"({"bufferView": 5, "componentType": 5126, "count": 2)");
    CHECK_THAT(
        test::gltfError(write(dir, "instanced", mismatched, bin)),
        Catch::Matchers::Contains("EXT_mesh_gpu_instancing: attribute SCALE has 2 instances, the others 3"));
}
