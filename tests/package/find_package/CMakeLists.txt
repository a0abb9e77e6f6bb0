# A project that uses an installed Facet: cmake -S . -B build -DCMAKE_PREFIX_PATH=PREFIX. It builds the
# tutorial's program and a renderer program, as any user's project would.
cmake_minimum_required(VERSION 3.25)
project(facet-find-package-consumer LANGUAGES CXX)

find_package(Facet 0.1 CONFIG REQUIRED)
message(STATUS "Facet ${Facet_VERSION} from ${Facet_DIR}, backends: ${Facet_BACKENDS}")

include(../consumer_programs.cmake)
