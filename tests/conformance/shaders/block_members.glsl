// The member types a block can hold, in seven groups (GROUP 1..7), declared as a push-constant block (PUSH), a
// std140 uniform block (UNIFORM) or a std430 storage block (neither). copyMembers() writes every component of
// every member, in declaration order (array elements, then matrix columns, then components), as 32-bit words
// into `copied`, so that a test can compare each one with the bytes it wrote where the layout rules put it.
// test_block_members.cpp holds the same groups in C++; the two lists must agree.
#pragma once

#ifndef GROUP
#define GROUP 1
#endif

struct Inner {
    float x;
    vec3 v;
    int k;
    uvec2 p;
};

// Groups 1-4 and 7 reach OpenGL's push constants as plain uniforms; 5 and 6 (3-row matrices, arrays of 3-vectors,
// a struct; bools are uints in a block, which plain uniforms take) through the storage-buffer emulation.
#if GROUP == 1
// The pattern a compute blur used, whose `step` (a GLSL built-in's name) OpenGL once lost, then integer vectors.
#define MEMBERS ivec2 step; ivec2 size; int i1; ivec3 i3; ivec4 i4; uint u1; uvec2 u2; uvec3 u3; uint u1b; uvec4 u4;
#define COPY put(at, members.step); put(at, members.size); put(at, members.i1); put(at, members.i3); put(at, members.i4); \
    put(at, members.u1); put(at, members.u2); put(at, members.u3); put(at, members.u1b); put(at, members.u4);
#elif GROUP == 2
#define MEMBERS float f1; vec2 f2; vec3 f3; float f1b; vec4 f4; vec2 f2b; float f1c; vec3 f3b;
#define COPY put(at, members.f1); put(at, members.f2); put(at, members.f3); put(at, members.f1b); put(at, members.f4); \
    put(at, members.f2b); put(at, members.f1c); put(at, members.f3b);
#elif GROUP == 3
#define MEMBERS mat2 m2; mat4 m4; mat2x4 m24; float after;
#define COPY put(at, members.m2); put(at, members.m4); put(at, members.m24); put(at, members.after);
#elif GROUP == 4
#define MEMBERS float fa[3]; vec2 va[2]; int ia[2]; uvec4 ua[2]; vec4 v4a[2];
#define COPY for (int i = 0; i < 3; ++i) put(at, members.fa[i]); \
    for (int i = 0; i < 2; ++i) put(at, members.va[i]); for (int i = 0; i < 2; ++i) put(at, members.ia[i]); \
    for (int i = 0; i < 2; ++i) put(at, members.ua[i]); for (int i = 0; i < 2; ++i) put(at, members.v4a[i]);
#elif GROUP == 5
#define MEMBERS mat3 m3; mat2x3 m23; mat3x2 m32; float after;
#define COPY put(at, members.m3); put(at, members.m23); put(at, members.m32); put(at, members.after);
#elif GROUP == 6
#define MEMBERS bool b1; bool b2; Inner inner; float tail; ivec3 i3a[2]; bool b3;
#define COPY put(at, members.b1); put(at, members.b2); put(at, members.inner); put(at, members.tail); \
    for (int i = 0; i < 2; ++i) put(at, members.i3a[i]); put(at, members.b3);
#else
// As large as a push-constant block may be (kMaxPushConstantBytes).
#define MEMBERS vec4 data[8];
#define COPY for (int i = 0; i < 8; ++i) put(at, members.data[i]);
#endif

#if defined(PUSH)
layout(push_constant) uniform Members { MEMBERS } members;
#elif defined(UNIFORM)
layout(std140, set = 0, binding = 1) uniform Members { MEMBERS } members;
#else
layout(std430, set = 0, binding = 1) readonly buffer Members { MEMBERS } members;
#endif

layout(std430, set = 0, binding = 0) writeonly buffer Copied {
    uint words[];
} copied;

// `at` is passed along rather than kept in a global: Mesa warns that a global counter is used uninitialised.
void put(inout uint at, uint v) {
    copied.words[at++] = v;
}
void put(inout uint at, int v) { put(at, uint(v)); }
void put(inout uint at, float v) { put(at, floatBitsToUint(v)); }
void put(inout uint at, bool v) { put(at, v ? 1u : 0u); }
void put(inout uint at, uvec2 v) { put(at, v.x); put(at, v.y); }
void put(inout uint at, uvec3 v) { put(at, v.xy); put(at, v.z); }
void put(inout uint at, uvec4 v) { put(at, v.xyz); put(at, v.w); }
void put(inout uint at, ivec2 v) { put(at, uvec2(v)); }
void put(inout uint at, ivec3 v) { put(at, uvec3(v)); }
void put(inout uint at, ivec4 v) { put(at, uvec4(v)); }
void put(inout uint at, vec2 v) { put(at, floatBitsToUint(v)); }
void put(inout uint at, vec3 v) { put(at, floatBitsToUint(v)); }
void put(inout uint at, vec4 v) { put(at, floatBitsToUint(v)); }
void put(inout uint at, mat2 m) { put(at, m[0]); put(at, m[1]); }
void put(inout uint at, mat3 m) { put(at, m[0]); put(at, m[1]); put(at, m[2]); }
void put(inout uint at, mat4 m) { put(at, m[0]); put(at, m[1]); put(at, m[2]); put(at, m[3]); }
void put(inout uint at, mat2x3 m) { put(at, m[0]); put(at, m[1]); }
void put(inout uint at, mat3x2 m) { put(at, m[0]); put(at, m[1]); put(at, m[2]); }
void put(inout uint at, mat2x4 m) { put(at, m[0]); put(at, m[1]); }
void put(inout uint at, Inner s) { put(at, s.x); put(at, s.v); put(at, s.k); put(at, s.p); }

void copyMembers() {
    uint at = 0u;
    COPY
}
