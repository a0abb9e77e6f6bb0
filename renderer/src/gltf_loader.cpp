// glTF 2.0 → Scene. tinygltf parses the JSON and the containers; everything the renderer consumes is checked
// here again (indices, ranges, strides, component types, images), since tinygltf accepts many files the
// specification forbids.
#include "tinygltf_config.hpp"
// The image decoder comes from Debian's libstb, linked as a library.

#include "facet/error.hpp"
#include "facet/renderer/gltf_loader.hpp"
#include "file_bytes.hpp"
#include "gltf_draco_json.hpp"
#include "gltf_meshopt_json.hpp"
#include "gltf_prechecks.hpp"
#include "material_slots.hpp"
#include "tangent_generation.hpp"
#if FACET_HAS_DRACO
#include "draco_decoding.hpp"
#endif
#if FACET_HAS_MESHOPT
#include "meshopt_decoding.hpp"
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <glm/gtc/type_ptr.hpp>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stb/stb_image.h>

namespace facet::renderer {
namespace {

constexpr uint32_t kMaxImageExtent = 16384;
// 8192 x 8192: a decoded image's 256 MiB is the most a file's header can make the loader allocate for it
// (found by fuzz.gltf-import: a few bytes of PNG declaring 16384 x 16384 had stb ask for 1 GiB).
constexpr uint64_t kMaxImagePixels = uint64_t(8192) * 8192;
constexpr size_t kMaxElementsWithoutData = size_t(1) << 24;
const std::set<std::string> kSupportedExtensions = {
    "KHR_lights_punctual",        "KHR_materials_emissive_strength",
    "KHR_materials_unlit",        "KHR_texture_transform",
    "KHR_mesh_quantization",      "EXT_mesh_gpu_instancing",
    "KHR_materials_variants",     "KHR_materials_ior",
    "KHR_materials_specular",     "KHR_materials_clearcoat",
    "KHR_materials_sheen",        "KHR_materials_transmission",
    "KHR_materials_volume",       "KHR_materials_pbrSpecularGlossiness",
#if FACET_HAS_DRACO
    "KHR_draco_mesh_compression",
#endif
#if FACET_HAS_MESHOPT
    "EXT_meshopt_compression",
#endif
};

// The parser quotes the bytes it choked on; a corrupt file must not put invalid UTF-8 or control characters
// into a message that terminals and logs print. Everything outside printable ASCII becomes \xNN.
std::string printable(const std::string& text) {
    std::string out;
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte >= 0x20 && byte < 0x7f) {
            out += c;
        } else {
            static const char* hex = "0123456789abcdef";
            out += {'\\', 'x', hex[byte >> 4], hex[byte & 15]};
        }
    }
    return out;
}

// How messages name an image: by its URI, or by the bufferView that holds it.
std::string imageLabel(const tinygltf::Image& image, int index) {
    return "image " + std::to_string(index) + " (" +
           (image.uri.empty() ? "bufferView " + std::to_string(image.bufferView) : "'" + image.uri + "'") +
           ")";
}

// A textureInfo's texture coordinate set, in JSON tinygltf left unparsed: 0 unless it says otherwise.
int textureInfoTexCoord(const tinygltf::Value& info) {
    return info.Has("texCoord") && info.Get("texCoord").IsInt() ? info.Get("texCoord").GetNumberAsInt() : 0;
}

class Loader {
public:
    Loader(const std::filesystem::path& file, const tinygltf::Model& model,
           std::vector<std::string>& warnings, detail::DetachedIndices dracoIndices)
        : file_(file.string()), m_(model), warnings_(warnings), detachedIndices_(std::move(dracoIndices)) {}

    [[noreturn]] void error(const std::string& what) const {
        fail(ErrorCode::InvalidArgument, file_ + ": " + what);
    }

    Scene build();

private:
    template <class T>
    const T& at(const std::vector<T>& list, int index, const char* kind) const {
        if (index < 0 || static_cast<size_t>(index) >= list.size())
            error(std::string(kind) + " " + std::to_string(index) + " does not exist (there are " +
                  std::to_string(list.size()) + ")");
        return list[static_cast<size_t>(index)];
    }

    template <class T>
    using Decoder = T (*)(const unsigned char* p, int componentType, bool normalized);
    // Reads `components` floats per element (normalised integers converted as the spec says), sparse applied.
    std::vector<float> readFloats(int accessorIndex, int components, const std::string& what) const;
    std::vector<uint32_t> readIndices(int accessorIndex, size_t vertexCount) const;
    // An accessor's elements through `decode`, sparse substitution applied.
    template <class T>
    std::vector<T> readAccessor(int accessorIndex, int components, const std::string& what,
                                Decoder<T> decode) const;
    template <class T>
    void readElements(const tinygltf::Accessor& a, int components, std::vector<T>& out,
                      const std::string& what, Decoder<T> decode) const;
    // `indices`: the primitive's index accessor (p.indices, or the one detachDracoIndices took out).
    Primitive buildPrimitive(const tinygltf::Primitive& p, int indices, const std::string& where) const;
    void readSkinning(int joints, int weights, int set, const std::string& where, size_t count,
                      std::vector<glm::uvec4>& jointsOut, std::vector<glm::vec4>& weightsOut) const;
    void normaliseWeights(Primitive& p, const std::string& where) const;
    void generateMissingTangents(Primitive& p, const std::string& where) const;
    // KHR_draco_mesh_compression: decodes the primitive's buffer view, so that readFloats and readIndices
    // answer its accessors from the decoded data until the primitive is built.
    void decodeDracoPrimitive(const tinygltf::Primitive& p, int indices, const std::string& where) const;
    std::vector<VariantMaterial> variantMaterials(const tinygltf::Primitive& p,
                                                  const std::string& where) const;
    std::vector<std::string> variantNames() const;
    void readMorphTargets(const tinygltf::Primitive& p, const std::string& where, size_t count,
                          Primitive& out) const;
    Skin buildSkin(size_t index) const;
    // The accessors of the Draco-compressed primitive being built: their values (floats), its indices.
    mutable std::map<int, std::vector<float>> dracoValues_;
    mutable int dracoIndexAccessor_ = -1;
    mutable std::vector<uint32_t> dracoIndices_;
    void checkSkinnedNode(const Scene& scene, size_t node) const;
    Material buildMaterial(const tinygltf::Material& m, size_t index) const;
    // Renumbers the material's texture references to the renderer's two UV streams, and records which of
    // the file's TEXCOORD_n each stream carries for it.
    void assignUvStreams(Material& m, size_t index);
    // The textureInfo `name` inside an extension's JSON, which Debian's tinygltf leaves unparsed; none when
    // absent. Errors name `where`.`name`.
    TextureRef extensionTextureRef(const tinygltf::Value& object, const char* name,
                                   const std::string& where) const;
    // A number inside an extension's JSON: `fallback` when absent, an error naming `where` when it is not a
    // finite number within [low, high].
    float extensionNumber(const tinygltf::Value& object, const char* name, float fallback, float low,
                          float high, const std::string& where) const;
    // Three (or `count` = 4, the first three returned) numbers inside an extension's JSON, each finite and
    // within [0, high]; `fallback` when absent.
    glm::vec3 extensionColor(const tinygltf::Value& object, const char* name, glm::vec3 fallback, float high,
                             const std::string& where, int count = 3) const;
    void readMaterialExtensions(const tinygltf::Material& m, Material& out, const std::string& where) const;
    TextureRef textureRef(int index, int texCoord, const tinygltf::ExtensionMap& extensions,
                          const std::string& where) const;
    void addGpuInstances(Scene& scene, size_t node, const tinygltf::Value& extension) const;
    size_t morphTargetCount(int mesh) const;
    std::vector<float> defaultWeights(const tinygltf::Node& node, size_t index) const;
    Animation buildAnimation(const Scene& scene, size_t index) const;

    std::string file_;
    size_t variantCount_ = 0; // KHR_materials_variants' names, known before any primitive is read
    const tinygltf::Model& m_;
    std::vector<std::string>& warnings_;
    detail::DetachedIndices detachedIndices_; // index accessors of Draco-compressed primitives
    // Per material, the file's TEXCOORD_n each of the renderer's two UV streams carries (-1: the material
    // reads nothing through that stream).
    std::vector<std::array<int, 2>> uvStreams_;
    // Per material, the UV stream its normal map reads (the clear coat's when it has only that one; -1:
    // none): the coordinates generated tangents follow.
    std::vector<int> normalMapStreams_;
};

size_t componentSize(int type) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    default:
        return 0;
    }
}

int componentCount(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return 1;
    case TINYGLTF_TYPE_VEC2:
        return 2;
    case TINYGLTF_TYPE_VEC3:
        return 3;
    case TINYGLTF_TYPE_VEC4:
        return 4;
    case TINYGLTF_TYPE_MAT2:
        return 4;
    case TINYGLTF_TYPE_MAT3:
        return 9;
    case TINYGLTF_TYPE_MAT4:
        return 16;
    default:
        return 0;
    }
}

float decode(const unsigned char* p, int type, bool normalized) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float v;
        std::memcpy(&v, p, 4);
        return v;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const auto v = static_cast<int8_t>(*p);
        return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalized ? float(*p) / 255.0f : float(*p);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? float(v) / 65535.0f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        uint32_t v;
        std::memcpy(&v, p, 4);
        return float(v);
    }
    default:
        return 0.0f;
    }
}

// Unsigned integer components exactly (indices above 2^24 do not survive a float).
uint32_t decodeUnsigned(const unsigned char* p, int type, bool) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
    }
    default:
        return 0;
    }
}

bool isUnsignedInteger(int type) {
    return type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
           type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

template <class T>
void Loader::readElements(const tinygltf::Accessor& a, int components, std::vector<T>& out,
                          const std::string& what, Decoder<T> decodeElement) const {
    const size_t csize = componentSize(a.componentType);
    if (csize == 0) error(what + ": unknown component type " + std::to_string(a.componentType));
    if (componentCount(a.type) != components)
        error(what + ": expected " + std::to_string(components) + " components per element");
    if (a.bufferView < 0) {
        // All zeros, which a sparse accessor may fill: nothing in the file bounds the count, so Facet does.
        if (a.count > kMaxElementsWithoutData)
            error(what + ": accessor without a bufferView declares " + std::to_string(a.count) +
                  " elements; Facet allows " + std::to_string(kMaxElementsWithoutData));
        out.assign(a.count * size_t(components), T(0));
        return;
    }
    const tinygltf::BufferView& view = at(m_.bufferViews, a.bufferView, "bufferView");
    const tinygltf::Buffer& buffer = at(m_.buffers, view.buffer, "buffer");
    const size_t element = csize * size_t(components);
    const size_t stride = view.byteStride ? view.byteStride : element;
    if (view.byteStride && (view.byteStride < element || view.byteStride > 252))
        error(what + ": bufferView " + std::to_string(a.bufferView) + " has byteStride " +
              std::to_string(view.byteStride));
    if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset)
        error(what + ": bufferView " + std::to_string(a.bufferView) + " reaches beyond its buffer");
    if (a.count == 0) {
        out.clear();
        return;
    }
    const uint64_t last = uint64_t(a.byteOffset) + uint64_t(stride) * (a.count - 1) + element;
    if (last > view.byteLength)
        error(what + ": accessor of " + std::to_string(a.count) + " elements reaches beyond bufferView " +
              std::to_string(a.bufferView) + " (" + std::to_string(last) + " > " +
              std::to_string(view.byteLength) + " bytes)");
    out.assign(a.count * size_t(components), T(0));
    const unsigned char* base = buffer.data.data() + view.byteOffset + a.byteOffset;
    for (size_t i = 0; i < a.count; ++i)
        for (int c = 0; c < components; ++c)
            out[i * size_t(components) + size_t(c)] =
                decodeElement(base + i * stride + size_t(c) * csize, a.componentType, a.normalized);
}

template <class T>
std::vector<T> Loader::readAccessor(int accessorIndex, int components, const std::string& what,
                                    Decoder<T> decodeElement) const {
    const tinygltf::Accessor& a = at(m_.accessors, accessorIndex, "accessor");
    std::vector<T> values;
    readElements(a, components, values, what, decodeElement);
    if (a.sparse.isSparse) {
        const auto& s = a.sparse;
        tinygltf::Accessor indices;
        indices.bufferView = s.indices.bufferView;
        indices.byteOffset = s.indices.byteOffset;
        indices.componentType = s.indices.componentType;
        indices.count = static_cast<size_t>(s.count);
        indices.type = TINYGLTF_TYPE_SCALAR;
        tinygltf::Accessor replacement = a;
        replacement.bufferView = s.values.bufferView;
        replacement.byteOffset = s.values.byteOffset;
        replacement.count = static_cast<size_t>(s.count);
        replacement.sparse = {};
        if (s.count < 0 || size_t(s.count) > a.count)
            error(what + ": sparse count " + std::to_string(s.count) + " is out of range");
        if (!isUnsignedInteger(s.indices.componentType))
            error(what + ": sparse indices have component type " + std::to_string(s.indices.componentType) +
                  " (unsigned integers only)");
        std::vector<uint32_t> where;
        std::vector<T> with;
        readElements<uint32_t>(indices, 1, where, what + " (sparse indices)", decodeUnsigned);
        readElements(replacement, components, with, what + " (sparse values)", decodeElement);
        for (size_t i = 0; i < where.size(); ++i) {
            const size_t target = where[i];
            if (target >= a.count)
                error(what + ": sparse index " + std::to_string(target) + " is out of range");
            for (int c = 0; c < components; ++c)
                values[target * size_t(components) + size_t(c)] = with[i * size_t(components) + size_t(c)];
        }
    }
    return values;
}

std::vector<float> Loader::readFloats(int accessorIndex, int components, const std::string& what) const {
    if (auto it = dracoValues_.find(accessorIndex); it != dracoValues_.end()) {
        const tinygltf::Accessor& a = at(m_.accessors, accessorIndex, "accessor");
        if (componentCount(a.type) != components)
            error(what + ": expected " + std::to_string(components) + " components per element");
        if (it->second.size() != a.count * size_t(components))
            error(what + ": the accessor declares " + std::to_string(a.count) +
                  " elements; its Draco data decoded " +
                  std::to_string(it->second.size() / size_t(components)));
        for (float v : it->second)
            if (!std::isfinite(v)) error(what + ": contains NaN or infinity");
        return it->second;
    }
    std::vector<float> values = readAccessor<float>(accessorIndex, components, what, decode);
    for (float v : values)
        if (!std::isfinite(v)) error(what + ": contains NaN or infinity");
    return values;
}

std::vector<uint32_t> Loader::readIndices(int accessorIndex, size_t vertexCount) const {
    const tinygltf::Accessor& a = at(m_.accessors, accessorIndex, "accessor");
    if (!isUnsignedInteger(a.componentType))
        error("index accessor " + std::to_string(accessorIndex) + " has component type " +
              std::to_string(a.componentType));
    std::vector<uint32_t> indices =
        accessorIndex == dracoIndexAccessor_
            ? dracoIndices_
            : readAccessor<uint32_t>(accessorIndex, 1, "index accessor " + std::to_string(accessorIndex),
                                     decodeUnsigned);
    if (accessorIndex == dracoIndexAccessor_ && indices.size() != a.count)
        error("index accessor " + std::to_string(accessorIndex) + " declares " + std::to_string(a.count) +
              " indices; its Draco data decoded " + std::to_string(indices.size()));
    for (size_t i = 0; i < indices.size(); ++i) {
        if (indices[i] >= vertexCount)
            error("index accessor " + std::to_string(accessorIndex) + ": index " +
                  std::to_string(indices[i]) + " is out of range for " + std::to_string(vertexCount) +
                  " vertices");
    }
    return indices;
}

Primitive Loader::buildPrimitive(const tinygltf::Primitive& p, int indexAccessor,
                                 const std::string& where) const {
    struct ForgetDraco {
        const Loader& loader;
        ~ForgetDraco() {
            loader.dracoValues_.clear();
            loader.dracoIndices_.clear();
            loader.dracoIndexAccessor_ = -1;
        }
    } forget{*this};
    if (p.extensions.count("KHR_draco_mesh_compression")) decodeDracoPrimitive(p, indexAccessor, where);
    Primitive out;
    auto attribute = [&](const char* name) -> int {
        auto it = p.attributes.find(name);
        return it == p.attributes.end() ? -1 : it->second;
    };
    const int position = attribute("POSITION");
    if (position < 0) {
        // Valid glTF: such a primitive is not drawn (the specification's advice).
        warnings_.push_back(file_ + ": " + where + " has no POSITION attribute and is skipped");
        return {};
    }
    const std::vector<float> pos = readFloats(position, 3, where + " POSITION");
    const size_t count = pos.size() / 3;
    out.positions.resize(count);
    // memcpy of zero bytes from an empty vector's null data is still undefined: copy only what is there.
    if (count) std::memcpy(out.positions.data(), pos.data(), pos.size() * 4);
    auto stream = [&](const char* name, int components, auto& target) {
        const int index = attribute(name);
        if (index < 0) return;
        const std::vector<float> v = readFloats(index, components, where + " " + name);
        if (v.size() / size_t(components) != count)
            error(where + " " + name + " has a different count than POSITION");
        target.resize(count);
        if (count) std::memcpy(target.data(), v.data(), v.size() * 4);
    };
    stream("NORMAL", 3, out.normals);
    stream("TANGENT", 4, out.tangents);
    // The UV streams carry the sets the primitive's materials (its own and its variants') read through them;
    // those that read none, sets 0 and 1.
    out.material = out.baseMaterial = p.material;
    if (p.material >= 0) at(m_.materials, p.material, "material");
    out.variantMaterials = variantMaterials(p, where);
    std::array<int, 2> uvSets{-1, -1};
    std::vector<int> materials{out.baseMaterial};
    for (const VariantMaterial& v : out.variantMaterials) materials.push_back(v.material);
    for (const int m : materials)
        for (size_t s = 0; m >= 0 && s < 2; ++s) {
            const int set = uvStreams_[size_t(m)][s];
            if (set < 0) continue;
            if (uvSets[s] >= 0 && uvSets[s] != set)
                error(where + ": its materials read both TEXCOORD_" + std::to_string(uvSets[s]) +
                      " and TEXCOORD_" + std::to_string(set) + " through UV stream " + std::to_string(s) +
                      " (the renderer gives a primitive two streams)");
            uvSets[s] = set;
        }
    stream(("TEXCOORD_" + std::to_string(uvSets[0] >= 0 ? uvSets[0] : 0)).c_str(), 2, out.uv0);
    stream(("TEXCOORD_" + std::to_string(uvSets[1] >= 0 ? uvSets[1] : 1)).c_str(), 2, out.uv1);
    if (attribute("COLOR_0") >= 0) {
        const tinygltf::Accessor& c = at(m_.accessors, attribute("COLOR_0"), "accessor");
        if (c.type == TINYGLTF_TYPE_VEC3) {
            std::vector<glm::vec3> rgb;
            stream("COLOR_0", 3, rgb);
            for (const glm::vec3& v : rgb) out.colors.emplace_back(v, 1.0f);
        } else {
            stream("COLOR_0", 4, out.colors);
        }
    }
    readSkinning(attribute("JOINTS_0"), attribute("WEIGHTS_0"), 0, where, count, out.joints0, out.weights0);
    readSkinning(attribute("JOINTS_1"), attribute("WEIGHTS_1"), 1, where, count, out.joints1, out.weights1);
    normaliseWeights(out, where);
    readMorphTargets(p, where, count, out);
    std::vector<uint32_t> indices;
    if (indexAccessor >= 0) {
        indices = readIndices(indexAccessor, count);
    } else {
        indices.resize(count);
        for (uint32_t i = 0; i < count; ++i) indices[i] = i;
    }
    switch (p.mode) {
    case TINYGLTF_MODE_TRIANGLES:
        out.indices = std::move(indices);
        break;
    case TINYGLTF_MODE_TRIANGLE_STRIP:
        for (size_t i = 2; i < indices.size(); ++i) {
            const bool odd = i % 2;
            out.indices.insert(out.indices.end(), {indices[i - 2 + odd], indices[i - 1 - odd], indices[i]});
        }
        break;
    case TINYGLTF_MODE_TRIANGLE_FAN:
        for (size_t i = 2; i < indices.size(); ++i)
            out.indices.insert(out.indices.end(), {indices[0], indices[i - 1], indices[i]});
        break;
    default:
        warnings_.push_back(file_ + ": " + where + " draws points or lines, which the renderer skips");
        return {};
    }
    out.indices.resize(out.indices.size() / 3 * 3);
    if (out.normals.empty()) {
        // Flat normals: every triangle gets its own three vertices and its face normal.
        Primitive flat;
        flat.material = flat.baseMaterial = out.material;
        flat.variantMaterials = out.variantMaterials;
        // Normal displacements would morph normals the flat ones replace: only positions and tangents follow.
        flat.targets.resize(out.targets.size());
        for (size_t t = 0; t < out.targets.size(); ++t)
            flat.targets[t].positionBounds = out.targets[t].positionBounds;
        for (size_t t = 0; t < out.indices.size(); t += 3) {
            const glm::vec3 a = out.positions[out.indices[t]], b = out.positions[out.indices[t + 1]],
                            c = out.positions[out.indices[t + 2]];
            glm::vec3 n = glm::cross(b - a, c - a);
            const float length = glm::length(n);
            n = length > 0.0f ? n / length
                              : glm::vec3(0, 0, 1); // degenerate triangles cover no pixels anyway
            for (size_t k = 0; k < 3; ++k) {
                const uint32_t v = out.indices[t + k];
                flat.positions.push_back(out.positions[v]);
                flat.normals.push_back(n);
                if (!out.tangents.empty()) flat.tangents.push_back(out.tangents[v]);
                if (!out.uv0.empty()) flat.uv0.push_back(out.uv0[v]);
                if (!out.uv1.empty()) flat.uv1.push_back(out.uv1[v]);
                if (!out.colors.empty()) flat.colors.push_back(out.colors[v]);
                if (!out.joints0.empty())
                    flat.joints0.push_back(out.joints0[v]), flat.weights0.push_back(out.weights0[v]);
                if (!out.joints1.empty())
                    flat.joints1.push_back(out.joints1[v]), flat.weights1.push_back(out.weights1[v]);
                for (size_t m = 0; m < out.targets.size(); ++m) {
                    if (!out.targets[m].positions.empty())
                        flat.targets[m].positions.push_back(out.targets[m].positions[v]);
                    if (!out.targets[m].tangents.empty())
                        flat.targets[m].tangents.push_back(out.targets[m].tangents[v]);
                }
                flat.indices.push_back(static_cast<uint32_t>(flat.indices.size()));
            }
        }
        out = std::move(flat);
    }
    generateMissingTangents(out, where);
    for (const glm::vec3& v : out.positions) out.bounds.add(v);
    return out;
}

TextureRef Loader::textureRef(int index, int texCoord, const tinygltf::ExtensionMap& extensions,
                              const std::string& where) const {
    TextureRef ref;
    if (index < 0) return ref;
    if (size_t(index) >= m_.textures.size())
        error(where + " uses texture " + std::to_string(index) + ", which does not exist (there are " +
              std::to_string(m_.textures.size()) + ")");
    const tinygltf::Texture& t = m_.textures[size_t(index)];
    if (t.source < 0) {
        warnings_.push_back(file_ + ": " + where + " uses texture " + std::to_string(index) +
                            " without an image; ignored");
        return ref;
    }
    at(m_.images, t.source, "image");
    if (texCoord < 0) error(where + " uses texture coordinate set " + std::to_string(texCoord));
    ref.texture = index;
    ref.texCoord = static_cast<uint32_t>(texCoord);
    if (auto it = extensions.find("KHR_texture_transform"); it != extensions.end()) {
        const tinygltf::Value& v = it->second;
        auto number = [](const tinygltf::Value& x) { return static_cast<float>(x.GetNumberAsDouble()); };
        if (v.Has("offset") && v.Get("offset").ArrayLen() == 2)
            ref.transform.offset = {number(v.Get("offset").Get(0)), number(v.Get("offset").Get(1))};
        if (v.Has("scale") && v.Get("scale").ArrayLen() == 2)
            ref.transform.scale = {number(v.Get("scale").Get(0)), number(v.Get("scale").Get(1))};
        if (v.Has("rotation")) ref.transform.rotation = number(v.Get("rotation"));
        if (v.Has("texCoord")) {
            const int set = v.Get("texCoord").GetNumberAsInt();
            if (!v.Get("texCoord").IsInt() || set < 0)
                error(where + ": KHR_texture_transform.texCoord is not a texture coordinate set");
            ref.texCoord = static_cast<uint32_t>(set);
        }
    }
    return ref;
}

// Sets 0 and 1 keep their streams. A material that reads a higher set reads at most two sets, which take the
// streams in increasing order (sets 0 and 2: stream 1 carries TEXCOORD_2).
void Loader::assignUvStreams(Material& m, size_t index) {
    std::vector<uint32_t> sets;
    for (const detail::TextureSlotInfo& slot : detail::kTextureSlots)
        if ((m.*slot.ref).present()) sets.push_back((m.*slot.ref).texCoord);
    std::sort(sets.begin(), sets.end());
    sets.erase(std::unique(sets.begin(), sets.end()), sets.end());
    std::array<int, 2> streams{-1, -1};
    if (sets.empty() || sets.back() <= 1) {
        for (const uint32_t set : sets) streams[set] = int(set);
    } else {
        if (sets.size() > 2) {
            std::string list;
            for (const uint32_t set : sets) list += (list.empty() ? "" : ", ") + std::to_string(set);
            error("material " + std::to_string(index) + " reads texture coordinate sets " + list +
                  ": the renderer gives a material two");
        }
        for (size_t s = 0; s < sets.size(); ++s) streams[s] = int(sets[s]);
        for (const detail::TextureSlotInfo& slot : detail::kTextureSlots) {
            TextureRef& ref = m.*slot.ref;
            if (ref.present()) ref.texCoord = ref.texCoord == sets[0] ? 0 : 1;
        }
    }
    uvStreams_.push_back(streams);
    normalMapStreams_.push_back(m.normal.present()            ? int(m.normal.texCoord)
                                : m.clearcoatNormal.present() ? int(m.clearcoatNormal.texCoord)
                                                              : -1);
}

Material Loader::buildMaterial(const tinygltf::Material& m, size_t index) const {
    const std::string where =
        "material " + std::to_string(index) + (m.name.empty() ? "" : " '" + m.name + "'");
    Material out;
    out.name = m.name;
    const auto& pbr = m.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4)
        out.baseColorFactor = glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1],
                                        pbr.baseColorFactor[2], pbr.baseColorFactor[3]);
    out.metallicFactor = float(pbr.metallicFactor);
    out.roughnessFactor = float(pbr.roughnessFactor);
    if (m.emissiveFactor.size() == 3)
        out.emissiveFactor = glm::vec3(m.emissiveFactor[0], m.emissiveFactor[1], m.emissiveFactor[2]);
    if (auto it = m.extensions.find("KHR_materials_emissive_strength");
        it != m.extensions.end() && it->second.Has("emissiveStrength"))
        out.emissiveStrength = float(it->second.Get("emissiveStrength").GetNumberAsDouble());
    if (m.extensions.count("KHR_materials_unlit")) out.type = "unlit";
    out.alphaCutoff = float(m.alphaCutoff);
    out.doubleSided = m.doubleSided;
    if (m.alphaMode == "MASK")
        out.alphaMode = AlphaMode::Mask;
    else if (m.alphaMode == "BLEND")
        out.alphaMode = AlphaMode::Blend;
    else if (m.alphaMode != "OPAQUE" && !m.alphaMode.empty())
        error(where + " has alphaMode '" + m.alphaMode + "'");
    out.baseColor = textureRef(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                               pbr.baseColorTexture.extensions, where);
    out.metallicRoughness =
        textureRef(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                   pbr.metallicRoughnessTexture.extensions, where);
    out.normal =
        textureRef(m.normalTexture.index, m.normalTexture.texCoord, m.normalTexture.extensions, where);
    out.normalScale = float(m.normalTexture.scale);
    out.occlusion = textureRef(m.occlusionTexture.index, m.occlusionTexture.texCoord,
                               m.occlusionTexture.extensions, where);
    out.occlusionStrength = float(m.occlusionTexture.strength);
    out.emissive =
        textureRef(m.emissiveTexture.index, m.emissiveTexture.texCoord, m.emissiveTexture.extensions, where);
    readMaterialExtensions(m, out, where);
    return out;
}

float Loader::extensionNumber(const tinygltf::Value& object, const char* name, float fallback, float low,
                              float high, const std::string& where) const {
    if (!object.Has(name)) return fallback;
    const tinygltf::Value& v = object.Get(name);
    if (!v.IsNumber()) error(where + "." + name + " is not a number");
    const double x = v.GetNumberAsDouble();
    if (!std::isfinite(x) || x < low || x > high)
        error(where + "." + name + " is " + std::to_string(x) + ", outside [" + std::to_string(low) + ", " +
              (std::isinf(high) ? "infinity" : std::to_string(high)) + "]");
    return float(x);
}

glm::vec3 Loader::extensionColor(const tinygltf::Value& object, const char* name, glm::vec3 fallback,
                                 float high, const std::string& where, int count) const {
    if (!object.Has(name)) return fallback;
    const tinygltf::Value& c = object.Get(name);
    if (!c.IsArray() || c.ArrayLen() != size_t(count))
        error(where + "." + name + " is not " + (count == 4 ? "four" : "three") + " numbers");
    glm::vec3 out;
    for (int i = 0; i < count; ++i) {
        const tinygltf::Value& x = c.Get(i);
        const double v = x.IsNumber() ? x.GetNumberAsDouble() : -1.0;
        if (!std::isfinite(v) || v < 0 || v > double(high))
            error(where + "." + name + "[" + std::to_string(i) + "] is not a number in [0, " +
                  (std::isinf(high) ? std::string("infinity") : std::to_string(int(high))) + "]");
        if (i < 3) out[i] = float(v);
    }
    return out;
}

TextureRef Loader::extensionTextureRef(const tinygltf::Value& object, const char* name,
                                       const std::string& where) const {
    if (!object.Has(name)) return {};
    const tinygltf::Value& info = object.Get(name);
    const std::string what = where + "." + name;
    if (!info.IsObject()) error(what + " is not a textureInfo object");
    if (!info.Has("index") || !info.Get("index").IsInt()) error(what + " has no texture index");
    tinygltf::ExtensionMap extensions;
    if (info.Has("extensions") && info.Get("extensions").IsObject())
        for (const std::string& key : info.Get("extensions").Keys())
            extensions[key] = info.Get("extensions").Get(key);
    return textureRef(info.Get("index").GetNumberAsInt(), textureInfoTexCoord(info), extensions, what);
}

// The KHR_materials_* extensions that layer lobes on the core material or change its dielectric.
void Loader::readMaterialExtensions(const tinygltf::Material& m, Material& out,
                                    const std::string& where) const {
    constexpr float kInfinity = std::numeric_limits<float>::infinity();
    if (auto it = m.extensions.find("KHR_materials_ior"); it != m.extensions.end()) {
        const std::string what = where + " KHR_materials_ior";
        out.ior = extensionNumber(it->second, "ior", 1.5f, 0.0f, kInfinity, what);
        // The schema allows 0 (F0 = 1) and indices from 1 up: none between, which would be a medium faster
        // than light.
        if (out.ior > 0.0f && out.ior < 1.0f)
            error(what + ".ior is " + std::to_string(out.ior) + ": it must be 0 or at least 1");
    }
    if (auto it = m.extensions.find("KHR_materials_specular"); it != m.extensions.end()) {
        const std::string what = where + " KHR_materials_specular";
        const tinygltf::Value& e = it->second;
        out.specularFactor = extensionNumber(e, "specularFactor", 1.0f, 0.0f, 1.0f, what);
        out.specularColorFactor = extensionColor(e, "specularColorFactor", glm::vec3(1.0f), kInfinity, what);
        out.specular = extensionTextureRef(e, "specularTexture", what);
        out.specularColor = extensionTextureRef(e, "specularColorTexture", what);
    }
    if (auto it = m.extensions.find("KHR_materials_clearcoat"); it != m.extensions.end()) {
        const std::string what = where + " KHR_materials_clearcoat";
        const tinygltf::Value& e = it->second;
        out.clearcoatFactor = extensionNumber(e, "clearcoatFactor", 0.0f, 0.0f, 1.0f, what);
        out.clearcoatRoughnessFactor = extensionNumber(e, "clearcoatRoughnessFactor", 0.0f, 0.0f, 1.0f, what);
        out.clearcoat = extensionTextureRef(e, "clearcoatTexture", what);
        out.clearcoatRoughness = extensionTextureRef(e, "clearcoatRoughnessTexture", what);
        out.clearcoatNormal = extensionTextureRef(e, "clearcoatNormalTexture", what);
        if (e.Has("clearcoatNormalTexture")) {
            const tinygltf::Value& normal = e.Get("clearcoatNormalTexture");
            out.clearcoatNormalScale =
                extensionNumber(normal, "scale", 1.0f, -std::numeric_limits<float>::max(),
                                std::numeric_limits<float>::max(), what + ".clearcoatNormalTexture");
        }
    }
    if (auto it = m.extensions.find("KHR_materials_sheen"); it != m.extensions.end()) {
        const std::string what = where + " KHR_materials_sheen";
        const tinygltf::Value& e = it->second;
        out.sheenColorFactor = extensionColor(e, "sheenColorFactor", glm::vec3(0.0f), 1.0f, what);
        out.sheenRoughnessFactor = extensionNumber(e, "sheenRoughnessFactor", 0.0f, 0.0f, 1.0f, what);
        out.sheenColor = extensionTextureRef(e, "sheenColorTexture", what);
        out.sheenRoughness = extensionTextureRef(e, "sheenRoughnessTexture", what);
    }
    if (auto it = m.extensions.find("KHR_materials_pbrSpecularGlossiness"); it != m.extensions.end()) {
        // The archived specular-glossiness model, in the terms of the ones above
        // (Material::specularGlossiness).
        const std::string what = where + " KHR_materials_pbrSpecularGlossiness";
        const tinygltf::Value& e = it->second;
        out.specularGlossiness = true;
        out.baseColorFactor =
            glm::vec4(extensionColor(e, "diffuseFactor", glm::vec3(1.0f), 1.0f, what, 4), 1.0f);
        if (e.Has("diffuseFactor") && e.Get("diffuseFactor").ArrayLen() == 4)
            out.baseColorFactor.a = float(e.Get("diffuseFactor").Get(3).GetNumberAsDouble());
        out.baseColor = extensionTextureRef(e, "diffuseTexture", what);
        out.metallicFactor = 0.0f;
        out.metallicRoughness = {};
        out.ior = 1.5f;
        out.specularFactor = 1.0f;
        out.specularColorFactor = extensionColor(e, "specularFactor", glm::vec3(1.0f), 1.0f, what) / 0.04f;
        out.specularColor = extensionTextureRef(e, "specularGlossinessTexture", what);
        out.glossinessFactor = extensionNumber(e, "glossinessFactor", 1.0f, 0.0f, 1.0f, what);
    }
    if (auto it = m.extensions.find("KHR_materials_transmission"); it != m.extensions.end()) {
        const std::string what = where + " KHR_materials_transmission";
        out.transmissionFactor = extensionNumber(it->second, "transmissionFactor", 0.0f, 0.0f, 1.0f, what);
        out.transmission = extensionTextureRef(it->second, "transmissionTexture", what);
    }
    if (auto it = m.extensions.find("KHR_materials_volume"); it != m.extensions.end()) {
        const std::string what = where + " KHR_materials_volume";
        const tinygltf::Value& e = it->second;
        out.thicknessFactor = extensionNumber(e, "thicknessFactor", 0.0f, 0.0f, kInfinity, what);
        out.thickness = extensionTextureRef(e, "thicknessTexture", what);
        out.attenuationDistance = extensionNumber(e, "attenuationDistance", kInfinity, 0.0f, kInfinity, what);
        if (out.attenuationDistance == 0.0f) error(what + ".attenuationDistance is 0: it must be positive");
        out.attenuationColor = extensionColor(e, "attenuationColor", glm::vec3(1.0f), 1.0f, what);
    }
}

SamplerDesc samplerDesc(const tinygltf::Sampler& s) {
    SamplerDesc d;
    auto wrap = [](int mode) {
        switch (mode) {
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
            return WrapMode::ClampToEdge;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
            return WrapMode::MirroredRepeat;
        default:
            return WrapMode::Repeat;
        }
    };
    d.wrapU = wrap(s.wrapS);
    d.wrapV = wrap(s.wrapT);
    d.magFilter = s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ? Filter::Nearest : Filter::Linear;
    switch (s.minFilter) {
    case TINYGLTF_TEXTURE_FILTER_NEAREST:
        d.minFilter = Filter::Nearest, d.mipFilter = MipFilter::None;
        break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR:
        d.minFilter = Filter::Linear, d.mipFilter = MipFilter::None;
        break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
        d.minFilter = Filter::Nearest, d.mipFilter = MipFilter::Nearest;
        break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST:
        d.minFilter = Filter::Linear, d.mipFilter = MipFilter::Nearest;
        break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
        d.minFilter = Filter::Nearest, d.mipFilter = MipFilter::Linear;
        break;
    default:
        d.minFilter = Filter::Linear, d.mipFilter = MipFilter::Linear;
        break; // unset: trilinear
    }
    d.maxAnisotropy = 8.0f;
    return d;
}

Scene Loader::build() {
    for (const std::string& e : m_.extensionsRequired)
        if (!kSupportedExtensions.count(e))
            error("requires the extension " + e + ", which Facet does not support" +
                  (e == "KHR_texture_basisu"
                       ? " (Debian 12 packages no Basis Universal transcoder, and Facet vendors none)"
                       : ""));
    for (const std::string& e : m_.extensionsUsed)
        if (!kSupportedExtensions.count(e))
            warnings_.push_back(file_ + ": uses the extension " + e + ", which is ignored");
    Scene scene;
    scene.materialVariants = variantNames();
    variantCount_ = scene.materialVariants.size();
    for (size_t i = 0; i < m_.images.size(); ++i) {
        const tinygltf::Image& img = m_.images[i];
        Image out;
        out.name = img.name.empty() ? img.uri : img.name;
        if (!img.image.empty()) {
            out.width = static_cast<uint32_t>(img.width);
            out.height = static_cast<uint32_t>(img.height);
            out.rgba = img.image;
        }
        scene.images.push_back(std::move(out));
    }
    for (size_t i = 0; i < m_.textures.size(); ++i) {
        const tinygltf::Texture& t = m_.textures[i];
        SceneTexture out;
        out.image = t.source;
        // tinygltf only warns when an image is missing or of a type it skips: a texture without its pixels
        // would draw a wrong picture. Images no texture uses cost nothing (the renderer never uploads them).
        if (t.source >= 0 && at(m_.images, t.source, "image").image.empty())
            error(imageLabel(m_.images[size_t(t.source)], t.source) + " could not be read (texture " +
                  std::to_string(i) + " uses it)");
        if (t.sampler >= 0)
            out.sampler = samplerDesc(at(m_.samplers, t.sampler, "sampler"));
        else
            out.sampler.maxAnisotropy = 8.0f;
        scene.textures.push_back(out);
    }
    for (size_t i = 0; i < m_.images.size(); ++i)
        if (scene.images[i].rgba.empty())
            warnings_.push_back(file_ + ": " + imageLabel(m_.images[i], int(i)) +
                                " could not be read; no texture uses it");
    for (size_t i = 0; i < m_.materials.size(); ++i) {
        scene.materials.push_back(buildMaterial(m_.materials[i], i));
        assignUvStreams(scene.materials.back(), i);
    }
    for (size_t i = 0; i < m_.meshes.size(); ++i) {
        Mesh mesh;
        mesh.name = m_.meshes[i].name;
        for (size_t p = 0; p < m_.meshes[i].primitives.size(); ++p) {
            const auto detached = detachedIndices_.find({i, p});
            Primitive prim = buildPrimitive(
                m_.meshes[i].primitives[p],
                detached != detachedIndices_.end() ? detached->second : m_.meshes[i].primitives[p].indices,
                "mesh " + std::to_string(i) + " primitive " + std::to_string(p));
            if (!prim.indices.empty()) mesh.primitives.push_back(std::move(prim));
        }
        scene.meshes.push_back(std::move(mesh));
    }
    for (const tinygltf::Camera& c : m_.cameras) {
        Camera out;
        out.name = c.name;
        if (c.type == "orthographic") {
            out.type = Camera::Type::Orthographic;
            out.xmag = float(c.orthographic.xmag);
            out.ymag = float(c.orthographic.ymag);
            out.znear = float(c.orthographic.znear);
            out.zfar = float(c.orthographic.zfar);
        } else {
            out.yfov = float(c.perspective.yfov);
            if (c.perspective.aspectRatio > 0) out.aspectRatio = float(c.perspective.aspectRatio);
            out.znear = float(c.perspective.znear);
            if (c.perspective.zfar > 0) out.zfar = float(c.perspective.zfar);
        }
        if (!(out.znear > 0.0f) && out.type == Camera::Type::Perspective)
            error("camera '" + c.name + "' has znear <= 0");
        scene.cameras.push_back(out);
    }
    for (const tinygltf::Light& l : m_.lights) {
        Light out;
        out.name = l.name;
        out.type = l.type == "point"  ? Light::Type::Point
                   : l.type == "spot" ? Light::Type::Spot
                                      : Light::Type::Directional;
        if (l.color.size() == 3) out.color = glm::vec3(l.color[0], l.color[1], l.color[2]);
        out.intensity = float(l.intensity);
        out.range = float(l.range);
        out.innerConeAngle = float(l.spot.innerConeAngle);
        out.outerConeAngle = float(l.spot.outerConeAngle);
        scene.lights.push_back(out);
    }
    for (size_t i = 0; i < m_.nodes.size(); ++i) {
        const tinygltf::Node& n = m_.nodes[i];
        Node out;
        out.name = n.name;
        if (n.matrix.size() == 16) {
            glm::mat4 m;
            for (int k = 0; k < 16; ++k)
                glm::value_ptr(m)[k] = float(n.matrix[size_t(k)]); // column-major, as glTF
            out.matrix = m;
        }
        if (n.translation.size() == 3)
            out.translation = glm::vec3(n.translation[0], n.translation[1], n.translation[2]);
        if (n.rotation.size() == 4)
            out.rotation = glm::quat(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]),
                                     float(n.rotation[2]));
        if (n.scale.size() == 3) out.scale = glm::vec3(n.scale[0], n.scale[1], n.scale[2]);
        if (n.mesh >= 0) at(m_.meshes, n.mesh, "mesh"), out.mesh = n.mesh;
        if (n.camera >= 0) at(m_.cameras, n.camera, "camera"), out.camera = n.camera;
        if (auto it = n.extensions.find("KHR_lights_punctual");
            it != n.extensions.end() && it->second.Has("light")) {
            out.light = it->second.Get("light").GetNumberAsInt();
            at(m_.lights, out.light, "light");
        }
        for (int c : n.children) at(m_.nodes, c, "node"), out.children.push_back(c);
        out.weights = defaultWeights(n, i);
        if (n.skin >= 0) at(m_.skins, n.skin, "skin"), out.skin = n.skin;
        scene.nodes.push_back(std::move(out));
    }
    for (size_t i = 0; i < m_.skins.size(); ++i) scene.skins.push_back(buildSkin(i));
    for (size_t i = 0; i < scene.nodes.size(); ++i) checkSkinnedNode(scene, i);
    for (size_t i = 0; i < m_.animations.size(); ++i) scene.animations.push_back(buildAnimation(scene, i));
    // After every glTF node, so that node indices stay the file's.
    for (size_t i = 0; i < m_.nodes.size(); ++i)
        if (auto it = m_.nodes[i].extensions.find("EXT_mesh_gpu_instancing");
            it != m_.nodes[i].extensions.end())
            addGpuInstances(scene, i, it->second);
    // Every node has at most one parent and the graph has no cycles: a forest.
    for (size_t i = 0; i < scene.nodes.size(); ++i)
        for (int c : scene.nodes[i].children) {
            Node& child = scene.nodes[static_cast<size_t>(c)];
            if (child.parent >= 0 || size_t(c) == i)
                error("node " + std::to_string(c) + " has more than one parent or is its own child");
            child.parent = static_cast<int>(i);
        }
    // With one parent each, a node is in a cycle exactly when no walk down from the parentless nodes
    // reaches it. Iterative, so that a hierarchy 100,000 deep costs no stack.
    std::vector<bool> reached(scene.nodes.size(), false);
    std::vector<int> pending;
    for (size_t i = 0; i < scene.nodes.size(); ++i)
        if (scene.nodes[i].parent < 0) pending.push_back(static_cast<int>(i));
    while (!pending.empty()) {
        const int n = pending.back();
        pending.pop_back();
        reached[static_cast<size_t>(n)] = true;
        for (int c : scene.nodes[static_cast<size_t>(n)].children) pending.push_back(c);
    }
    for (size_t i = 0; i < scene.nodes.size(); ++i)
        if (!reached[i]) error("the node hierarchy has a cycle through node " + std::to_string(i));
    const int sceneIndex = m_.defaultScene >= 0 ? m_.defaultScene : (m_.scenes.empty() ? -1 : 0);
    if (sceneIndex >= 0) {
        for (int r : at(m_.scenes, sceneIndex, "scene").nodes) {
            at(m_.nodes, r, "node");
            if (scene.nodes[static_cast<size_t>(r)].parent >= 0)
                error("scene root " + std::to_string(r) + " has a parent");
            scene.roots.push_back(r);
        }
    } else {
        for (size_t i = 0; i < scene.nodes.size(); ++i)
            if (scene.nodes[i].parent < 0) scene.roots.push_back(static_cast<int>(i));
    }
    scene.touch();
    return scene;
}

void Loader::readSkinning(int joints, int weights, int set, const std::string& where, size_t count,
                          std::vector<glm::uvec4>& jointsOut, std::vector<glm::vec4>& weightsOut) const {
    const std::string jointsName = "JOINTS_" + std::to_string(set),
                      weightsName = "WEIGHTS_" + std::to_string(set);
    if ((joints < 0) != (weights < 0))
        error(where + " has " +
              (joints < 0 ? weightsName + " without " + jointsName : jointsName + " without " + weightsName));
    if (joints < 0) return;
    const tinygltf::Accessor& j = at(m_.accessors, joints, "accessor");
    if (j.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        j.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
        error(where + " " + jointsName + " must be unsigned bytes or shorts, not component type " +
              std::to_string(j.componentType));
    const tinygltf::Accessor& w = at(m_.accessors, weights, "accessor");
    if (w.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !w.normalized)
        error(where + " " + weightsName + " must be floats or normalised integers");
    const std::vector<float> jv = readFloats(joints, 4, where + " " + jointsName);
    const std::vector<float> wv = readFloats(weights, 4, where + " " + weightsName);
    if (jv.size() / 4 != count || wv.size() / 4 != count)
        error(where + " " + jointsName + " or " + weightsName + " has a different count than POSITION");
    jointsOut.resize(count);
    weightsOut.resize(count);
    for (size_t v = 0; v < count; ++v)
        for (int c = 0; c < 4; ++c) {
            jointsOut[v][c] = uint32_t(jv[v * 4 + size_t(c)]);
            const float weight = wv[v * 4 + size_t(c)];
            if (weight < 0.0f)
                error(where + " " + weightsName + ": vertex " + std::to_string(v) + " has a negative weight");
            weightsOut[v][c] = weight;
        }
}

// Each vertex's weights over both sets sum to one. A vertex whose weights are all zero follows its first
// joint alone (glTF leaves it undefined; the skinned position would otherwise collapse to the origin).
void Loader::normaliseWeights(Primitive& p, const std::string& where) const {
    if (p.weights0.empty()) return;
    size_t unweighted = 0;
    for (size_t v = 0; v < p.weights0.size(); ++v) {
        float sum = p.weights0[v].x + p.weights0[v].y + p.weights0[v].z + p.weights0[v].w;
        if (!p.weights1.empty()) sum += p.weights1[v].x + p.weights1[v].y + p.weights1[v].z + p.weights1[v].w;
        if (sum > 0.0f) {
            p.weights0[v] /= sum;
            if (!p.weights1.empty()) p.weights1[v] /= sum;
            continue;
        }
        ++unweighted;
        p.weights0[v] = glm::vec4(1, 0, 0, 0);
    }
    if (unweighted)
        warnings_.push_back(file_ + ": " + where + ": " + std::to_string(unweighted) +
                            " vertices have joint weights summing to zero; each follows its first joint");
}

void Loader::readMorphTargets(const tinygltf::Primitive& p, const std::string& where, size_t count,
                              Primitive& out) const {
    for (size_t t = 0; t < p.targets.size(); ++t) {
        MorphTarget target;
        const std::string name = where + " morph target " + std::to_string(t);
        for (const auto& [attribute, accessor] : p.targets[t]) {
            std::vector<glm::vec3>* into = attribute == "POSITION"  ? &target.positions
                                           : attribute == "NORMAL"  ? &target.normals
                                           : attribute == "TANGENT" ? &target.tangents
                                                                    : nullptr;
            if (!into) {
                warnings_.push_back(file_ + ": " + name + " displaces " + printable(attribute) +
                                    ", which Facet does not morph; ignored");
                continue;
            }
            const std::vector<float> v = readFloats(accessor, 3, name + " " + attribute);
            if (v.size() / 3 != count)
                error(name + " " + attribute + " has " + std::to_string(v.size() / 3) +
                      " displacements for " + std::to_string(count) + " vertices");
            into->resize(count);
            if (count) std::memcpy(into->data(), v.data(), v.size() * sizeof(float));
        }
        for (const glm::vec3& d : target.positions) target.positionBounds.add(d);
        out.targets.push_back(std::move(target));
    }
}

// KHR_materials_variants' names, from the file's root extension.
std::vector<std::string> Loader::variantNames() const {
    std::vector<std::string> names;
    const auto it = m_.extensions.find("KHR_materials_variants");
    if (it == m_.extensions.end()) return names;
    if (!it->second.Has("variants") || !it->second.Get("variants").IsArray())
        error("KHR_materials_variants has no variants array");
    const tinygltf::Value& variants = it->second.Get("variants");
    for (size_t i = 0; i < variants.ArrayLen(); ++i) {
        const tinygltf::Value& v = variants.Get(int(i));
        if (!v.IsObject() || !v.Has("name") || !v.Get("name").IsString())
            error("KHR_materials_variants variant " + std::to_string(i) + " has no name");
        names.push_back(v.Get("name").Get<std::string>());
    }
    return names;
}

void Loader::decodeDracoPrimitive(const tinygltf::Primitive& p, int indices, const std::string& where) const {
    const std::string what = where + " KHR_draco_mesh_compression";
#if FACET_HAS_DRACO
    const tinygltf::Value& e = p.extensions.at("KHR_draco_mesh_compression");
    if (!e.Has("bufferView") || !e.Get("bufferView").IsInt()) error(what + " has no bufferView");
    const int viewIndex = e.Get("bufferView").GetNumberAsInt();
    const tinygltf::BufferView& view = at(m_.bufferViews, viewIndex, "bufferView");
    const tinygltf::Buffer& buffer = at(m_.buffers, view.buffer, "buffer");
    if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset)
        error(what + ": bufferView " + std::to_string(viewIndex) + " reaches beyond its buffer");
    if (!e.Has("attributes") || !e.Get("attributes").IsObject()) error(what + " has no attributes");
    const tinygltf::Value& ids = e.Get("attributes");
    std::vector<std::pair<int, int>> wanted;
    std::vector<std::pair<int, int>> accessorOf; // (Draco id, accessor)
    for (const std::string& name : ids.Keys()) {
        const auto attribute = p.attributes.find(name);
        if (attribute == p.attributes.end())
            error(what + " compresses " + name + ", which the primitive's attributes do not name");
        if (!ids.Get(name).IsInt()) error(what + "." + name + " is not an attribute id");
        const int id = ids.Get(name).GetNumberAsInt();
        wanted.emplace_back(id, componentCount(at(m_.accessors, attribute->second, "accessor").type));
        accessorOf.emplace_back(id, attribute->second);
    }
    detail::DracoPrimitive decoded;
    const std::string problem =
        detail::decodeDraco({buffer.data.data() + view.byteOffset, view.byteLength}, wanted, decoded);
    if (!problem.empty()) error(what + ": bufferView " + std::to_string(viewIndex) + " " + problem);
    for (const auto& [id, accessor] : accessorOf) dracoValues_[accessor] = decoded.attributes.at(id);
    if (indices >= 0) {
        dracoIndexAccessor_ = indices;
        dracoIndices_ = std::move(decoded.indices);
    }
#else
    (void)indices;
    // Without a decoder only the uncompressed fallback a file may carry (when it lists the extension as used,
    // not required) can be drawn; accessors without data would draw zeros.
    for (const auto& [name, accessor] : p.attributes)
        if (at(m_.accessors, accessor, "accessor").bufferView < 0)
            error(what + ": " + name +
                  " has no uncompressed data and this build has no Draco decoder (Debian: "
                  "libdraco-dev, which scripts/install-deps installs)");
#endif
}

// Only for primitives some of whose materials (the base one or a variant's) have a normal map: MikkTSpace's
// frames from the map's texture coordinates, as the specification asks.
void Loader::generateMissingTangents(Primitive& p, const std::string& where) const {
    if (!p.tangents.empty()) return;
    std::vector<int> materials{p.baseMaterial};
    for (const VariantMaterial& v : p.variantMaterials) materials.push_back(v.material);
    for (const int m : materials) {
        if (m < 0) continue;
        const int stream = normalMapStreams_[size_t(m)];
        if (stream < 0) continue;
        if (!detail::generateTangents(p, uint32_t(stream)).generated)
            warnings_.push_back(
                file_ + ": " + where + " has a normal map but no TANGENT, and TEXCOORD_" +
                std::to_string(uvStreams_[size_t(m)][size_t(stream)]) +
                " gives no usable frame; the shader derives one from screen-space derivatives");
        return;
    }
}

std::vector<VariantMaterial> Loader::variantMaterials(const tinygltf::Primitive& p,
                                                      const std::string& where) const {
    std::vector<VariantMaterial> out;
    const auto it = p.extensions.find("KHR_materials_variants");
    if (it == p.extensions.end()) return out;
    const std::string what = where + " KHR_materials_variants";
    if (!it->second.Has("mappings") || !it->second.Get("mappings").IsArray())
        error(what + " has no mappings array");
    const tinygltf::Value& mappings = it->second.Get("mappings");
    for (size_t i = 0; i < mappings.ArrayLen(); ++i) {
        const tinygltf::Value& m = mappings.Get(int(i));
        const std::string mapping = what + " mapping " + std::to_string(i);
        if (!m.IsObject() || !m.Has("material") || !m.Get("material").IsInt() || !m.Has("variants") ||
            !m.Get("variants").IsArray())
            error(mapping + " needs a material and a variants array");
        const int material = m.Get("material").GetNumberAsInt();
        at(m_.materials, material, "material");
        const tinygltf::Value& variants = m.Get("variants");
        for (size_t v = 0; v < variants.ArrayLen(); ++v) {
            const tinygltf::Value& index = variants.Get(int(v));
            if (!index.IsInt() || index.GetNumberAsInt() < 0 ||
                size_t(index.GetNumberAsInt()) >= variantCount_)
                error(mapping + " names variant " +
                      (index.IsInt() ? std::to_string(index.GetNumberAsInt()) : "?") + " (the file has " +
                      std::to_string(variantCount_) + ")");
            out.push_back({uint32_t(index.GetNumberAsInt()), material});
        }
    }
    return out;
}

Skin Loader::buildSkin(size_t index) const {
    const tinygltf::Skin& s = m_.skins[index];
    const std::string where =
        "skin " + std::to_string(index) + (s.name.empty() ? "" : " '" + printable(s.name) + "'");
    Skin out;
    out.name = s.name;
    if (s.joints.empty()) error(where + " has no joints");
    for (int j : s.joints) at(m_.nodes, j, "node"), out.joints.push_back(j);
    if (s.inverseBindMatrices < 0) {
        out.inverseBindMatrices.assign(out.joints.size(), glm::mat4(1.0f));
        return out;
    }
    const std::vector<float> m = readFloats(s.inverseBindMatrices, 16, where + " inverse bind matrices");
    if (m.size() / 16 < out.joints.size())
        error(where + " has " + std::to_string(m.size() / 16) + " inverse bind matrices for " +
              std::to_string(out.joints.size()) + " joints");
    out.inverseBindMatrices.resize(out.joints.size());
    for (size_t j = 0; j < out.joints.size(); ++j)
        std::memcpy(glm::value_ptr(out.inverseBindMatrices[j]), m.data() + j * 16, 16 * sizeof(float));
    return out;
}

// A skinned node's joint indices all name joints of its skin; a mesh with joints drawn by a node without a
// skin is drawn unskinned, with a warning.
void Loader::checkSkinnedNode(const Scene& scene, size_t node) const {
    const Node& n = scene.nodes[node];
    if (n.mesh < 0) return;
    const Mesh& mesh = scene.meshes[size_t(n.mesh)];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
        const Primitive& prim = mesh.primitives[p];
        if (prim.joints0.empty()) continue;
        if (n.skin < 0) {
            warnings_.push_back(file_ + ": node " + std::to_string(node) + " draws mesh " +
                                std::to_string(n.mesh) + ", whose primitive " + std::to_string(p) +
                                " has joints, without a skin; it is drawn unskinned");
            continue;
        }
        const size_t joints = scene.skins[size_t(n.skin)].joints.size();
        for (const auto* set : {&prim.joints0, &prim.joints1})
            for (size_t v = 0; v < set->size(); ++v)
                for (int c = 0; c < 4; ++c)
                    if ((*set)[v][c] >= joints)
                        error("node " + std::to_string(node) + " (skin " + std::to_string(n.skin) + ", " +
                              std::to_string(joints) + " joints) draws mesh " + std::to_string(n.mesh) +
                              " primitive " + std::to_string(p) + ", whose vertex " + std::to_string(v) +
                              " names joint " + std::to_string((*set)[v][c]));
    }
}

size_t Loader::morphTargetCount(int mesh) const {
    const tinygltf::Mesh& m = at(m_.meshes, mesh, "mesh");
    const size_t count = m.primitives.empty() ? 0 : m.primitives[0].targets.size();
    for (size_t p = 1; p < m.primitives.size(); ++p)
        if (m.primitives[p].targets.size() != count)
            error("mesh " + std::to_string(mesh) + ": primitive " + std::to_string(p) + " has " +
                  std::to_string(m.primitives[p].targets.size()) + " morph targets and primitive 0 has " +
                  std::to_string(count) + " (they must agree)");
    return count;
}

// The node's weights, else its mesh's, else zeros: one per morph target.
std::vector<float> Loader::defaultWeights(const tinygltf::Node& node, size_t index) const {
    if (node.mesh < 0) return {};
    const size_t targets = morphTargetCount(node.mesh);
    const std::vector<double>& mesh = m_.meshes[size_t(node.mesh)].weights;
    const std::vector<double>& given = node.weights.empty() ? mesh : node.weights;
    const std::string owner =
        node.weights.empty() ? "mesh " + std::to_string(node.mesh) : "node " + std::to_string(index);
    if (given.empty()) return std::vector<float>(targets, 0.0f);
    if (given.size() != targets)
        error(owner + " has " + std::to_string(given.size()) + " morph weights for " +
              std::to_string(targets) + " morph targets");
    std::vector<float> weights;
    for (double w : given) {
        if (!std::isfinite(w)) error(owner + ": a morph weight is NaN or infinite");
        weights.push_back(float(w));
    }
    return weights;
}

Animation Loader::buildAnimation(const Scene& scene, size_t index) const {
    const tinygltf::Animation& a = m_.animations[index];
    const std::string where =
        "animation " + std::to_string(index) + (a.name.empty() ? "" : " '" + printable(a.name) + "'");
    Animation out;
    out.name = a.name;
    out.samplers.resize(a.samplers.size());
    // A sampler's value size depends on the property its channels animate: read when a channel first uses it.
    std::vector<int> readFor(a.samplers.size(), -1);
    for (size_t c = 0; c < a.channels.size(); ++c) {
        const tinygltf::AnimationChannel& ch = a.channels[c];
        const std::string channel = where + " channel " + std::to_string(c);
        // tinygltf drops channels whose target has no node (the specification: ignore them); one left
        // without a node had no target at all.
        if (ch.target_node < 0) error(channel + " has no target");
        at(m_.nodes, ch.target_node, "node");
        const tinygltf::AnimationSampler& sampler = at(a.samplers, ch.sampler, "animation sampler");
        AnimationChannel result{uint32_t(ch.sampler), ch.target_node};
        const Node& node = scene.nodes[size_t(ch.target_node)];
        if (node.matrix)
            error(channel + " animates node " + std::to_string(ch.target_node) +
                  ", which has a matrix (animated nodes must use translation, rotation and scale)");
        uint32_t components = 0;
        if (ch.target_path == "translation") {
            result.property = AnimatedProperty::Translation, components = 3;
        } else if (ch.target_path == "rotation") {
            result.property = AnimatedProperty::Rotation, components = 4;
        } else if (ch.target_path == "scale") {
            result.property = AnimatedProperty::Scale, components = 3;
        } else if (ch.target_path == "weights") {
            result.property = AnimatedProperty::Weights, components = uint32_t(node.weights.size());
            if (components == 0)
                error(channel + " animates the morph weights of node " + std::to_string(ch.target_node) +
                      ", whose mesh has no morph targets");
        } else {
            error(channel + " animates '" + printable(ch.target_path) + "', which is not a node property");
        }
        out.channels.push_back(result);
        AnimationSampler& samples = out.samplers[size_t(ch.sampler)];
        if (readFor[size_t(ch.sampler)] >= 0) {
            if (samples.components != components)
                error(channel + " uses sampler " + std::to_string(ch.sampler) + " for " + ch.target_path +
                      ", and another channel uses it for values of another size");
            continue;
        }
        readFor[size_t(ch.sampler)] = int(c);
        const std::string what = where + " sampler " + std::to_string(ch.sampler);
        if (sampler.interpolation == "LINEAR") {
            samples.interpolation = Interpolation::Linear;
        } else if (sampler.interpolation == "STEP") {
            samples.interpolation = Interpolation::Step;
        } else if (sampler.interpolation == "CUBICSPLINE") {
            samples.interpolation = Interpolation::CubicSpline;
        } else {
            error(what + ": unknown interpolation '" + printable(sampler.interpolation) + "'");
        }
        if (at(m_.accessors, sampler.input, "accessor").componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
            error(what + ": keyframe times must be floats");
        samples.times = readFloats(sampler.input, 1, what + " input");
        if (samples.times.empty()) error(what + ": has no keyframes");
        // The specification asks for strictly increasing times; the glTF validator accepts an input accessor
        // without a bufferView (all zeros), and exporters repeat a time to make a jump. A repeated time is
        // taken as that: the later key holds from that time on, and no interval of zero length is used.
        size_t repeated = 0;
        for (size_t k = 1; k < samples.times.size(); ++k) {
            if (samples.times[k] < samples.times[k - 1])
                error(what + ": keyframe times decrease (key " + std::to_string(k) + " at " +
                      std::to_string(samples.times[k]) + " s follows " +
                      std::to_string(samples.times[k - 1]) + " s)");
            repeated += samples.times[k] == samples.times[k - 1];
        }
        if (repeated)
            warnings_.push_back(file_ + ": " + what + ": " + std::to_string(repeated) +
                                " keyframe time(s) repeat the one before; the value jumps there");
        const bool cubic = samples.interpolation == Interpolation::CubicSpline;
        if (cubic && samples.times.size() < 2) error(what + ": CUBICSPLINE needs at least two keyframes");
        const bool weights = result.property == AnimatedProperty::Weights;
        samples.values = readFloats(sampler.output, weights ? 1 : int(components), what + " output");
        samples.components = components;
        const size_t expected = samples.times.size() * (cubic ? 3 : 1) * components;
        if (samples.values.size() != expected)
            error(what + ": has " + std::to_string(samples.values.size() / components) +
                  " output values for " + std::to_string(samples.times.size()) + " keyframes" +
                  (cubic ? " (CUBICSPLINE needs three a key)" : "") +
                  (weights ? " of " + std::to_string(components) + " morph targets" : ""));
        out.duration = std::max(out.duration, samples.times.back());
    }
    // Samplers no channel uses stay empty; no channel refers to them.
    return out;
}

// EXT_mesh_gpu_instancing: the node's mesh drawn once per instance, each instance's TRS applied before the
// node's own transform. Each instance becomes a child node carrying the mesh, so that every consumer of the
// scene (the GPU renderer's automatic instancing, the CPU reference, bounds, culling) sees them as it sees
// any repeated mesh.
void Loader::addGpuInstances(Scene& scene, size_t node, const tinygltf::Value& extension) const {
    const std::string where = "node " + std::to_string(node) + " EXT_mesh_gpu_instancing";
    if (scene.nodes[node].mesh < 0) error(where + ": the node has no mesh to instance");
    if (!extension.IsObject() || !extension.Has("attributes") || !extension.Get("attributes").IsObject())
        error(where + ": 'attributes' is missing or not an object");
    const tinygltf::Value& attributes = extension.Get("attributes");
    struct Attribute {
        const char* name;
        int components;
        std::vector<float> values;
    };
    Attribute trs[3] = {{"TRANSLATION", 3, {}}, {"ROTATION", 4, {}}, {"SCALE", 3, {}}};
    size_t count = 0;
    for (Attribute& a : trs) {
        if (!attributes.Has(a.name)) continue;
        const tinygltf::Value& index = attributes.Get(a.name);
        if (!index.IsInt()) error(where + ": attribute " + a.name + " is not an accessor index");
        a.values = readFloats(index.GetNumberAsInt(), a.components, where + " " + a.name);
        const size_t n = a.values.size() / size_t(a.components);
        if (count && n != count)
            error(where + ": attribute " + a.name + " has " + std::to_string(n) + " instances, the others " +
                  std::to_string(count));
        count = n;
    }
    if (count == 0) error(where + ": no TRANSLATION, ROTATION or SCALE attribute with instances");
    Node& instanced = scene.nodes[node];
    const int mesh = instanced.mesh;
    instanced.mesh = -1;
    for (size_t k = 0; k < count; ++k) {
        Node instance;
        instance.name = scene.nodes[node].name + " instance " + std::to_string(k);
        instance.mesh = mesh;
        if (!trs[0].values.empty()) instance.translation = glm::make_vec3(&trs[0].values[k * 3]);
        if (!trs[1].values.empty()) {
            const float* q = &trs[1].values[k * 4];
            const glm::quat rotation(q[3], q[0], q[1], q[2]);
            if (glm::length(rotation) < 1e-6f)
                error(where + ": instance " + std::to_string(k) + " has a zero rotation");
            instance.rotation = glm::normalize(rotation);
        }
        if (!trs[2].values.empty()) instance.scale = glm::make_vec3(&trs[2].values[k * 3]);
        scene.nodes[node].children.push_back(int(scene.nodes.size()));
        scene.nodes.push_back(std::move(instance));
    }
}

// stb refuses PNGs too large to decode with a generic reason; their header says what is wrong.
bool pngExtent(const unsigned char* bytes, int size, int& width, int& height) {
    static const unsigned char signature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (size < 24 || std::memcmp(bytes, signature, 8) != 0 || std::memcmp(bytes + 12, "IHDR", 4) != 0)
        return false;
    auto big = [&](int at) {
        return uint32_t(bytes[at]) << 24 | uint32_t(bytes[at + 1]) << 16 | uint32_t(bytes[at + 2]) << 8 |
               uint32_t(bytes[at + 3]);
    };
    width = int(std::min<uint32_t>(big(16), uint32_t(std::numeric_limits<int>::max())));
    height = int(std::min<uint32_t>(big(20), uint32_t(std::numeric_limits<int>::max())));
    return true;
}

// A PNG chunk whose declared length runs past the data: stb grows its buffer to the declared length before
// reading it (found by fuzz.gltf-import with -malloc_limit_mb=300: a 2x2 PNG asking for more than 300 MB),
// so such files are refused first. Empty for anything that is not a PNG.
std::string pngChunkProblem(const unsigned char* bytes, int size) {
    static const unsigned char signature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (size < 8 || std::memcmp(bytes, signature, 8) != 0) return {};
    size_t at = 8;
    const auto total = size_t(size);
    while (at + 12 <= total) {
        const uint32_t length = uint32_t(bytes[at]) << 24 | uint32_t(bytes[at + 1]) << 16 |
                                uint32_t(bytes[at + 2]) << 8 | uint32_t(bytes[at + 3]);
        if (length > total - at - 12)
            return "its PNG chunk at byte " + std::to_string(at) + " declares " + std::to_string(length) +
                   " bytes; " + std::to_string(total - at - 12) + " follow";
        if (std::memcmp(bytes + at + 4, "IEND", 4) == 0) break;
        at += 12 + size_t(length);
    }
    return {};
}

// tinygltf's image callback: decode with stb_image into 8-bit RGBA, with bounds on the size.
bool decodeImage(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                 const unsigned char* bytes, int size, void* user) {
    if (image->bufferView >= 0) {
        // tinygltf hands over a bufferView's range without checking it against its buffer.
        const auto& model = *static_cast<const tinygltf::Model*>(user);
        const tinygltf::BufferView& view = model.bufferViews.at(size_t(image->bufferView));
        const size_t available = model.buffers.at(size_t(view.buffer)).data.size();
        if (view.byteOffset > available || view.byteLength > available - view.byteOffset) {
            *err = imageLabel(*image, index) + " reaches beyond its buffer (" +
                   std::to_string(view.byteOffset + view.byteLength) + " > " + std::to_string(available) +
                   " bytes)";
            return false;
        }
    }
    if (const std::string problem = pngChunkProblem(bytes, size); !problem.empty()) {
        *err = imageLabel(*image, index) + " cannot be decoded: " + problem;
        return false;
    }
    int w = 0, h = 0, channels = 0;
    const bool known = stbi_info_from_memory(bytes, size, &w, &h, &channels) != 0;
    if (!known && !pngExtent(bytes, size, w, h)) {
        *err = imageLabel(*image, index) + " cannot be decoded: " + stbi_failure_reason();
        return false;
    }
    if (w <= 0 || h <= 0 || uint32_t(w) > kMaxImageExtent || uint32_t(h) > kMaxImageExtent ||
        uint64_t(w) * uint64_t(h) > kMaxImagePixels) {
        *err = imageLabel(*image, index) + " is " + std::to_string(w) + "x" + std::to_string(h) +
               "; Facet loads images of 1 to " + std::to_string(kMaxImageExtent) + " pixels a side and " +
               std::to_string(kMaxImagePixels) + " in all";
        return false;
    }
    stbi_uc* pixels = known ? stbi_load_from_memory(bytes, size, &w, &h, &channels, 4) : nullptr;
    if (!pixels) {
        *err = imageLabel(*image, index) + " cannot be decoded: " + stbi_failure_reason();
        return false;
    }
    image->width = w;
    image->height = h;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
    stbi_image_free(pixels);
    return true;
}

// tinygltf's own reader sizes its buffer by seeking to the end of the stream: for a folder (a buffer URI that
// percent-decodes to nothing names the model's own folder) that gives -1, and a request for 2^63 bytes.
bool readExternalFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
    try {
        *out = detail::readFileBytes(path);
        return true;
    } catch (const Error&) {
        // Not e.what(): the path may hold a NUL, which would end the message there.
        if (err) *err += "not a regular file, or unreadable\n";
        return false;
    }
}

} // namespace

GltfLoadResult loadGltf(const std::filesystem::path& file) {
    std::vector<uint8_t> bytes = detail::readFileBytes(file);
    auto malformed = [&](const std::string& problem) {
        fail(ErrorCode::InvalidArgument, file.string() + ": " + problem);
    };
    if (bytes.empty()) malformed("is empty");
    if (bytes.size() > std::numeric_limits<uint32_t>::max())
        malformed("is 4 GiB or larger, beyond glTF's limit");
    const bool binary = file.extension() == ".glb" || file.extension() == ".GLB";
    GltfLoadResult result;
    if (binary) {
        if (const std::string problem = detail::glbContainerProblem(bytes); !problem.empty())
            malformed(problem);
        if (const size_t length = detail::glbLength(bytes); length < bytes.size()) {
            result.warnings.push_back(file.string() + ": " + std::to_string(bytes.size() - length) +
                                      " bytes after the GLB's declared length are ignored");
            bytes.resize(length);
        }
    }
    std::string_view json = binary
                                ? detail::glbJson(bytes)
                                : std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    if (const std::string problem = detail::jsonNestingProblem(json); !problem.empty()) malformed(problem);
    // What tinygltf would refuse of the compression extensions, taken out of the JSON first.
    detail::DetachedIndices dracoIndices;
    detail::FallbackBuffers meshoptFallbacks;
    std::string rewritten;
    if (std::optional<std::string> withoutDracoIndices = detail::detachDracoIndices(json, dracoIndices))
        rewritten = std::move(*withoutDracoIndices);
    if (std::optional<std::string> withPlaceholders = detail::emptyMeshoptFallbacks(
            rewritten.empty() ? json : std::string_view(rewritten), meshoptFallbacks))
        rewritten = std::move(*withPlaceholders);
    if (!rewritten.empty() && binary) {
        bytes = detail::withGlbJson(bytes, rewritten);
        json = detail::glbJson(bytes);
    } else if (!rewritten.empty()) {
        json = rewritten;
    }

    tinygltf::TinyGLTF parser;
    tinygltf::Model model;
    parser.SetImageLoader(decodeImage, &model);
    parser.SetFsCallbacks({&tinygltf::FileExists, &tinygltf::ExpandFilePath, &readExternalFile,
                           &tinygltf::WriteWholeFile, nullptr});
    parser.SetStoreOriginalJSONForExtrasAndExtensions(false);
    std::string err, warn;
    std::error_code ec;
    const std::string baseDir = std::filesystem::absolute(file, ec).parent_path().string();
    bool ok = false;
    try {
        ok = binary ? parser.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                                  static_cast<unsigned int>(bytes.size()), baseDir)
                    : parser.LoadASCIIFromString(&model, &err, &warn, json.data(),
                                                 static_cast<unsigned int>(json.size()), baseDir);
    } catch (const std::exception& e) {
        // tinygltf or its JSON parser may throw (allocation of a huge declared length, say): same report.
        ok = false;
        err = e.what();
    }
    if (!ok) {
        while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
        malformed(err.empty() ? std::string("not a valid glTF file") : printable(err));
    }
    if (!warn.empty()) result.warnings.push_back(file.string() + ": " + printable(warn));
#if FACET_HAS_MESHOPT
    if (const std::string problem = detail::decodeMeshoptViews(model, meshoptFallbacks); !problem.empty())
        malformed(problem);
#else
    // Without a decoder only the uncompressed copy a file may carry (when it lists the extension as used, not
    // required) can be drawn.
    if (!meshoptFallbacks.empty())
        malformed("buffer " + std::to_string(meshoptFallbacks.begin()->first) +
                  " is an EXT_meshopt_compression fallback without data, and this build has no meshoptimizer "
                  "decoder (Debian: libmeshoptimizer-dev, which scripts/install-deps installs)");
#endif
    Loader loader(file, model, result.warnings, std::move(dracoIndices));
    try {
        result.scene = loader.build();
    } catch (const std::bad_alloc&) {
        fail(ErrorCode::InvalidArgument, file.string() + ": declares more data than can be loaded");
    }
    return result;
}

} // namespace facet::renderer
