// The CPU reference's image-based light: its Monte Carlo integral (environment and BRDF sampling under
// multiple importance sampling, plus the multiple-scattering lobe) returns all the light of a uniform
// environment from white metal spheres, as the physics says and as the GPU's energy compensation assumes.
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/environment.hpp"
#include "facet/renderer/reference_renderer.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <utility>

using namespace facet;
using namespace facet::renderer;

TEST_CASE("white furnace on the CPU: the reference's environment integral returns 1 from white metal "
          "spheres, coated "
          "or not",
          "[stability][reference]") {
    const Panorama white = uniformPanorama(glm::vec3(1.0f));
    // (metallic, clear coat): a coat of the sphere's roughness over a white metal must return 1 as well, what
    // it reflects being what it takes from below.
    for (const auto& [metallic, coat] :
         {std::pair{1.0f, 0.0f}, std::pair{0.0f, 0.0f}, std::pair{1.0f, 1.0f}}) {
        Scene s;
        for (int i = 0; i < 5; ++i) {
            Material m;
            m.baseColorFactor = glm::vec4(1.0f);
            m.metallicFactor = metallic;
            m.roughnessFactor = float(i) / 4.0f;
            m.clearcoatFactor = coat;
            m.clearcoatRoughnessFactor = m.roughnessFactor;
            s.materials.push_back(m);
            Primitive sphere = makeSphere(0.18f, 48, 24);
            sphere.material = i;
            s.meshes.push_back({"sphere", {std::move(sphere)}});
            Node n;
            n.mesh = i;
            n.translation = {-0.8f + 0.4f * float(i), 0.0f, 0.0f};
            s.nodes.push_back(n);
            s.roots.push_back(i);
        }
        s.touch();
        View view;
        view.position = {0, 0, 3};
        view.view = glm::lookAt(view.position, glm::vec3(0), glm::vec3(0, 1, 0));
        view.projection = glm::orthoRH_ZO(-1.0f, 1.0f, -0.2f, 0.2f, 0.5f, 6.0f);
        ReferenceSettings r;
        r.width = 200, r.height = 40;
        r.samplesPerPixel = 4;
        r.environmentSamples = 64;
        r.ambient = glm::dvec3(0.0);
        r.defaultLight = false;
        r.background = glm::dvec3(0.0);
        r.environment = &white;
        r.environmentShadows = false;
        const ImageRGBA32F image = renderReference(s, view, r);
        for (int i = 0; i < 5; ++i) {
            INFO("metallic " << metallic << ", coat " << coat << ", roughness " << float(i) / 4.0f);
            // The pixels well inside the sphere's disc.
            double sum = 0, worst = 0;
            int count = 0;
            for (uint32_t y = 13; y < 27; ++y)
                for (uint32_t x = uint32_t(20 + 40 * i - 7); x < uint32_t(20 + 40 * i + 7); ++x) {
                    const double g = image.at(x, y)[1];
                    sum += g, ++count;
                    worst = std::max(worst, std::abs(g - 1.0));
                }
            std::printf("reference white furnace, metallic %.0f, coat %.0f, roughness %.2f: mean %.4f, worst "
                        "pixel %.4f off\n",
                        double(metallic), double(coat), double(i) / 4.0, sum / count, worst);
            // Metals only: glTF's dielectric mix is not energy-conserving (docs/pbr.md), so its figure is
            // printed.
            if (metallic == 1.0f) CHECK(sum / count == Approx(1.0).margin(0.02));
        }
    }
}
