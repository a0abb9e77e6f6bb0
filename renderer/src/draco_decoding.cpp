#include "draco_decoding.hpp"

#include <draco/compression/decode.h>

namespace facet::renderer::detail {

std::string decodeDraco(std::span<const unsigned char> bytes,
                        const std::vector<std::pair<int, int>>& attributes, DracoPrimitive& out) {
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    const auto type = draco::Decoder::GetEncodedGeometryType(&buffer);
    if (!type.ok()) return "does not decode: " + type.status().error_msg_string();
    if (type.value() != draco::TRIANGULAR_MESH) return "holds a point cloud, not a triangle mesh";
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) return "does not decode: " + decoded.status().error_msg_string();
    const draco::Mesh& mesh = *decoded.value();
    out.vertexCount = mesh.num_points();
    out.indices.resize(size_t(mesh.num_faces()) * 3);
    for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f)
        for (int c = 0; c < 3; ++c) out.indices[size_t(f.value()) * 3 + size_t(c)] = mesh.face(f)[c].value();
    for (const auto& [id, components] : attributes) {
        const draco::PointAttribute* attribute = mesh.GetAttributeByUniqueId(uint32_t(id));
        if (!attribute) return "has no attribute of id " + std::to_string(id);
        if (attribute->num_components() < components)
            return "attribute " + std::to_string(id) + " has " + std::to_string(attribute->num_components()) +
                   " components, not " + std::to_string(components);
        std::vector<float>& values = out.attributes[id];
        values.resize(size_t(out.vertexCount) * size_t(components));
        for (draco::PointIndex p(0); p < mesh.num_points(); ++p)
            if (!attribute->ConvertValue<float>(attribute->mapped_index(p), int8_t(components),
                                                values.data() + size_t(p.value()) * size_t(components)))
                return "attribute " + std::to_string(id) + " does not convert to floats";
    }
    return {};
}

} // namespace facet::renderer::detail
