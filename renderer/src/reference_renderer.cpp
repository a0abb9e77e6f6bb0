#include "facet/renderer/reference_renderer.hpp"

#include "facet/error.hpp"
#include "facet/renderer/reference_brdf.hpp"
#include "facet/renderer/scene_lights.hpp"
#include "reference_environment.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace facet::renderer {
namespace {

using glm::dvec2;
using glm::dvec3;
using glm::dvec4;

double srgbToLinear(double v) {
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}
double linearToSrgb(double v) {
    return v <= 0.0031308 ? v * 12.92 : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

double wrap(double t, WrapMode mode) {
    switch (mode) {
    case WrapMode::Repeat:
        return t - std::floor(t);
    case WrapMode::MirroredRepeat: {
        const double m = std::fmod(std::fabs(t), 2.0);
        return m > 1.0 ? 2.0 - m : m;
    }
    case WrapMode::ClampToEdge:
    case WrapMode::ClampToBorder: // glTF has no border mode: imported materials never use it
        return std::clamp(t, 0.0, 1.0);
    }
    return t;
}

struct TextureSampler {
    const Image* image = nullptr;
    SamplerDesc sampler;
    // Bilinear on the base level, sRGB decoded per texel before filtering (as the GPU does).
    dvec4 sample(dvec2 uv, bool srgb) const {
        const int w = int(image->width), h = int(image->height);
        auto texel = [&](int x, int y) {
            auto clampOrWrap = [](int i, int n, WrapMode m) {
                if (m == WrapMode::ClampToEdge) return std::clamp(i, 0, n - 1);
                if (m == WrapMode::Repeat) return ((i % n) + n) % n;
                const int period = 2 * n, k = ((i % period) + period) % period;
                return k < n ? k : period - 1 - k;
            };
            x = clampOrWrap(x, w, sampler.wrapU);
            y = clampOrWrap(y, h, sampler.wrapV);
            const uint8_t* p = &image->rgba[(size_t(y) * size_t(w) + size_t(x)) * 4];
            dvec4 c(p[0] / 255.0, p[1] / 255.0, p[2] / 255.0, p[3] / 255.0);
            if (srgb) c = dvec4(srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b), c.a);
            return c;
        };
        const double u = wrap(uv.x, sampler.wrapU) * w - 0.5, v = wrap(uv.y, sampler.wrapV) * h - 0.5;
        const int x0 = int(std::floor(u)), y0 = int(std::floor(v));
        const double fx = u - x0, fy = v - y0;
        return glm::mix(glm::mix(texel(x0, y0), texel(x0 + 1, y0), fx),
                        glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), fx), fy);
    }
};

struct Vertex {
    dvec3 position, normal;
    dvec4 tangent{0.0};
    dvec2 uv0{0.0}, uv1{0.0};
    dvec4 color{1.0};
};

struct Triangle {
    std::array<uint32_t, 3> v;
    int material;
    bool hasTangents;
    bool mirrored; // the transform of its first vertex (its node's, or its skinning) flips winding
};

struct BvhNode {
    dvec3 min, max;
    uint32_t first = 0, count = 0; // leaf: triangles [first, first + count)
    uint32_t right = 0;            // inner: the left child follows this node
};

struct Hit {
    double t = std::numeric_limits<double>::infinity();
    uint32_t triangle = 0;
    double u = 0, v = 0;
};

class Tracer {
public:
    Tracer(const Scene& scene) : scene_(scene) {
        std::vector<glm::mat4> joints;
        for (size_t n = 0; n < scene.nodes.size(); ++n) {
            const Node& node = scene.nodes[n];
            if (node.mesh < 0) continue;
            const glm::dmat4 world(scene.world(int(n)));
            if (node.skin >= 0) scene.jointMatrices(node.skin, joints);
            for (const Primitive& p : scene.meshes[size_t(node.mesh)].primitives) {
                const auto base = uint32_t(vertices_.size());
                const bool skinned = node.skin >= 0 && !p.joints0.empty();
                std::vector<bool> flips(p.positions.size());
                for (size_t i = 0; i < p.positions.size(); ++i) {
                    // Morph in bind space, then skin (or place) the result: glTF's order.
                    dvec3 position(p.positions[i]), normal(p.normals[i]);
                    dvec3 tangent = p.tangents.empty() ? dvec3(0.0) : dvec3(p.tangents[i]);
                    for (size_t t = 0; t < p.targets.size() && t < node.weights.size(); ++t) {
                        const double w = node.weights[t];
                        const MorphTarget& target = p.targets[t];
                        if (!target.positions.empty()) position += w * dvec3(target.positions[i]);
                        if (!target.normals.empty()) normal += w * dvec3(target.normals[i]);
                        if (!target.tangents.empty()) tangent += w * dvec3(target.tangents[i]);
                    }
                    glm::dmat4 m = world;
                    if (skinned) {
                        m = glm::dmat4(0.0);
                        for (int c = 0; c < 4; ++c) {
                            m += double(p.weights0[i][c]) * glm::dmat4(joints[p.joints0[i][c]]);
                            if (!p.joints1.empty())
                                m += double(p.weights1[i][c]) * glm::dmat4(joints[p.joints1[i][c]]);
                        }
                    }
                    const glm::dmat3 linear(m);
                    Vertex v;
                    v.position = dvec3(m * dvec4(position, 1.0));
                    v.normal = glm::transpose(glm::inverse(linear)) * normal;
                    if (!p.tangents.empty()) v.tangent = dvec4(linear * tangent, p.tangents[i].w);
                    if (!p.uv0.empty()) v.uv0 = dvec2(p.uv0[i]);
                    if (!p.uv1.empty()) v.uv1 = dvec2(p.uv1[i]);
                    if (!p.colors.empty()) v.color = dvec4(p.colors[i]);
                    flips[i] = glm::determinant(linear) < 0;
                    vertices_.push_back(v);
                }
                for (size_t t = 0; t + 2 < p.indices.size(); t += 3)
                    triangles_.push_back(
                        {{base + p.indices[t], base + p.indices[t + 1], base + p.indices[t + 2]},
                         p.material,
                         !p.tangents.empty(),
                         bool(flips[p.indices[t]])});
            }
        }
        order_.resize(triangles_.size());
        for (uint32_t i = 0; i < order_.size(); ++i) order_[i] = i;
        centroids_.resize(triangles_.size());
        for (size_t i = 0; i < triangles_.size(); ++i)
            centroids_[i] =
                (position(triangles_[i], 0) + position(triangles_[i], 1) + position(triangles_[i], 2)) / 3.0;
        if (!triangles_.empty()) build(0, uint32_t(triangles_.size()));
        std::vector<Triangle> sorted;
        for (uint32_t i : order_) sorted.push_back(triangles_[i]);
        triangles_ = std::move(sorted);
    }

    const dvec3& position(const Triangle& t, int k) const { return vertices_[t.v[size_t(k)]].position; }
    const Triangle& triangle(uint32_t i) const { return triangles_[i]; }
    const Vertex& vertex(uint32_t i) const { return vertices_[i]; }

    // The closest triangle hit along the ray beyond tMin.
    Hit closest(const dvec3& origin, const dvec3& dir, double tMin) const {
        Hit hit;
        if (nodes_.empty()) return hit;
        const dvec3 inv(1.0 / dir.x, 1.0 / dir.y, 1.0 / dir.z);
        uint32_t stack[64];
        int top = 0;
        stack[top++] = 0;
        while (top) {
            const BvhNode& node = nodes_[stack[--top]];
            if (!slab(node, origin, inv, tMin, hit.t)) continue;
            if (node.count) {
                for (uint32_t i = node.first; i < node.first + node.count; ++i)
                    intersect(i, origin, dir, tMin, hit);
            } else {
                const uint32_t self = uint32_t(&node - nodes_.data());
                stack[top++] = node.right;
                stack[top++] = self + 1;
            }
        }
        return hit;
    }

private:
    uint32_t build(uint32_t first, uint32_t count) {
        const auto index = uint32_t(nodes_.size());
        nodes_.emplace_back();
        dvec3 mn(std::numeric_limits<double>::max()), mx(-std::numeric_limits<double>::max());
        dvec3 cmn = mn, cmx = mx;
        for (uint32_t i = first; i < first + count; ++i) {
            const Triangle& t = triangles_[order_[i]];
            for (int k = 0; k < 3; ++k) mn = glm::min(mn, position(t, k)), mx = glm::max(mx, position(t, k));
            cmn = glm::min(cmn, centroids_[order_[i]]), cmx = glm::max(cmx, centroids_[order_[i]]);
        }
        nodes_[index].min = mn;
        nodes_[index].max = mx;
        if (count <= 4) {
            nodes_[index].first = first;
            nodes_[index].count = count;
            return index;
        }
        const dvec3 extent = cmx - cmn;
        const int axis = extent.x > extent.y ? (extent.x > extent.z ? 0 : 2) : (extent.y > extent.z ? 1 : 2);
        const uint32_t half = count / 2;
        std::nth_element(order_.begin() + first, order_.begin() + first + half,
                         order_.begin() + first + count,
                         [&](uint32_t a, uint32_t b) { return centroids_[a][axis] < centroids_[b][axis]; });
        build(first, half);
        const uint32_t right = build(first + half, count - half);
        nodes_[index].right = right;
        return index;
    }

    static bool slab(const BvhNode& n, const dvec3& o, const dvec3& inv, double tMin, double tMax) {
        for (int a = 0; a < 3; ++a) {
            double t0 = (n.min[a] - o[a]) * inv[a], t1 = (n.max[a] - o[a]) * inv[a];
            if (t0 > t1) std::swap(t0, t1);
            tMin = std::max(tMin, t0);
            tMax = std::min(tMax, t1);
            if (tMax < tMin) return false;
        }
        return true;
    }

    void intersect(uint32_t index, const dvec3& o, const dvec3& d, double tMin, Hit& hit) const {
        const Triangle& tri = triangles_[index];
        const dvec3 e1 = position(tri, 1) - position(tri, 0), e2 = position(tri, 2) - position(tri, 0);
        const dvec3 p = glm::cross(d, e2);
        const double det = glm::dot(e1, p);
        if (std::fabs(det) < 1e-300) return; // zero-area or edge-on
        const double invDet = 1.0 / det;
        const dvec3 s = o - position(tri, 0);
        const double u = glm::dot(s, p) * invDet;
        if (u < 0 || u > 1) return;
        const dvec3 q = glm::cross(s, e1);
        const double v = glm::dot(d, q) * invDet;
        if (v < 0 || u + v > 1) return;
        const double t = glm::dot(e2, q) * invDet;
        if (t > tMin && t < hit.t) hit = {t, index, u, v};
    }

    const Scene& scene_;
    std::vector<Vertex> vertices_;
    std::vector<Triangle> triangles_;
    std::vector<uint32_t> order_;
    std::vector<dvec3> centroids_;
    std::vector<BvhNode> nodes_;
};

// A small, fast generator (SplitMix64) seeded per pixel sample, so images do not depend on thread order.
struct Random {
    uint64_t state;
    double operator()() {
        uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return double((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    }
};

// An orthonormal frame around n (Duff et al. 2017).
glm::dmat3 frameAround(const dvec3& n) {
    const double s = n.z >= 0 ? 1.0 : -1.0, a = -1.0 / (s + n.z), b = n.x * n.y * a;
    return glm::dmat3(dvec3(1 + s * n.x * n.x * a, s * b, -s * n.x), dvec3(b, s + n.y * n.y * a, -n.y), n);
}

// A GGX half vector of perceptual roughness `roughness` (floored as the shaders floor it) in `frame`'s z
// hemisphere, from (u1, u2) in [0, 1)^2: density D(h) (n.h).
dvec3 ggxHalfVector(const glm::dmat3& frame, double roughness, double u1, double u2) {
    const double r = std::clamp(roughness, reference::BrdfConstants<double>::minRoughness, 1.0);
    const double a = r * r, phi = 2 * reference::BrdfConstants<double>::pi * u2;
    const double cosH = std::sqrt((1 - u1) / (1 + (a * a - 1) * u1)), sinH = std::sqrt(1 - cosH * cosH);
    return frame * dvec3(sinH * std::cos(phi), sinH * std::sin(phi), cosH);
}

class Shader {
public:
    Shader(const Scene& scene, const Tracer& tracer, const ReferenceSettings& settings, const View& view)
        : scene_(scene), tracer_(tracer), settings_(settings), camera_(view.position),
          lights_(collectLights(scene, view.view, settings.defaultLight, 8).lights) {
        if (settings.environment)
            environment_.emplace(*settings.environment, settings.environmentIntensity,
                                 settings.environmentRotation);
        const Bounds bounds = scene.worldBounds();
        sceneScale_ = bounds.empty() ? 1.0 : std::max(double(glm::length(bounds.extent())), 1e-6);
    }

    // Radiance along a camera ray (depth 0) or one a transmissive surface let through (depth > 0, starting on
    // that surface), compositing blended surfaces front to back and following what transmissive ones let
    // through, kMaxTransmissionDepth of them deep.
    dvec3 trace(const dvec3& origin, const dvec3& dir, Random& random, int depth = 0) const {
        dvec3 color(0.0);
        double transmittance = 1.0;
        double tMin = depth > 0 ? 1e-6 * sceneScale_ : 0.0;
        for (int layer = 0; layer < 32 && transmittance > 1e-6; ++layer) {
            const Hit hit = tracer_.closest(origin, dir, tMin);
            if (!std::isfinite(hit.t)) break;
            tMin = hit.t * (1 + 1e-9) + 1e-12;
            double alpha = 1.0;
            const dvec3 point = origin + dir * hit.t;
            // The GPU's view direction is toward the camera's position, which orthographic views differ from.
            const dvec3 V = depth > 0 ? -dir : glm::normalize(camera_ - point);
            TransmittedRay through;
            const auto surface = shade(hit, point, dir, V, alpha, random, through);
            if (!surface) continue; // culled or masked out: the ray goes on
            dvec3 radiance = *surface;
            if (through.weight != dvec3(0.0) && depth < kMaxTransmissionDepth)
                radiance += through.weight * trace(through.origin, through.direction, random, depth + 1);
            color += transmittance * alpha * radiance;
            transmittance *= 1.0 - alpha;
        }
        const dvec3 behind = environment_ && settings_.environmentBackground ? environment_->radiance(dir)
                                                                             : settings_.background;
        return color + transmittance * behind;
    }

private:
    static constexpr int kMaxTransmissionDepth = 4;

    // A ray to follow from a transmissive surface, and what of its radiance reaches the eye.
    struct TransmittedRay {
        dvec3 origin{0.0}, direction{0.0}, weight{0.0};
    };

    // The normal of the surface a ray hit, interpolated from its vertices (the triangle's own where they
    // cancel).
    dvec3 normalAt(const Hit& hit) const {
        const Triangle& tri = tracer_.triangle(hit.triangle);
        const Vertex& a = tracer_.vertex(tri.v[0]);
        const Vertex& b = tracer_.vertex(tri.v[1]);
        const Vertex& c = tracer_.vertex(tri.v[2]);
        const dvec3 n = a.normal * (1 - hit.u - hit.v) + b.normal * hit.u + c.normal * hit.v;
        if (glm::dot(n, n) > 1e-40) return glm::normalize(n);
        return glm::normalize(glm::cross(b.position - a.position, c.position - a.position));
    }

    // KHR_materials_transmission, from its specification: a direction the thin-walled lobe lets light
    // through from, drawn by GGX half vectors about N (the view reflected about one, then mirrored through
    // the surface), weighted by the lobe over its density and over the lobe's single-scattering albedo: the
    // light the microfacets scatter more than once is let through too, as the multiple-scattering lobe
    // returns it on the reflecting side (without, a rough wall would pass half of what its Fresnel leaves).
    // KHR_materials_volume: the ray refracted into the mesh at the surface's ior, across it to where it
    // leaves (reflected inside while it cannot), refracted out, and absorbed along the way: the mesh's own
    // thickness, where the GPU reads the material's.
    TransmittedRay transmittedRay(const dvec3& point, const dvec3& N, const dvec3& V, const dvec3& base,
                                  double roughness, const dvec3& dielectricF0, double specularWeight,
                                  double ior, const Material& m, Random& random) const {
        const double r = std::clamp(roughness, reference::BrdfConstants<double>::minRoughness, 1.0);
        const double a = r * r;
        const double u1 = random(), u2 = random();
        const dvec3 H = ggxHalfVector(frameAround(N), r, u1, u2);
        const double VdotH = glm::dot(V, H), NdotH = glm::dot(N, H);
        const dvec3 reflected = 2 * VdotH * H - V;
        const double NdotL = glm::dot(N, reflected);
        if (NdotL <= 0 || VdotH <= 0 || NdotH <= 0) return {};
        const double NdotV = std::max(glm::dot(N, V), reference::BrdfConstants<double>::minNdotV);
        // f |n.l| / pdf with pdf = D (n.h) / (4 v.h): the distribution cancels.
        const dvec3 passed = 1.0 - reference::fresnelSchlick(dielectricF0, VdotH) * specularWeight;
        TransmittedRay ray{point, reflected - 2 * NdotL * N,
                           passed * base *
                               (reference::visibilitySmithGgxCorrelated(NdotL, NdotV, a) * 4 * NdotL * VdotH /
                                (NdotH * reference::whiteLobeAlbedo(NdotV, r)))};
        if (m.thicknessFactor <= 0) return ray;
        dvec3 d = glm::refract(ray.direction, N, 1.0 / ior);
        double inside = 0;
        for (int bounce = 0; bounce < 8; ++bounce) {
            const Hit hit = tracer_.closest(ray.origin, d, 1e-6 * sceneScale_);
            if (!std::isfinite(hit.t)) break; // an open mesh: the ray leaves where it is
            inside += hit.t;
            ray.origin += d * hit.t;
            dvec3 n = normalAt(hit);
            if (glm::dot(n, d) > 0) n = -n;
            const dvec3 out = glm::refract(d, n, ior);
            if (out != dvec3(0.0)) {
                d = out;
                break;
            }
            d = glm::reflect(d, n);
        }
        ray.direction = glm::normalize(d);
        ray.weight *= glm::exp(-dvec3(m.absorption()) * inside);
        return ray;
    }

    struct Surface {
        dvec3 point, N, V, base;
        double metallic, roughness;
        dvec3 dielectricF0; // KHR_materials_ior and _specular's F0 (0.04 without them)
        double specularWeight;
        // KHR_materials_clearcoat: the coat's strength (0: none), roughness and normal, and what it leaves of
        // the light below it.
        double coat = 0, coatRoughness = 0;
        dvec3 coatNormal{0.0};
        double coatAttenuation = 1;
        // KHR_materials_sheen: its colour (black: none), roughness, and what it leaves of the light below it.
        dvec3 sheenColor{0.0};
        double sheenRoughness = 0, sheenScaling = 1;
        double transmission = 0; // KHR_materials_transmission's share of the diffuse lobe
    };

    // The coat's lobe times n.l: a dielectric of F0 0.04 without diffuse, with its multiple-scattering lobe.
    static dvec3 coatTimesCosine(const dvec3& coatNormal, const dvec3& V, const dvec3& L, double roughness,
                                 bool multipleScattering) {
        dvec3 f = reference::brdfTimesCosine(coatNormal, V, L, dvec3(0.0), 0.0, roughness, dvec3(0.04), 1.0);
        if (multipleScattering)
            f += reference::multipleScatteringTimesCosine(glm::dot(coatNormal, L), glm::dot(coatNormal, V),
                                                          dvec3(0.04), roughness);
        return f;
    }

    // The BRDF times n.l the environment lights through: glTF's single scattering plus the
    // multiple-scattering lobe of each specular lobe (the dielectric's from its F0, scaled by its weight, the
    // metal's from the base colour), mixed by metallic as the lobes are.
    dvec3 environmentBrdf(const Surface& s, const dvec3& L) const {
        const double NdotL = glm::dot(s.N, L), NdotV = glm::dot(s.N, s.V);
        const dvec3 scattered =
            glm::mix(s.specularWeight *
                         reference::multipleScatteringTimesCosine(NdotL, NdotV, s.dielectricF0, s.roughness),
                     reference::multipleScatteringTimesCosine(NdotL, NdotV, s.base, s.roughness), s.metallic);
        dvec3 below = reference::brdfTimesCosine(s.N, s.V, L, s.base, s.metallic, s.roughness, s.dielectricF0,
                                                 s.specularWeight, s.transmission) +
                      scattered;
        if (s.sheenColor != dvec3(0.0))
            below = below * s.sheenScaling +
                    reference::sheenTimesCosine(s.N, s.V, L, s.sheenColor, s.sheenRoughness);
        if (s.coat <= 0) return below;
        return below * s.coatAttenuation +
               s.coat * coatTimesCosine(s.coatNormal, s.V, L, s.coatRoughness, true);
    }

    // Sampling shares: the base's GGX lobe, its cosine lobe and, under a coat, the coat's GGX lobe.
    double coatShare(const Surface& s) const { return 0.5 * s.coat; }

    double specularShare(const Surface& s) const { return (0.5 + 0.5 * s.metallic) * (1 - coatShare(s)); }

    // The density of a GGX half-vector sample of roughness r about normal n, as a density of L.
    static double ggxPdf(const dvec3& n, const dvec3& V, const dvec3& L, double r) {
        if (glm::dot(n, L) <= 0) return 0;
        const dvec3 sum = L + V;
        const double length = glm::length(sum);
        if (length < 1e-12) return 0;
        const dvec3 H = sum / length;
        const double roughness = std::clamp(r, reference::BrdfConstants<double>::minRoughness, 1.0);
        const double alpha = roughness * roughness;
        const double VdotH = std::max(glm::dot(V, H), 1e-12);
        return reference::distributionGgx(n, H, alpha) * std::max(glm::dot(n, H), 0.0) / (4 * VdotH);
    }

    // The density of the BRDF sampling below: the base's GGX half vectors with probability specularShare, the
    // coat's with coatShare, else cosine about the base's normal.
    double brdfPdf(const Surface& s, const dvec3& L) const {
        const double specular = specularShare(s), coat = coatShare(s);
        const double NdotL = glm::dot(s.N, L);
        double pdf = NdotL > 0 ? specular * ggxPdf(s.N, s.V, L, s.roughness) +
                                     (1 - specular - coat) * NdotL / reference::BrdfConstants<double>::pi
                               : 0.0;
        if (coat > 0) pdf += coat * ggxPdf(s.coatNormal, s.V, L, s.coatRoughness);
        return pdf;
    }

    dvec3 sampleBrdf(const Surface& s, Random& random) const {
        const double u1 = random(), u2 = random(), phi = 2 * reference::BrdfConstants<double>::pi * u2;
        const double pick = random();
        const bool coatLobe = pick < coatShare(s);
        const glm::dmat3 frame = frameAround(coatLobe ? s.coatNormal : s.N);
        if (coatLobe || pick < coatShare(s) + specularShare(s)) {
            const dvec3 H = ggxHalfVector(frame, coatLobe ? s.coatRoughness : s.roughness, u1, u2);
            return 2 * glm::dot(s.V, H) * H - s.V;
        }
        const double r = std::sqrt(u1);
        return frame * dvec3(r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1 - u1)));
    }

    // Whether a surface hit by a shadow ray stops the light, as the GPU's shadow maps decide: blended
    // surfaces cast no shadow, masked ones only where their alpha reaches the cutoff, both faces cast.
    bool castsShadow(const Hit& hit) const {
        static const Material kDefault;
        const Triangle& tri = tracer_.triangle(hit.triangle);
        const Material& m = tri.material >= 0 ? scene_.materials[size_t(tri.material)] : kDefault;
        if (m.alphaMode == AlphaMode::Blend) return false;
        if (m.alphaMode == AlphaMode::Opaque) return true;
        const Vertex& a = tracer_.vertex(tri.v[0]);
        const Vertex& b = tracer_.vertex(tri.v[1]);
        const Vertex& c = tracer_.vertex(tri.v[2]);
        const double w0 = 1 - hit.u - hit.v, w1 = hit.u, w2 = hit.v;
        double alpha = double(m.baseColorFactor.a) * (a.color.a * w0 + b.color.a * w1 + c.color.a * w2);
        if (m.baseColor.present()) {
            const dvec2 uv = m.baseColor.texCoord == 1 ? a.uv1 * w0 + b.uv1 * w1 + c.uv1 * w2
                                                       : a.uv0 * w0 + b.uv0 * w1 + c.uv0 * w2;
            const SceneTexture& t = scene_.textures[size_t(m.baseColor.texture)];
            const glm::dmat3 transform(m.baseColor.transform.matrix());
            alpha *= TextureSampler{&scene_.images[size_t(t.image)], t.sampler}
                         .sample(dvec2(transform * dvec3(uv, 1.0)), true)
                         .a;
        }
        return alpha >= m.alphaCutoff;
    }

    // Whether light from direction L reaches `point` from `distance` away (infinity: a directional light).
    bool litBy(const dvec3& point, const dvec3& L, double distance) const {
        double tMin = 1e-5 * sceneScale_;
        for (int layer = 0; layer < 32; ++layer) {
            const Hit hit = tracer_.closest(point, L, tMin);
            if (!std::isfinite(hit.t) || hit.t >= distance) return true;
            if (castsShadow(hit)) return false;
            tMin = hit.t * (1 + 1e-9) + 1e-12;
        }
        return false;
    }

    bool unblocked(const Surface& s, const dvec3& L) const {
        if (!settings_.environmentShadows) return true;
        return !std::isfinite(tracer_.closest(s.point, L, 1e-6 * sceneScale_).t);
    }

    // The environment's light leaving toward V: one direction from the panorama and one from the BRDF per
    // pair, each weighted by the power heuristic against the other's density.
    dvec3 environmentLight(const Surface& s, Random& random) const {
        dvec3 sum(0.0);
        const uint32_t pairs = std::max(settings_.environmentSamples, 1u);
        for (uint32_t k = 0; k < pairs; ++k) {
            const reference::EnvironmentLight::Sample e = environment_->sample({random(), random()});
            if (e.pdf > 0 &&
                (glm::dot(s.N, e.direction) > 0 || (s.coat > 0 && glm::dot(s.coatNormal, e.direction) > 0))) {
                const dvec3 f = environmentBrdf(s, e.direction);
                if (f != dvec3(0.0) && unblocked(s, e.direction)) {
                    const double b = brdfPdf(s, e.direction);
                    sum += f * environment_->radiance(e.direction) * (e.pdf / (e.pdf * e.pdf + b * b));
                }
            }
            const dvec3 L = sampleBrdf(s, random);
            const double b = brdfPdf(s, L);
            if (b > 0) {
                const dvec3 f = environmentBrdf(s, L);
                if (f != dvec3(0.0) && unblocked(s, L)) {
                    const double pe = environment_->pdf(L);
                    sum += f * environment_->radiance(L) * (b / (b * b + pe * pe));
                }
            }
        }
        return sum / double(pairs);
    }

    std::optional<dvec3> shade(const Hit& hit, const dvec3& point, const dvec3& dir, const dvec3& V,
                               double& alpha, Random& random, TransmittedRay& through) const {
        static const Material kDefault;
        const Triangle& tri = tracer_.triangle(hit.triangle);
        const Material& m = tri.material >= 0 ? scene_.materials[size_t(tri.material)] : kDefault;
        const Vertex& a = tracer_.vertex(tri.v[0]);
        const Vertex& b = tracer_.vertex(tri.v[1]);
        const Vertex& c = tracer_.vertex(tri.v[2]);
        dvec3 ng = glm::cross(b.position - a.position, c.position - a.position);
        if (tri.mirrored) ng = -ng;
        const bool front = glm::dot(ng, dir) < 0;
        if (!front && !m.doubleSided) return std::nullopt;
        const double w0 = 1 - hit.u - hit.v, w1 = hit.u, w2 = hit.v;
        auto lerp = [&](auto Vertex::*field) { return a.*field * w0 + b.*field * w1 + c.*field * w2; };
        const dvec2 uv0 = lerp(&Vertex::uv0), uv1 = lerp(&Vertex::uv1);
        auto sample = [&](const TextureRef& ref, bool srgb) {
            const SceneTexture& t = scene_.textures[size_t(ref.texture)];
            const glm::dmat3 transform(ref.transform.matrix());
            const dvec2 uv = dvec2(transform * dvec3(ref.texCoord == 1 ? uv1 : uv0, 1.0));
            return TextureSampler{&scene_.images[size_t(t.image)], t.sampler}.sample(uv, srgb);
        };
        dvec4 base = dvec4(m.baseColorFactor) * lerp(&Vertex::color);
        if (m.baseColor.present()) base *= sample(m.baseColor, true);
        if (m.alphaMode == AlphaMode::Mask && base.a < m.alphaCutoff) return std::nullopt;
        alpha = m.alphaMode == AlphaMode::Blend ? std::clamp(base.a, 0.0, 1.0) : 1.0;
        if (m.type == "unlit") return glm::min(dvec3(base), dvec3(kMaxRadiance));

        double metallic = m.metallicFactor, roughness = m.roughnessFactor;
        if (m.metallicRoughness.present()) {
            const dvec4 mr = sample(m.metallicRoughness, false);
            roughness *= mr.g;
            metallic *= mr.b;
        }
        metallic = std::clamp(metallic, 0.0, 1.0);
        // KHR_materials_ior and KHR_materials_specular, from their specifications: F0 from the index of
        // refraction times the specular colour (factor and sRGB map), clamped to 1; the strength from the
        // factor times the specular map's alpha.
        const double r = (double(m.ior) - 1.0) / (double(m.ior) + 1.0);
        dvec3 specularColor = r * r * dvec3(m.specularColorFactor);
        if (m.specularColor.present()) specularColor *= dvec3(sample(m.specularColor, true));
        const dvec3 dielectricF0 = glm::min(specularColor, dvec3(1.0));
        double specularWeight = m.specularFactor;
        if (m.specular.present()) specularWeight *= sample(m.specular, false).a;
        // KHR_materials_pbrSpecularGlossiness, from its specification: F0 = specular (the colour above),
        // alpha = (1 - glossiness)^2 with glossiness the factor times the map's linear alpha, c_diff =
        // diffuse (1 - max(specular)), no metal.
        if (m.specularGlossiness) {
            double glossiness = m.glossinessFactor;
            if (m.specularColor.present()) glossiness *= sample(m.specularColor, true).a;
            roughness = 1.0 - glossiness;
            metallic = 0.0;
            const double diffuseShare = 1.0 - std::max({dielectricF0.r, dielectricF0.g, dielectricF0.b});
            base = dvec4(dvec3(base) * diffuseShare, base.a);
        }
        dvec3 N = lerp(&Vertex::normal);
        N = glm::dot(N, N) > 1e-40 ? glm::normalize(N) : V;
        if (!front) N = -N;
        const dvec3 geometricNormal = N;
        // The tangent frame the normal maps (the base's, the clear coat's) perturb in: the file's tangents,
        // or the triangle's own UV frame, which screen-space derivatives approximate on the GPU.
        const bool coated = m.clearcoatFactor > 0;
        const TextureRef* framed = m.normal.present()                      ? &m.normal
                                   : coated && m.clearcoatNormal.present() ? &m.clearcoatNormal
                                                                           : nullptr;
        dvec3 T, B;
        bool frame = false;
        if (framed && tri.hasTangents) {
            const dvec4 t = lerp(&Vertex::tangent);
            const dvec3 ortho = dvec3(t) - N * glm::dot(N, dvec3(t));
            if (glm::dot(ortho, ortho) > 1e-40) {
                T = glm::normalize(ortho);
                B = glm::cross(N, T) * (t.w < 0 ? -1.0 : 1.0);
                if (!front) T = -T, B = -B;
                frame = true;
            }
        } else if (framed) {
            const bool set1 = framed->texCoord == 1;
            const dvec2 ta = set1 ? a.uv1 : a.uv0, tb = set1 ? b.uv1 : b.uv0, tc = set1 ? c.uv1 : c.uv0;
            const dvec2 d1 = tb - ta, d2 = tc - ta;
            const double det = d1.x * d2.y - d2.x * d1.y;
            if (std::fabs(det) > 1e-20) {
                const dvec3 raw = ((b.position - a.position) * d2.y - (c.position - a.position) * d1.y) / det;
                const dvec3 ortho = raw - N * glm::dot(N, raw);
                if (glm::dot(ortho, ortho) > 1e-40) {
                    T = glm::normalize(ortho);
                    B = glm::cross(N, T);
                    frame = true;
                }
            }
        }
        auto mapped = [&](const TextureRef& map, double scale) {
            dvec3 tn = dvec3(sample(map, false)) * 2.0 - 1.0;
            tn.x *= scale;
            tn.y *= scale;
            const dvec3 n = glm::dmat3(T, B, geometricNormal) * tn;
            return glm::dot(n, n) > 1e-40 ? glm::normalize(n) : geometricNormal;
        };
        if (frame && m.normal.present()) N = mapped(m.normal, m.normalScale);
        // KHR_materials_clearcoat, from its specification: strength and roughness from factors and maps, the
        // geometry's normal or the coat's own map, and the coat's Fresnel at the view taken from what lies
        // below.
        double coat = 0, coatRoughness = m.clearcoatRoughnessFactor;
        dvec3 coatNormal = geometricNormal;
        if (coated) {
            coat = m.clearcoatFactor;
            if (m.clearcoat.present()) coat *= sample(m.clearcoat, false).r;
            if (m.clearcoatRoughness.present()) coatRoughness *= sample(m.clearcoatRoughness, false).g;
            if (frame && m.clearcoatNormal.present())
                coatNormal = mapped(m.clearcoatNormal, m.clearcoatNormalScale);
        }
        const double coatAttenuation =
            1 -
            coat * reference::fresnelSchlick(dvec3(0.04), std::clamp(glm::dot(coatNormal, V), 0.0, 1.0)).x;
        // KHR_materials_sheen, from its specification: colour and roughness from factors and maps; the
        // material below loses the sheen's albedo times the colour's largest channel, at the view and at the
        // light.
        dvec3 sheenColor(0.0);
        double sheenRoughness = m.sheenRoughnessFactor;
        if (m.sheenColorFactor != glm::vec3(0.0f)) {
            sheenColor = dvec3(m.sheenColorFactor);
            if (m.sheenColor.present()) sheenColor *= dvec3(sample(m.sheenColor, true));
            if (m.sheenRoughness.present()) sheenRoughness *= sample(m.sheenRoughness, false).a;
        }
        const double sheenStrength = std::max({sheenColor.r, sheenColor.g, sheenColor.b});
        const double sheenScaling =
            1 - sheenStrength * reference::sheenAlbedo(glm::dot(N, V), sheenRoughness);
        // KHR_materials_transmission, from its specification: its share of the dielectric's diffuse lobe is
        // light from behind instead, through a lobe whose roughness fades toward an ior of 1 (as the GPU's).
        double transmission = 0;
        if (m.transmissionFactor > 0) {
            transmission = m.transmissionFactor;
            if (m.transmission.present()) transmission *= sample(m.transmission, false).r;
        }
        const double transmissionIor = std::max(double(m.ior), 1.0);
        const double transmissionRoughness = roughness * std::clamp(2 * transmissionIor - 2, 0.0, 1.0);
        const double transmitted = transmission * (1 - metallic) * sheenScaling;
        dvec3 coatColor(0.0);
        dvec3 color(0.0);
        for (const WorldLight& l : lights_) {
            dvec3 L;
            double attenuation = 1.0;
            double distance = std::numeric_limits<double>::infinity();
            if (l.type == Light::Type::Directional) {
                L = -dvec3(l.direction);
            } else {
                const dvec3 toLight = dvec3(l.position) - point;
                const double d2 = std::max(glm::dot(toLight, toLight), 1e-8);
                distance = std::sqrt(d2);
                L = toLight / distance;
                double window = 1.0;
                if (l.range > 0)
                    window = std::clamp(1.0 - d2 * d2 / std::pow(double(l.range), 4.0), 0.0, 1.0);
                attenuation = window / d2;
                if (l.type == Light::Type::Spot) {
                    const double cone =
                        std::clamp(glm::dot(dvec3(l.direction), -L) * l.coneScale + l.coneOffset, 0.0, 1.0);
                    attenuation *= cone * cone;
                }
            }
            const bool behind = glm::dot(N, L) <= 0;
            if (attenuation <= 0 ||
                (behind && transmitted <= 0 && (coat <= 0 || glm::dot(coatNormal, L) <= 0)))
                continue;
            if (settings_.shadows && !litBy(point, L, distance)) continue;
            const dvec3 radiance = dvec3(l.radiantColor) * attenuation;
            const double lightScaling =
                sheenStrength > 0
                    ? std::min(sheenScaling,
                               1 - sheenStrength * reference::sheenAlbedo(glm::dot(N, L), sheenRoughness))
                    : 1.0;
            color += (reference::brdfTimesCosine(N, V, L, dvec3(base), metallic, roughness, dielectricF0,
                                                 specularWeight, transmission) *
                          lightScaling +
                      reference::sheenTimesCosine(N, V, L, sheenColor, sheenRoughness)) *
                     radiance;
            if (coat > 0)
                coatColor += coat * coatTimesCosine(coatNormal, V, L, coatRoughness, false) * radiance;
            if (behind && transmitted > 0) {
                // Through a volume, absorbed along the mesh's own chord toward the light.
                double chord = 0;
                if (m.thicknessFactor > 0) {
                    chord = tracer_.closest(point, L, 1e-6 * sceneScale_).t;
                    if (!std::isfinite(chord) || chord > distance) chord = 0;
                }
                color += transmitted *
                         reference::transmissionTimesCosine(N, V, L, dvec3(base), transmissionRoughness,
                                                            dielectricF0, specularWeight) *
                         glm::exp(-dvec3(m.absorption()) * chord) * radiance;
            }
        }
        double occlusion = 1.0;
        if (m.occlusion.present())
            occlusion = 1.0 + m.occlusionStrength * (sample(m.occlusion, false).r - 1.0);
        color += settings_.ambient * dvec3(base) * occlusion * sheenScaling * (1 - transmission);
        dvec3 emissive = dvec3(m.emissiveFactor) * double(m.emissiveStrength);
        if (m.emissive.present()) emissive *= dvec3(sample(m.emissive, true));
        // Everything below the coat, emission included, loses what the coat reflects; the environment's light
        // is layered inside environmentBrdf.
        color = (color + emissive) * coatAttenuation + coatColor;
        if (environment_)
            // Under the environment the coat takes its albedo from the light below, as the GPU's layering
            // does.
            color +=
                environmentLight({point, N, V, dvec3(base), metallic, roughness, dielectricF0, specularWeight,
                                  coat, coatRoughness, coatNormal,
                                  1 - coat * reference::coatAlbedo(glm::dot(coatNormal, V), coatRoughness),
                                  sheenColor, sheenRoughness, sheenScaling, transmission},
                                 random) *
                occlusion;
        // What comes through is below the sheen and the coat, and not occluded: it is not the environment's.
        if (transmitted > 0) {
            through = transmittedRay(point, N, V, dvec3(base), transmissionRoughness, dielectricF0,
                                     specularWeight, transmissionIor, m, random);
            through.weight *= transmitted * coatAttenuation;
        }
        return glm::min(color, dvec3(kMaxRadiance));
    }

    const Scene& scene_;
    const Tracer& tracer_;
    const ReferenceSettings& settings_;
    dvec3 camera_;
    std::vector<WorldLight> lights_;
    std::optional<reference::EnvironmentLight> environment_;
    double sceneScale_ = 1.0;
};

glm::dvec3 neutral(glm::dvec3 c) {
    const double start = 0.8 - 0.04, desaturation = 0.15;
    const double x = std::min({c.r, c.g, c.b});
    const double offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    c -= offset;
    const double peak = std::max({c.r, c.g, c.b});
    if (peak < start) return c;
    const double d = 1.0 - start;
    const double newPeak = 1.0 - d * d / (peak + d - start);
    c *= newPeak / peak;
    const double g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
    return glm::mix(c, glm::dvec3(newPeak), g);
}

} // namespace

ImageRGBA32F renderReference(const Scene& scene, const View& view, const ReferenceSettings& settings) {
    if (settings.width == 0 || settings.height == 0)
        fail(ErrorCode::InvalidArgument, "reference render of zero size");
    const Tracer tracer(scene);
    const Shader shader(scene, tracer, settings, view);
    const auto grid = std::max(1u, uint32_t(std::sqrt(double(settings.samplesPerPixel))));
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(view.projection) * glm::dmat4(view.view));
    ImageRGBA32F image{settings.width, settings.height, {}};
    image.pixels.resize(size_t(settings.width) * settings.height);
    for (uint32_t y = 0; y < settings.height; ++y)
        for (uint32_t x = 0; x < settings.width; ++x) {
            dvec3 sum(0.0);
            for (uint32_t sy = 0; sy < grid; ++sy)
                for (uint32_t sx = 0; sx < grid; ++sx) {
                    const double px = x + (sx + 0.5) / grid, py = y + (sy + 0.5) / grid;
                    const double ndcX = 2.0 * px / settings.width - 1.0,
                                 ndcY = 1.0 - 2.0 * py / settings.height;
                    const dvec4 nearPoint = inverse * dvec4(ndcX, ndcY, 0.0, 1.0);
                    const dvec4 midPoint = inverse * dvec4(ndcX, ndcY, 0.5, 1.0);
                    const dvec3 origin = dvec3(nearPoint) / nearPoint.w;
                    const dvec3 dir = glm::normalize(dvec3(midPoint) / midPoint.w - origin);
                    Random random{(uint64_t(y) * settings.width + x) * 0x10000ull + sy * grid + sx};
                    sum += shader.trace(origin, dir, random);
                }
            const dvec3 c = sum / double(grid * grid);
            image.pixels[size_t(y) * settings.width + x] = {float(c.r), float(c.g), float(c.b), 1.0f};
        }
    return image;
}

ImageRGBA32F toneMap(const ImageRGBA32F& hdr, ToneMapper mapper, float exposure) {
    ImageRGBA32F out = hdr;
    for (auto& p : out.pixels) {
        dvec3 c = dvec3(p[0], p[1], p[2]) * double(exposure);
        if (mapper == ToneMapper::KhronosNeutral)
            c = neutral(c);
        else if (mapper == ToneMapper::Aces)
            c = glm::clamp(c * (2.51 * c + 0.03) / (c * (2.43 * c + 0.59) + 0.14), 0.0, 1.0);
        for (int k = 0; k < 3; ++k) p[size_t(k)] = float(linearToSrgb(std::clamp(c[k], 0.0, 1.0)));
        p[3] = 1.0f;
    }
    return out;
}

void writePfm(const std::filesystem::path& path, const ImageRGBA32F& image) {
    std::ofstream out(path, std::ios::binary);
    out << "PF\n" << image.width << " " << image.height << "\n-1.0\n";
    for (uint32_t y = image.height; y-- > 0;)
        for (uint32_t x = 0; x < image.width; ++x) {
            const auto& p = image.at(x, y);
            out.write(reinterpret_cast<const char*>(p.data()), 3 * sizeof(float));
        }
    if (!out) fail(ErrorCode::Io, path.string() + ": cannot write PFM");
}

} // namespace facet::renderer
