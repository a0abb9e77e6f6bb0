// What the GL context has bound to its uniform-buffer points and texture units, so that command lists issue
// only the binds that change something. Bindings belong to the context, not to a command list, so the device
// owns the one cache. GL reuses the names of deleted objects, and a deleted object is unbound from the
// context: every deletion therefore empties the cache rather than letting a reused name look bound.
#pragma once

#include <array>
#include <glad/gl.h>

namespace facet::gl {

class GLBindingCache {
public:
    static constexpr GLuint kPoints = 96; // beyond this, binds are always issued

    // True when the bind must be issued; the cache then records it as done.
    bool uniformBuffer(GLuint point, GLuint buffer, GLintptr offset, GLsizeiptr size) {
        return exchange(uniformBuffers_, point, {buffer, offset, size});
    }
    bool storageBuffer(GLuint point, GLuint buffer, GLintptr offset, GLsizeiptr size) {
        return exchange(storageBuffers_, point, {buffer, offset, size});
    }
    bool texture(GLuint unit, GLuint texture) { return exchange(textures_, unit, texture); }
    // The program glUseProgram made current.
    bool program(GLuint program) {
        if (program_ == program) return false;
        program_ = program;
        return true;
    }
    bool sampler(GLuint unit, GLuint sampler) { return exchange(samplers_, unit, sampler); }
    // An image unit holds a texture's mip level; the level is part of what is bound.
    bool image(GLuint unit, GLuint texture, GLint mip) {
        return exchange(images_, unit, {texture, GLintptr(mip), 0});
    }

    void objectDeleted() {
        uniformBuffers_.fill({});
        storageBuffers_.fill({});
        images_.fill({});
        textures_.fill(0);
        samplers_.fill(0);
        program_ = 0;
        ++deletions_;
    }
    // Changes with every deletion: vertex-array caches compare it to know their recorded names still hold.
    unsigned long long deletions() const { return deletions_; }

private:
    struct Range {
        GLuint buffer = 0;
        GLintptr offset = 0;
        GLsizeiptr size = 0;
        bool operator==(const Range&) const = default;
    };
    template <class Value>
    static bool exchange(std::array<Value, kPoints>& slots, GLuint index, const Value& value) {
        if (index >= kPoints) return true;
        if (slots[index] == value) return false;
        slots[index] = value;
        return true;
    }
    std::array<Range, kPoints> uniformBuffers_{};
    std::array<Range, kPoints> storageBuffers_{};
    std::array<Range, kPoints> images_{}; // texture, mip
    std::array<GLuint, kPoints> textures_{};
    std::array<GLuint, kPoints> samplers_{};
    GLuint program_ = 0;
    unsigned long long deletions_ = 0;
};

} // namespace facet::gl
