#include "environment_exr.hpp"

#include "facet/error.hpp"
#include "panorama_shape.hpp"

#if FACET_HAS_OPENEXR
#include <Imath/ImathBox.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <cstring>
#include <exception>
#include <optional>
#include <string_view>
#include <utility>
#endif

namespace facet::renderer {

#if FACET_HAS_OPENEXR

const bool kOpenExrBuiltIn = true;

namespace {

// The file's bytes, already read, as an OpenEXR stream: a short read throws, so a truncated file fails.
class MemoryStream : public Imf::IStream {
public:
    MemoryStream(const std::filesystem::path& file, const std::vector<uint8_t>& bytes)
        : Imf::IStream(file.string().c_str()), bytes_(bytes) {}
    bool read(char c[], int n) override {
        if (n < 0 || uint64_t(n) > bytes_.size() - at_)
            throw std::runtime_error("the file ends before its data does (truncated?)");
        std::memcpy(c, bytes_.data() + at_, size_t(n));
        at_ += uint64_t(n);
        return at_ < bytes_.size();
    }
    uint64_t tellg() override { return at_; }
    void seekg(uint64_t pos) override {
        if (pos > bytes_.size()) throw std::runtime_error("an offset points beyond the end of the file");
        at_ = pos;
    }

private:
    const std::vector<uint8_t>& bytes_;
    uint64_t at_ = 0;
};

// OpenEXR 3.1 allocates what a header declares before it reads it: an attribute's size, and an offset table
// sized by the data window or the tiles. A few corrupt bytes could so ask for gigabytes. This walks the
// header first and says what is wrong, or returns an empty string: every attribute within the file, one
// part, a panorama's data window, and no more chunks than the file has room for offsets.
class HeaderWalk {
public:
    explicit HeaderWalk(const std::vector<uint8_t>& bytes) : bytes_(bytes) {}

    std::string problem() {
        if (bytes_.size() < 8) return "ends inside its header";
        const uint32_t flags = littleEndian32(&bytes_[4]); // the version number in its low byte
        if (flags & (kMultiPartFlag | kDeepFlag))
            return "is a multi-part or deep OpenEXR file; environments are single-part images";
        longestName_ = flags & kLongNamesFlag ? 255 : 31;
        at_ = 8;
        bool hasWindow = false, tiled = false;
        int32_t window[4] = {};
        uint32_t tile[2] = {};
        for (;;) {
            std::string name, type;
            if (std::string problem = readString(name); !problem.empty()) return problem;
            if (name.empty()) break;
            if (std::string problem = readString(type); !problem.empty()) return problem;
            int32_t size = 0;
            if (!readInt(size)) return "ends inside its header";
            if (size < 0 || uint64_t(size) > bytes_.size() - at_)
                return "its attribute '" + name + "' declares " + std::to_string(size) +
                       " bytes, beyond the end of the file";
            if (std::string problem = sizeProblem(name, type, size); !problem.empty()) return problem;
            const size_t value = at_;
            if (name == "dataWindow" && type == "box2i" && size == 16) {
                for (int32_t& v : window) readInt(v);
                hasWindow = true;
            } else if (name == "tiles" && type == "tiledesc" && size >= 8) {
                for (uint32_t& v : tile) readInt(v);
                tiled = true;
            }
            at_ = value + size_t(size);
        }
        if (!hasWindow) return "has no data window";
        const int64_t width = int64_t(window[2]) - window[0] + 1, height = int64_t(window[3]) - window[1] + 1;
        if (std::string shape = panoramaShapeProblem(width, height); !shape.empty())
            return "its data window " + shape;
        if (tiled) {
            if (tile[0] == 0 || tile[1] == 0) return "declares tiles of no size";
            const uint64_t tiles =
                ((uint64_t(width) + tile[0] - 1) / tile[0]) * ((uint64_t(height) + tile[1] - 1) / tile[1]);
            if (tiles * sizeof(uint64_t) > bytes_.size() - at_)
                return "declares " + std::to_string(tiles) + " tiles, more than the file has offsets for";
        }
        return {};
    }

private:
    // OpenEXR 3.1 reads a value of a fixed-size type by its type, whatever size the header gives it; a size
    // that disagrees would put it and this walk at different places in the header.
    static std::optional<int32_t> fixedSize(const std::string& type) {
        // clang-format off
        static const std::pair<std::string_view, int32_t> sizes[] = {
            {"box2i", 16}, {"box2f", 16}, {"v2i", 8}, {"v2f", 8}, {"v2d", 16}, {"v3i", 12}, {"v3f", 12},
            {"v3d", 24}, {"m33f", 36}, {"m33d", 72}, {"m44f", 64}, {"m44d", 128}, {"int", 4}, {"float", 4},
            {"double", 8}, {"rational", 8}, {"timecode", 8}, {"keycode", 28}, {"chromaticities", 32},
            {"compression", 1}, {"lineOrder", 1}, {"envmap", 1}, {"deepImageState", 1}, {"tiledesc", 9}};
        // clang-format on
        for (const auto& [name, size] : sizes)
            if (type == name) return size;
        return std::nullopt;
    }

    std::string sizeProblem(const std::string& name, const std::string& type, int32_t size) const {
        if (const std::optional<int32_t> fixed = fixedSize(type); fixed && *fixed != size)
            return "its attribute '" + name + "' of type " + type + " declares " + std::to_string(size) +
                   " bytes, not " + std::to_string(*fixed);
        if (type == "preview") {
            // OpenEXR allocates the width x height RGBA thumbnail the value's first eight bytes declare.
            if (size < 8) return "its preview attribute is shorter than its extent";
            const uint32_t extent[2] = {littleEndian32(&bytes_[at_]), littleEndian32(&bytes_[at_ + 4])};
            if (uint64_t(extent[0]) * extent[1] * 4 + 8 != uint64_t(size))
                return "its preview attribute declares " + std::to_string(extent[0]) + "x" +
                       std::to_string(extent[1]) + " texels in " + std::to_string(size) + " bytes";
        }
        if (type == "chlist") {
            // Read as OpenEXR does, entry by entry up to an empty name, whatever the size says.
            size_t at = at_;
            const size_t end = at_ + size_t(size);
            while (at < end && bytes_[at] != 0) {
                const size_t first = at;
                while (at < end && bytes_[at] != 0) ++at;
                if (at - first > longestName_)
                    return "names a channel longer than " + std::to_string(longestName_) + " characters";
                at += 1 + kChannelFields;
            }
            if (at + 1 != end)
                return "its channel list does not fill the " + std::to_string(size) + " bytes it declares";
        }
        return {};
    }

    static constexpr size_t kChannelFields = 16; // pixel type, linearity and padding, x and y sampling

    static uint32_t littleEndian32(const uint8_t* b) {
        return uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
    }

    static constexpr uint32_t kLongNamesFlag = 0x400, kDeepFlag = 0x800, kMultiPartFlag = 0x1000;

    std::string readString(std::string& text) {
        while (at_ < bytes_.size() && bytes_[at_] != 0) {
            if (text.size() == longestName_)
                return "has a header name longer than " + std::to_string(longestName_) + " characters";
            text += char(bytes_[at_++]);
        }
        return at_++ < bytes_.size() ? std::string() : std::string("ends inside its header");
    }
    template <typename Int>
    bool readInt(Int& value) {
        if (bytes_.size() - at_ < 4) return false;
        const uint32_t v = littleEndian32(&bytes_[at_]);
        std::memcpy(&value, &v, 4);
        at_ += 4;
        return true;
    }

    const std::vector<uint8_t>& bytes_;
    size_t at_ = 0;
    size_t longestName_ = 31;
};

} // namespace

PanoramaLoad readOpenExr(const std::filesystem::path& file, const std::vector<uint8_t>& bytes) {
    if (const std::string problem = HeaderWalk(bytes).problem(); !problem.empty())
        fail(ErrorCode::InvalidArgument, file.string() + ": " + problem);
    try {
        MemoryStream stream(file, bytes);
        Imf::InputFile input(stream);
        const Imath::Box2i window = input.header().dataWindow();
        const int64_t width = int64_t(window.max.x) - window.min.x + 1;
        const int64_t height = int64_t(window.max.y) - window.min.y + 1;
        if (const std::string shape = panoramaShapeProblem(width, height); !shape.empty())
            fail(ErrorCode::InvalidArgument, file.string() + ": its data window " + shape);
        const Imf::ChannelList& channels = input.header().channels();
        for (const char* name : {"R", "G", "B"})
            if (!channels.findChannel(name))
                fail(ErrorCode::InvalidArgument,
                     file.string() + ": has no " + name + " channel; environments are RGB images");
        PanoramaLoad load;
        load.panorama.width = uint32_t(width);
        load.panorama.height = uint32_t(height);
        load.panorama.texels.assign(size_t(width * height), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
        // The slices address texel (min.x, min.y) at the first element.
        char* origin = reinterpret_cast<char*>(load.panorama.texels.data()) -
                       (int64_t(window.min.y) * width + window.min.x) * int64_t(sizeof(glm::vec4));
        Imf::FrameBuffer frame;
        const char* names[] = {"R", "G", "B"};
        for (size_t c = 0; c < 3; ++c)
            frame.insert(names[c], Imf::Slice(Imf::FLOAT, origin + c * sizeof(float), sizeof(glm::vec4),
                                              sizeof(glm::vec4) * size_t(width)));
        input.setFrameBuffer(frame);
        input.readPixels(window.min.y, window.max.y);
        return load;
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        fail(ErrorCode::InvalidArgument, file.string() + ": cannot be decoded as OpenEXR: " + e.what());
    }
}

#else

const bool kOpenExrBuiltIn = false;

PanoramaLoad readOpenExr(const std::filesystem::path& file, const std::vector<uint8_t>&) {
    fail(ErrorCode::Unsupported, file.string() +
                                     ": is an OpenEXR image, and Facet was built without OpenEXR (install "
                                     "libopenexr-dev and configure again)");
}

#endif

} // namespace facet::renderer
