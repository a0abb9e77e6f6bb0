// Plays glTF animations: evaluates a time into the animated nodes' translation, rotation, scale and morph
// weights, as the glTF 2.0 specification defines each interpolation (docs/animation.md).
#pragma once

#include "facet/renderer/scene.hpp"

#include <cstddef>
#include <vector>

namespace facet::renderer {

class Animator {
public:
    // Remembers where each sampler's last evaluation fell, so that playing forward finds its keys in constant
    // time; nothing is allocated after construction. Animations added to the scene later are not known.
    explicit Animator(const Scene& scene);

    size_t animationCount() const { return cursors_.size(); }
    // Writes animation `index` at `seconds` into the scene's nodes and touches the scene. Times before an
    // animation's first key take the first key's value and times after its last key the last one's, per
    // sampler (the specification's clamping); loop by passing seconds modulo the duration.
    void apply(Scene& scene, size_t index, float seconds);
    // Every animation at once, each at `seconds` modulo its own duration.
    void applyAll(Scene& scene, float seconds);

private:
    void evaluate(Scene& scene, size_t index, float seconds);

    std::vector<std::vector<size_t>> cursors_; // per animation, per sampler: the key interval last used
};

} // namespace facet::renderer
