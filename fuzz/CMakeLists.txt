# Fuzz targets: each file fuzz_NAME.cpp defines LLVMFuzzerTestOneInput.
# - With FACET_BUILD_FUZZERS (the fuzz preset, clang), facet-fuzz-NAME links libFuzzer, and the test
#   fuzz.NAME runs it for FACET_FUZZ_SECONDS from seeds/NAME, regressions/NAME and, where present, the
#   shared assets; it fails on any crash, leak, timeout or broken invariant, leaving the input in
#   fuzz-artifacts/ (copy it to regressions/NAME, creating the folder if need be).
# - In every other build with tests, facet-replay-NAME runs the same code over seeds/NAME and
#   regressions/NAME as the test fuzz-replay.NAME, so every input that once failed stays a regression test.
set(FACET_FUZZ_SECONDS 60 CACHE STRING "How long the fuzz tests run each target")

set(shared_assets ${PROJECT_SOURCE_DIR}/../shared/assets)
# Beyond seeds/NAME and regressions/NAME, the fuzz tests start from these.
set(fuzz_corpus_gltf_import)
foreach(dir invalid valid-edge-cases)
  if(IS_DIRECTORY ${shared_assets}/${dir})
    list(APPEND fuzz_corpus_gltf_import ${shared_assets}/${dir})
  endif()
endforeach()
set(fuzz_corpus_shader_preprocessor ${PROJECT_SOURCE_DIR}/shaders ${PROJECT_SOURCE_DIR}/tests/conformance/shaders)
# The shared environments are larger than -max_len: libFuzzer takes their beginnings, headers included.
set(fuzz_corpus_environment_load)
if(IS_DIRECTORY ${shared_assets}/environments)
  list(APPEND fuzz_corpus_environment_load ${shared_assets}/environments)
endif()
set(fuzz_links_gltf_import facet_renderer)
set(fuzz_links_shader_preprocessor facet_core)
set(fuzz_links_environment_load facet_renderer)

foreach(name gltf_import shader_preprocessor environment_load)
  string(REPLACE "_" "-" dashed ${name})
  set(replayed ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    list(APPEND replayed ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  if(FACET_BUILD_FUZZERS)
    set(target facet-fuzz-${dashed})
    add_executable(${target} fuzz_${name}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    # libFuzzer writes what it finds into the first folder; the seed folders stay untouched.
    set(corpus ${PROJECT_BINARY_DIR}/fuzz-corpus/${name})
    file(MAKE_DIRECTORY ${corpus} ${PROJECT_BINARY_DIR}/fuzz-artifacts)
    add_test(NAME fuzz.${dashed}
      COMMAND ${target} -max_total_time=${FACET_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048 -max_len=16384
              -dict=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict -print_final_stats=1
              -artifact_prefix=${PROJECT_BINARY_DIR}/fuzz-artifacts/${name}-
              ${corpus} ${fuzz_corpus_${name}} ${replayed})
    set_tests_properties(fuzz.${dashed} PROPERTIES LABELS fuzz TIMEOUT 600)
  elseif(FACET_BUILD_TESTS)
    set(target facet-replay-${dashed})
    add_executable(${target} fuzz_${name}.cpp replay_main.cpp)
    add_test(NAME fuzz-replay.${dashed}
      COMMAND ${target} ${replayed})
    set_tests_properties(fuzz-replay.${dashed} PROPERTIES LABELS fuzz)
  else()
    continue()
  endif()
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(${target} PRIVATE ${fuzz_links_${name}})
endforeach()
