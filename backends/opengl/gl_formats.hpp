// Facet enums in OpenGL terms.
#pragma once

#include "facet/descriptions.hpp"

#include <glad/gl.h>

namespace facet::gl {

struct GLFormat {
    GLenum internalFormat;
    GLenum format; // external format for uploads and reads
    GLenum type;
};

const GLFormat& glFormat(Format format);
GLenum glCompare(CompareOp op);
GLenum glBlendFactor(BlendFactor factor);
GLenum glBlendOp(BlendOp op);
GLenum glWrap(WrapMode mode);
GLenum glStencilOp(StencilOp op);
GLenum glMinFilter(Filter filter, MipFilter mip);
GLenum glTopology(PrimitiveTopology topology);

struct GLVertexFormat {
    GLint components;
    GLenum type;
    GLboolean normalized;
    bool integer; // glVertexArrayAttribIFormat
};
GLVertexFormat glVertexFormat(VertexFormat format);

} // namespace facet::gl
