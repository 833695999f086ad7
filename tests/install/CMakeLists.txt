# A tiny project that uses an installed casadyn through find_package(casadyn): configured,
# built and run by run.sh (the ctest test install_consumer) against `cmake --install` of the
# main build.
cmake_minimum_required(VERSION 3.22)
project(casadyn_install_consumer LANGUAGES CXX)

find_package(casadyn 0.2 CONFIG REQUIRED)

# Layers 1-4 only: no CasADi needed.
add_executable(consumer_core main_core.cpp)
target_link_libraries(consumer_core PRIVATE casadyn::core)

# The whole library, with CasADi.
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE casadyn::casadyn)

# Warnings are errors in the consumer's sources; the installed headers come through imported
# targets (-isystem), as a user's build sees them.
target_compile_options(consumer_core PRIVATE -Wall -Wextra -Werror)
target_compile_options(consumer PRIVATE -Wall -Wextra -Werror)
