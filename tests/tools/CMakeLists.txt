# The command-line tools, run the way a user runs them.
set(shaderc $<TARGET_FILE:facet-shaderc>)
set(tool_environment "XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/test-runtime;FACET_SHADER_CACHE=${PROJECT_BINARY_DIR}/test-shader-cache")

add_test(NAME tools.shaderc-compiles-every-shader
  COMMAND ${shaderc} --no-cache -I ${PROJECT_SOURCE_DIR}/shaders ${PROJECT_SOURCE_DIR}/shaders
          ${PROJECT_SOURCE_DIR}/tests/conformance/shaders ${PROJECT_SOURCE_DIR}/tests/stability/shaders)
add_test(NAME tools.shaderc-reports-the-original-file-and-line
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${shaderc};--no-cache;${CMAKE_CURRENT_SOURCE_DIR}/data/syntax_error.glsl"
          "-DEXPECT=data/syntax_error.glsl:9: error: 'undeclaredValue' : undeclared identifier"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
add_test(NAME tools.triangle-opengl-headless
  COMMAND $<TARGET_FILE:facet-triangle> --backend opengl --headless --out ${PROJECT_BINARY_DIR}/test-output/triangle-opengl.png)
set_tests_properties(tools.triangle-opengl-headless PROPERTIES PASS_REGULAR_EXPRESSION "rendered 640x480 to .*triangle-opengl.png")
add_test(NAME tools.triangle-rejects-unknown-backend
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:facet-triangle>;--backend;metal;--headless"
          "-DEXPECT=unknown backend 'metal': valid names are opengl \\(or gl\\) and vulkan \\(or vk\\)"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set_tests_properties(tools.shaderc-compiles-every-shader tools.shaderc-reports-the-original-file-and-line
  tools.triangle-opengl-headless tools.triangle-rejects-unknown-backend
  PROPERTIES LABELS tools ENVIRONMENT "${tool_environment}")

# Real windows under Xvfb on each backend. window-smoke: 60+ frames, a resize, and a screenshot from the X
# server. viewer-idle: the viewer draws on demand, so with no input it draws no frames.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(backend opengl vulkan)
  add_test(NAME tools.window-smoke-${backend}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/window_smoke.py $<TARGET_FILE:facet-triangle> ${backend})
  add_test(NAME tools.viewer-idle-${backend}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_idle.py $<TARGET_FILE:facet-viewer> ${backend})
  add_test(NAME tools.viewer-panel-${backend}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_panel.py $<TARGET_FILE:facet-viewer> ${backend}
            ${PROJECT_BINARY_DIR}/test-output/viewer-panel-${backend}.png)
  add_test(NAME tools.viewer-loads-a-dropped-model-${backend}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_panel.py $<TARGET_FILE:facet-viewer> ${backend}
            ${PROJECT_BINARY_DIR}/test-output/viewer-dropped-${backend}.png
            --load ${PROJECT_SOURCE_DIR}/fuzz/seeds/gltf_import/textured_triangle.gltf)
  set_tests_properties(tools.window-smoke-${backend} tools.viewer-idle-${backend} tools.viewer-panel-${backend}
    tools.viewer-loads-a-dropped-model-${backend}
    PROPERTIES LABELS "tools;window" TIMEOUT 120 ENVIRONMENT "${tool_environment}")
endforeach()

add_test(NAME tools.info-describes-every-backend COMMAND $<TARGET_FILE:facet-info>)
set_tests_properties(tools.info-describes-every-backend PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "opengl\n  device: .*  formats: +sampled linear render blend storage +samples\n    R8_UNORM +yes.*RG32_UINT.*vertex step rate: .*\nvulkan\n  device: .*  formats: "
  ENVIRONMENT "XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/test-runtime")
add_test(NAME tools.info-rejects-an-unavailable-backend
  COMMAND ${CMAKE_COMMAND} -E env FACET_VK_DEVICE=no-such-gpu ${CMAKE_COMMAND}
          "-DCOMMAND=$<TARGET_FILE:facet-info>;--backend;vulkan"
          "-DEXPECT=vulkan: unavailable: Vulkan: FACET_VK_DEVICE='no-such-gpu' names no usable device"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set_tests_properties(tools.info-rejects-an-unavailable-backend PROPERTIES LABELS tools
  ENVIRONMENT "XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/test-runtime")

# facet-triangle renders the same picture on both backends.
set(triangle_out ${PROJECT_BINARY_DIR}/test-output)
add_test(NAME tools.triangle-vulkan-headless
  COMMAND $<TARGET_FILE:facet-triangle> --backend vulkan --headless --out ${triangle_out}/triangle-vulkan.png)
set_tests_properties(tools.triangle-vulkan-headless PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "rendered 640x480 to .*triangle-vulkan.png"
  ENVIRONMENT "${tool_environment}")
set_tests_properties(tools.triangle-opengl-headless tools.triangle-vulkan-headless PROPERTIES FIXTURES_SETUP triangle-images)
add_test(NAME tools.triangle-images-match
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_png.py ${triangle_out}/triangle-opengl.png
          ${triangle_out}/triangle-vulkan.png 1)
set_tests_properties(tools.triangle-images-match PROPERTIES LABELS tools FIXTURES_REQUIRED triangle-images)

# The default scene against its golden image (tests/golden/, made by scripts/regenerate-goldens), on each backend.
# Tolerance: at most 0.1% of the pixels may have a channel more than 2/255 from the golden (the tiny highlights of
# the smoothest spheres land a pixel apart between shader compilers), and the PSNR must reach 45 dB.
foreach(backend opengl vulkan)
  add_test(NAME tools.viewer-default-scene-${backend}
    COMMAND $<TARGET_FILE:facet-viewer> --backend ${backend} --headless --size 320x180 --msaa 4
            --out ${PROJECT_BINARY_DIR}/test-output/default_scene-${backend}.png)
  set_tests_properties(tools.viewer-default-scene-${backend} PROPERTIES LABELS "tools;golden"
    FIXTURES_SETUP default-scene-${backend} PASS_REGULAR_EXPRESSION "wrote .*default_scene-${backend}.png"
    ENVIRONMENT "${tool_environment}")
  add_test(NAME tools.default-scene-matches-golden-${backend}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_png.py ${PROJECT_SOURCE_DIR}/tests/golden/default_scene.png
            ${PROJECT_BINARY_DIR}/test-output/default_scene-${backend}.png 2 0.001 45)
  set_tests_properties(tools.default-scene-matches-golden-${backend} PROPERTIES LABELS "tools;golden"
    FIXTURES_REQUIRED default-scene-${backend})
endforeach()

add_test(NAME tools.viewer-rejects-an-unsupported-sample-count
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:facet-viewer>;--headless;--msaa;3;--size;64x64;--out;${PROJECT_BINARY_DIR}/test-output/msaa3.png"
          "-DEXPECT=MSAA 3x is not supported by this device; supported: 1" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set_tests_properties(tools.viewer-rejects-an-unsupported-sample-count PROPERTIES LABELS tools
  ENVIRONMENT "${tool_environment}")

# A malformed number on the command line is an error naming the flag, not an uncaught exception.
add_test(NAME tools.viewer-rejects-a-malformed-number
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:facet-viewer>;--headless;--frames;3x"
          "-DEXPECT=--frames wants a whole number, got '3x'" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set_tests_properties(tools.viewer-rejects-a-malformed-number PROPERTIES LABELS tools)
# An animation the scene does not have is an error naming it and what the scene has.
add_test(NAME tools.viewer-rejects-an-animation-the-scene-lacks
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:facet-viewer>;--headless;--animation;2;--size;64x64;--out;${PROJECT_BINARY_DIR}/test-output/animation2.png"
          "-DEXPECT=--animation 2: the default scene has 0 animation" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set_tests_properties(tools.viewer-rejects-an-animation-the-scene-lacks PROPERTIES LABELS tools
  ENVIRONMENT "${tool_environment}")
add_test(NAME tools.viewer-rejects-a-variant-the-scene-lacks
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:facet-viewer>;--headless;--variant;blue;--size;64x64;--out;${PROJECT_BINARY_DIR}/test-output/variant.png"
          "-DEXPECT=--variant: the default scene: no material variant 'blue'; the scene has none" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set_tests_properties(tools.viewer-rejects-a-variant-the-scene-lacks PROPERTIES LABELS tools
  ENVIRONMENT "${tool_environment}")
add_test(NAME tools.bench-rejects-a-malformed-number
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:facet-bench>;--renderer;--objects;-5"
          "-DEXPECT=--objects wants a whole number, got '-5'" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set_tests_properties(tools.bench-rejects-a-malformed-number PROPERTIES LABELS tools)

add_test(NAME tools.reference-writes-pfm-and-png
  COMMAND $<TARGET_FILE:facet-reference> --size 64x36 --spp 4 --out ${PROJECT_BINARY_DIR}/test-output/reference-tool)
set_tests_properties(tools.reference-writes-pfm-and-png PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "wrote .*reference-tool/reference.pfm and .*reference-tool/reference.png")

# facet-bench --quick keeps the benchmark working: it must write its tables, its data and its images.
add_test(NAME tools.bench-quick
  COMMAND ${CMAKE_COMMAND} -E env XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/test-runtime FACET_SHADER_CACHE=${PROJECT_BINARY_DIR}/test-shader-cache
          $<TARGET_FILE:facet-bench> --quick --out ${PROJECT_BINARY_DIR}/test-output/bench)
set_tests_properties(tools.bench-quick PROPERTIES LABELS "tools;bench" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "wrote .*bench/renderer.csv and renderer.json" FIXTURES_SETUP bench-output)
# The raw Vulkan baseline is checked by the validation layer (synchronization included), forced on through the
# loader because facet-bench times with validation off; the raw OpenGL one checks glGetError itself.
add_test(NAME tools.bench-overhead-validated
  COMMAND ${CMAKE_COMMAND} -E env XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/test-runtime FACET_SHADER_CACHE=${PROJECT_BINARY_DIR}/test-shader-cache
          VK_LOADER_LAYERS_ENABLE=*validation VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT
          $<TARGET_FILE:facet-bench> --quick --overhead --out ${PROJECT_BINARY_DIR}/test-output/bench-overhead)
set_tests_properties(tools.bench-overhead-validated PROPERTIES LABELS "tools;bench;vulkan" TIMEOUT 120
  PASS_REGULAR_EXPRESSION "wrote .*bench-overhead/overhead.csv and overhead.json"
  FAIL_REGULAR_EXPRESSION "Validation Error|Validation Warning|drew different images")
add_test(NAME tools.bench-skip-quick
  COMMAND ${CMAKE_COMMAND} -E env XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/test-runtime FACET_SHADER_CACHE=${PROJECT_BINARY_DIR}/test-shader-cache
          $<TARGET_FILE:facet-bench> --quick --skip --out ${PROJECT_BINARY_DIR}/test-output/bench-skip)
set_tests_properties(tools.bench-skip-quick PROPERTIES LABELS "tools;bench" TIMEOUT 120
  PASS_REGULAR_EXPRESSION "wrote .*bench-skip/skip.csv and skip.json" FIXTURES_SETUP bench-skip-output)
add_test(NAME tools.bench-skip-quick-output
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_output.py --skip ${PROJECT_BINARY_DIR}/test-output/bench-skip)
set_tests_properties(tools.bench-skip-quick-output PROPERTIES LABELS "tools;bench" FIXTURES_REQUIRED bench-skip-output)
add_test(NAME tools.bench-quick-output
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_output.py ${PROJECT_BINARY_DIR}/test-output/bench)
set_tests_properties(tools.bench-quick-output PROPERTIES LABELS "tools;bench" FIXTURES_REQUIRED bench-output)
# scripts/plot-bench charts the quick run, where Debian's python3-matplotlib is there for its interpreter
# (/usr/bin/python3).
execute_process(COMMAND /usr/bin/python3 -c "import matplotlib" RESULT_VARIABLE matplotlib_missing
                OUTPUT_QUIET ERROR_QUIET)
if(matplotlib_missing EQUAL 0)
  add_test(NAME tools.plot-bench-charts-the-quick-run
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/plot-bench ${PROJECT_BINARY_DIR}/test-output/bench/results.csv
            --out ${PROJECT_BINARY_DIR}/test-output/bench/chart)
  set_tests_properties(tools.plot-bench-charts-the-quick-run PROPERTIES LABELS "tools;bench"
    FIXTURES_REQUIRED bench-output PASS_REGULAR_EXPRESSION "wrote .*bench/chart.svg and .*bench/chart.png \\([0-9]+ points")
  add_test(NAME tools.plot-bench-rejects-a-file-that-is-not-results
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${PROJECT_SOURCE_DIR}/scripts/plot-bench;${PROJECT_SOURCE_DIR}/README.md"
            "-DEXPECT=README.md: no column" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
  set_tests_properties(tools.plot-bench-rejects-a-file-that-is-not-results PROPERTIES LABELS "tools;bench")
else()
  message(WARNING "python3-matplotlib not found (scripts/install-deps installs it): scripts/plot-bench is not tested")
endif()

# A short soak: 600 windowed frames with two in flight, a resize every 50 and a scene reload every 150; fails
# when live objects change. Shadows make its frames dear (90 s for Vulkan in the dev build): the limit leaves
# room for ASan. One process per backend: under the
# sanitizers GLFW could not start a second time in one process.
foreach(backend opengl vulkan)
  add_test(NAME tools.bench-soak-quick-${backend}
    COMMAND ${CMAKE_COMMAND} -E env XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/test-runtime FACET_SHADER_CACHE=${PROJECT_BINARY_DIR}/test-shader-cache
            ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_in_xvfb.py
            $<TARGET_FILE:facet-bench> --quick --soak --backend ${backend} --out ${PROJECT_BINARY_DIR}/test-output/bench-soak-${backend})
  set_tests_properties(tools.bench-soak-quick-${backend} PROPERTIES LABELS "tools;bench;window" TIMEOUT 600
    PASS_REGULAR_EXPRESSION "soak flat" FAIL_REGULAR_EXPRESSION "grew")
endforeach()

# facet-particles: a compute-driven indirect draw that lands the same picture on both backends (the draw list
# is filled in atomic order, but additive blending of the same particles is order-independent here).
foreach(backend opengl vulkan)
  add_test(NAME tools.particles-${backend}
    COMMAND $<TARGET_FILE:facet-particles> --backend ${backend} --count 20000 --frames 40 --size 320x180
            --out ${PROJECT_BINARY_DIR}/test-output/particles-${backend}.png)
  set_tests_properties(tools.particles-${backend} PROPERTIES LABELS tools FIXTURES_SETUP particle-images
    PASS_REGULAR_EXPRESSION "20000 particles, 40 frames, [1-9][0-9]* drawn in the last"
    ENVIRONMENT "${tool_environment}")
endforeach()
add_test(NAME tools.particles-images-match
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_png.py ${PROJECT_BINARY_DIR}/test-output/particles-opengl.png
          ${PROJECT_BINARY_DIR}/test-output/particles-vulkan.png 2 0.001 45)
set_tests_properties(tools.particles-images-match PROPERTIES LABELS tools FIXTURES_REQUIRED particle-images)
add_test(NAME tools.particles-rejects-zero-particles
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:facet-particles>;--count;0;--headless"
          "-DEXPECT=--count must be at least 1" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set_tests_properties(tools.particles-rejects-zero-particles PROPERTIES LABELS tools)

# facet-bench's compute section: the raw Vulkan baselines under the validation layer with synchronization
# validation (their hand-placed barriers must be right), the chain images of both sides compared.
add_test(NAME tools.bench-compute-validated
  COMMAND ${CMAKE_COMMAND} -E env XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/test-runtime FACET_SHADER_CACHE=${PROJECT_BINARY_DIR}/test-shader-cache
          VK_LOADER_LAYERS_ENABLE=*validation VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT
          $<TARGET_FILE:facet-bench> --quick --compute --out ${PROJECT_BINARY_DIR}/test-output/bench-compute)
set_tests_properties(tools.bench-compute-validated PROPERTIES LABELS "tools;bench;vulkan" TIMEOUT 120
  PASS_REGULAR_EXPRESSION "wrote .*bench-compute/compute.csv and compute.json"
  FAIL_REGULAR_EXPRESSION "Validation Error|Validation Warning|drew different")

# The tutorial's program draws its cube on both backends, and docs/tutorial.md quotes it as it is.
foreach(backend opengl vulkan)
  add_test(NAME tools.tutorial-${backend}-headless
    COMMAND $<TARGET_FILE:facet-tutorial> --backend ${backend} --out ${PROJECT_BINARY_DIR}/test-output/tutorial-${backend}.png)
  set_tests_properties(tools.tutorial-${backend}-headless PROPERTIES LABELS tools FIXTURES_SETUP tutorial-images
    PASS_REGULAR_EXPRESSION "${backend} drew the cube into .*tutorial-${backend}.png" ENVIRONMENT "${tool_environment}")
  add_test(NAME tools.tutorial-window-${backend}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tutorial_window.py $<TARGET_FILE:facet-tutorial> ${backend})
  set_tests_properties(tools.tutorial-window-${backend} PROPERTIES LABELS "tools;window" TIMEOUT 120
    ENVIRONMENT "${tool_environment}")
endforeach()
add_test(NAME tools.tutorial-images-show-the-cube
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_tutorial_image.py
          ${PROJECT_BINARY_DIR}/test-output/tutorial-opengl.png ${PROJECT_BINARY_DIR}/test-output/tutorial-vulkan.png)
set_tests_properties(tools.tutorial-images-show-the-cube PROPERTIES LABELS tools FIXTURES_REQUIRED tutorial-images)
add_test(NAME tools.tutorial-snippets-match-the-sources
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_tutorial_snippets.py
          ${PROJECT_SOURCE_DIR}/docs/tutorial.md ${PROJECT_SOURCE_DIR})
set_tests_properties(tools.tutorial-snippets-match-the-sources PROPERTIES LABELS tools)

# Every program: an unknown option prints the error and the help and exits 2; --help lists the options with
# their defaults and exits 0.
foreach(program facet-viewer facet-triangle facet-particles facet-bench facet-shaderc facet-info facet-reference)
  # facet-shaderc would first say that it was given no shader.
  set(input "")
  if(program STREQUAL "facet-shaderc")
    set(input ";shader.glsl")
  endif()
  add_test(NAME tools.${program}-refuses-an-unknown-option
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:${program}>;--no-such-option${input}"
            "-DEXPECT=${program}: The following argument was not expected: --no-such-option"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_usage_error.cmake)
  add_test(NAME tools.${program}-help COMMAND $<TARGET_FILE:${program}> --help)
  set_tests_properties(tools.${program}-refuses-an-unknown-option tools.${program}-help PROPERTIES LABELS tools
    ENVIRONMENT "XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/test-runtime")
  set_tests_properties(tools.${program}-help PROPERTIES PASS_REGULAR_EXPRESSION "Usage: ${program} .*-h,--help")
endforeach()
set_tests_properties(tools.facet-viewer-help PROPERTIES PASS_REGULAR_EXPRESSION "--msaa N=4 .*--exposure X=1")
add_test(NAME tools.facet-tutorial-help COMMAND $<TARGET_FILE:facet-tutorial> --help)
set_tests_properties(tools.facet-tutorial-help PROPERTIES LABELS tools PASS_REGULAR_EXPRESSION "usage: facet-tutorial")
add_test(NAME tools.facet-tutorial-refuses-an-unknown-option
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:facet-tutorial>;--no-such-option" "-DEXPECT=usage: facet-tutorial"
          -DSTATUS=2 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set_tests_properties(tools.facet-tutorial-refuses-an-unknown-option PROPERTIES LABELS tools)
