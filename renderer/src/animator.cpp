#include "facet/renderer/animator.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace facet::renderer {
namespace {

// Where `seconds` falls among a sampler's keys: the interval [times[k], times[k + 1]) and the fraction of it,
// or the first or last key alone (fraction 0) outside them.
struct KeyInterval {
    size_t key = 0;
    float fraction = 0.0f;
    bool single = true; // no interpolation: the key's value as it is
};

KeyInterval locate(const std::vector<float>& times, float seconds, size_t& cursor) {
    const size_t last = times.size() - 1;
    if (seconds <= times[0] || last == 0) return {0, 0.0f, true};
    if (seconds >= times[last]) return {last, 0.0f, true};
    // Playback moves forward by less than an interval a frame: the remembered interval, or the next one.
    size_t k = std::min(cursor, last - 1);
    if (!(times[k] <= seconds && seconds < times[k + 1])) {
        if (k + 2 <= last && times[k + 1] <= seconds && seconds < times[k + 2])
            ++k;
        else
            k = size_t(std::upper_bound(times.begin(), times.end(), seconds) - times.begin()) - 1;
    }
    cursor = k;
    return {k, (seconds - times[k]) / (times[k + 1] - times[k]), false};
}

// Component `c` of the value of key `key` (for CUBICSPLINE the value between its two tangents).
float keyValue(const AnimationSampler& s, size_t key, uint32_t c, uint32_t part = 1) {
    const size_t stride = s.interpolation == Interpolation::CubicSpline ? 3 : 1;
    const size_t offset = s.interpolation == Interpolation::CubicSpline ? part : 0;
    return s.values[(key * stride + offset) * s.components + c];
}

// The sampler's value in the key interval `at`, component by component, into out[0 .. components).
void sample(const AnimationSampler& s, const KeyInterval& at, float* out) {
    const uint32_t n = s.components;
    if (at.single || s.interpolation == Interpolation::Step) {
        for (uint32_t c = 0; c < n; ++c) out[c] = keyValue(s, at.key, c);
        return;
    }
    const float t = at.fraction;
    if (s.interpolation == Interpolation::Linear) {
        for (uint32_t c = 0; c < n; ++c)
            out[c] = keyValue(s, at.key, c) * (1.0f - t) + keyValue(s, at.key + 1, c) * t;
        return;
    }
    // Hermite, with the tangents scaled by the key interval (glTF 2.0, Appendix C).
    const float interval = s.times[at.key + 1] - s.times[at.key];
    const float t2 = t * t, t3 = t2 * t;
    const float h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
    for (uint32_t c = 0; c < n; ++c) {
        const float p0 = keyValue(s, at.key, c, 1), m0 = interval * keyValue(s, at.key, c, 2);
        const float p1 = keyValue(s, at.key + 1, c, 1), m1 = interval * keyValue(s, at.key + 1, c, 0);
        out[c] = h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1;
    }
}

glm::quat rotationAt(const AnimationSampler& s, const KeyInterval& at) {
    auto key = [&](size_t k) {
        return glm::quat(keyValue(s, k, 3), keyValue(s, k, 0), keyValue(s, k, 1), keyValue(s, k, 2));
    };
    if (s.interpolation == Interpolation::Linear && !at.single) {
        // Spherical linear interpolation along the shorter arc, as the specification's reference does.
        const glm::quat a = glm::normalize(key(at.key));
        glm::quat b = glm::normalize(key(at.key + 1));
        float d = glm::dot(a, b);
        if (d < 0.0f) b = -b, d = -d;
        if (d > 0.9995f) return glm::normalize(a * (1.0f - at.fraction) + b * at.fraction);
        const float angle = std::acos(d), sine = std::sin(angle);
        return a * (std::sin((1.0f - at.fraction) * angle) / sine) +
               b * (std::sin(at.fraction * angle) / sine);
    }
    float v[4];
    sample(s, at, v);
    const glm::quat q(v[3], v[0], v[1], v[2]);
    const float length = glm::length(q);
    return length > 0.0f ? q / length : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
}

} // namespace

Animator::Animator(const Scene& scene) {
    cursors_.reserve(scene.animations.size());
    for (const Animation& a : scene.animations) cursors_.emplace_back(a.samplers.size(), 0);
}

void Animator::evaluate(Scene& scene, size_t index, float seconds) {
    const Animation& animation = scene.animations.at(index);
    std::vector<size_t>& cursors = cursors_.at(index);
    for (const AnimationChannel& channel : animation.channels) {
        const AnimationSampler& s = animation.samplers[channel.sampler];
        const KeyInterval at = locate(s.times, seconds, cursors[channel.sampler]);
        Node& node = scene.nodes[size_t(channel.node)];
        switch (channel.property) {
        case AnimatedProperty::Translation:
            sample(s, at, glm::value_ptr(node.translation));
            break;
        case AnimatedProperty::Scale:
            sample(s, at, glm::value_ptr(node.scale));
            break;
        case AnimatedProperty::Rotation:
            node.rotation = rotationAt(s, at);
            break;
        case AnimatedProperty::Weights:
            sample(s, at, node.weights.data());
            break;
        }
    }
}

void Animator::apply(Scene& scene, size_t index, float seconds) {
    evaluate(scene, index, seconds);
    scene.touch();
}

void Animator::applyAll(Scene& scene, float seconds) {
    for (size_t i = 0; i < cursors_.size(); ++i) {
        const float duration = scene.animations[i].duration;
        evaluate(scene, i, duration > 0.0f ? std::fmod(seconds, duration) : 0.0f);
    }
    scene.touch();
}

} // namespace facet::renderer
