#include "environment_exr.hpp"

#include "facet/error.hpp"

#if FACET_HAS_OPENEXR
#include <Imath/ImathBox.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <cstring>
#include <exception>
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

} // namespace

PanoramaLoad readOpenExr(const std::filesystem::path& file, const std::vector<uint8_t>& bytes) {
    try {
        MemoryStream stream(file, bytes);
        Imf::InputFile input(stream);
        const Imath::Box2i window = input.header().dataWindow();
        const int64_t width = int64_t(window.max.x) - window.min.x + 1;
        const int64_t height = int64_t(window.max.y) - window.min.y + 1;
        if (width <= 0 || height <= 0 || width > kMaxPanoramaWidth || height > kMaxPanoramaWidth)
            fail(ErrorCode::InvalidArgument, file.string() + ": declares a data window of " +
                                                 std::to_string(width) + "x" + std::to_string(height) +
                                                 " texels");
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
