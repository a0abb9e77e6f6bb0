// facet-particles' simulation: a fountain of particles in a storage buffer. Each dispatch ages and moves them
// under gravity, bounces them off the floor, respawns the dead after a pause, and appends the living to the
// draw list through an atomic on the indirect draw's instance count. INITIALIZE seeds the buffer instead.
#feature INITIALIZE
#shader comp
layout(local_size_x = 256) in;

struct Particle {
    vec4 positionLife; // xyz; w > 0: the seconds left to live, w <= 0: dead, respawning in -w seconds
    vec4 velocity;     // xyz, and a per-particle random seed
};
layout(std430, set = 0, binding = 0) buffer Particles {
    Particle particles[];
} state;
layout(std430, set = 0, binding = 1) buffer DrawArguments {
    uint vertexCount;
    uint instanceCount;
    uint firstVertex;
    uint firstInstance;
} draw;
layout(std430, set = 0, binding = 2) writeonly buffer Visible {
    uint indices[];
} visible;
layout(push_constant) uniform Step {
    uint count;
    float dt;
    float time;
} step;

// A 32-bit integer hash (Wang), as a float in [0, 1).
float random(inout uint seed) {
    seed = (seed ^ 61u) ^ (seed >> 16);
    seed *= 9u;
    seed ^= seed >> 4;
    seed *= 0x27d4eb2du;
    seed ^= seed >> 15;
    return float(seed >> 8) / 16777216.0;
}

Particle spawn(uint seed) {
    const float angle = 6.2831853 * random(seed);
    const float spread = 0.25 * sqrt(random(seed));
    const float speed = 5.5 + 1.5 * random(seed);
    Particle p;
    p.positionLife = vec4(0.0, 0.05, 0.0, 2.0 + 2.0 * random(seed));
    p.velocity = vec4(spread * cos(angle) * speed, speed, spread * sin(angle) * speed, uintBitsToFloat(seed));
    return p;
}

void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i >= step.count) return;
#ifdef INITIALIZE
    // A staggered start: every particle waits up to four seconds before its first flight.
    uint seed = i * 747796405u + 2891336453u;
    Particle p = spawn(seed);
    p.positionLife.w = -4.0 * random(seed);
    state.particles[i] = p;
#else
    Particle p = state.particles[i];
    if (p.positionLife.w <= 0.0) { // dead: wait, then start again from the fountain's mouth
        p.positionLife.w += step.dt;
        if (p.positionLife.w > 0.0) p = spawn(floatBitsToUint(p.velocity.w) + uint(step.time * 1000.0));
    } else {
        p.positionLife.w -= step.dt;
        p.velocity.y -= 9.81 * step.dt;
        p.positionLife.xyz += p.velocity.xyz * step.dt;
        if (p.positionLife.y < 0.0) { // the floor: bounce, losing half the speed
            p.positionLife.y = -p.positionLife.y;
            p.velocity.xyz *= vec3(0.8, -0.5, 0.8);
        }
        if (p.positionLife.w <= 0.0) p.positionLife.w = -0.5; // died this step: half a second's pause
    }
    if (p.positionLife.w > 0.0) visible.indices[atomicAdd(draw.instanceCount, 1u)] = i;
    state.particles[i] = p;
#endif
}
