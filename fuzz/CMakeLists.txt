# The libFuzzer builds of the URDF reader and model builder (fuzz_urdf) and of the MJCF reader
# (fuzz_mjcf); scripts/fuzz.sh configures them with clang. Separate from the main build:
# everything here carries the fuzzer's coverage instrumentation and ASan + UBSan, with UBSan
# reports fatal so that libFuzzer sees them.
cmake_minimum_required(VERSION 3.22)
project(casadyn_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR} DIRECTORY)
include(${ROOT}/cmake/CasadynWarnings.cmake)

find_package(tinyxml2 CONFIG REQUIRED)
casadyn_system_dependencies(tinyxml2::tinyxml2)

set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
include(${ROOT}/cmake/CasadynSources.cmake)  # CASADYN_CORE_SOURCES

add_library(fuzz_core STATIC ${CASADYN_CORE_SOURCES})
target_include_directories(fuzz_core PUBLIC ${ROOT}/include)
target_compile_options(fuzz_core PUBLIC ${SANITIZE} -fsanitize=fuzzer-no-link -g -O1)
target_link_libraries(fuzz_core PRIVATE tinyxml2::tinyxml2)
casadyn_strict_warnings(fuzz_core)
include(${ROOT}/cmake/CasadynQhull.cmake)  # qhull for the MJCF reader's meshes, as casadyn_core's
casadyn_add_qhull(fuzz_core)

add_executable(fuzz_urdf fuzz_urdf.cpp)
target_compile_options(fuzz_urdf PRIVATE ${SANITIZE} -g -O1)
target_link_options(fuzz_urdf PRIVATE ${SANITIZE} -fsanitize=fuzzer)
target_link_libraries(fuzz_urdf PRIVATE fuzz_core)
casadyn_strict_warnings(fuzz_urdf)

add_executable(fuzz_mjcf fuzz_mjcf.cpp)
target_compile_definitions(fuzz_mjcf PRIVATE FUZZ_MJCF_DIRECTORY="${ROOT}/tests/models/mjcf")
target_compile_options(fuzz_mjcf PRIVATE ${SANITIZE} -g -O1)
target_link_options(fuzz_mjcf PRIVATE ${SANITIZE} -fsanitize=fuzzer)
target_link_libraries(fuzz_mjcf PRIVATE fuzz_core)
casadyn_strict_warnings(fuzz_mjcf)
