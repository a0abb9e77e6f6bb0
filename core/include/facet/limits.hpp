// Every fixed limit of Facet's RHI in one place. These are Facet's own bounds, the same on every device;
// what a particular device allows is in Capabilities::limits.
#pragma once

#include <cstdint>

namespace facet {

// Descriptor sets (Vulkan) a shader may use; OpenGL flattens them into one namespace per resource kind.
inline constexpr uint32_t kMaxBindingSets = 4;
// Bindings per set, so that a set's bound resources fit one 64-bit mask.
inline constexpr uint32_t kMaxBindingsPerSet = 64;
// Vertex buffer slots a pipeline's vertex layout may name.
inline constexpr uint32_t kMaxVertexBufferSlots = 16;
// Push-constant bytes: the 128 every Vulkan device guarantees (on OpenGL plain uniforms, or a storage
// buffer).
inline constexpr uint32_t kMaxPushConstantBytes = 128;
// Colour attachments of one render pass or graphics pipeline.
inline constexpr uint32_t kMaxColorAttachments = 8;
// How deep CommandList::pushDebugGroup may nest: both APIs guarantee at least 64 levels.
inline constexpr uint32_t kMaxDebugGroupDepth = 64;
// The largest value an integer colour format is cleared to: clear values are floats, exact up to 2^24.
inline constexpr uint32_t kMaxIntegerClear = 1u << 24;

} // namespace facet
