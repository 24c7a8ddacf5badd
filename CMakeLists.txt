cmake_minimum_required(VERSION 3.25)
project(periship VERSION 0.1 LANGUAGES C CXX)

# Release by default: the bond loop is the cost, and a Debug build is ~20x slower.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PERISHIP_NATIVE "Compile for this machine's CPU (-march=native): lets the bond loop use AVX2/FMA" ON)
option(PERISHIP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PERISHIP_BUILD_BENCH "Build the Google Benchmark programs" ON)
# For running the fuzz test (tests/input) under AddressSanitizer and UndefinedBehaviorSanitizer
# in a build folder of its own; off by default (CI builds once, without it). Any report aborts.
option(PERISHIP_SANITIZE "Build with -fsanitize=address,undefined (slow; for the fuzz test)" OFF)
if(PERISHIP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependencies: Debian 12 packages only (see README). Nothing is downloaded.
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
# Bullet's double-precision build; the default 'bullet' module is single precision and mixing
# the two breaks the ABI silently. Found now so the ship issue adds no build surgery.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(CGAL REQUIRED)

# -fno-math-errno lets sqrt vectorise in the bond loop; -fno-trapping-math lets it convert the
# single-precision stiffness to double under the fracture select (no FP traps are used). Not
# -ffast-math, which would let the compiler assume no NaN and defeat the run guard.
set(PERISHIP_FLAGS -Wall -Wextra -fno-math-errno -fno-trapping-math)
# 256-bit vectors even where the CPU has AVX-512: on this project's AMD EPYC (Zen 4, which
# splits a 512-bit operation in two) g++ 12 picks 512-bit vectors for -march=native, and the
# bond loop's gathers, square roots and divisions then ran 1.3-1.5x slower on two threads
# than with 256-bit ones (bench_bond_loop, docs/performance.md). Intel's AVX-512 CPUs already default to 256.
if(PERISHIP_NATIVE)
  list(APPEND PERISHIP_FLAGS -march=native -mprefer-vector-width=256)
endif()

file(GLOB_RECURSE PERISHIP_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/src/numerics/*.cpp ${CMAKE_SOURCE_DIR}/src/io/*.cpp ${CMAKE_SOURCE_DIR}/src/peri/*.cpp ${CMAKE_SOURCE_DIR}/src/field/*.cpp
     ${CMAKE_SOURCE_DIR}/src/forces/*.cpp ${CMAKE_SOURCE_DIR}/src/ship/*.cpp ${CMAKE_SOURCE_DIR}/src/approx/*.cpp
     ${CMAKE_SOURCE_DIR}/src/coupling/*.cpp ${CMAKE_SOURCE_DIR}/src/scene/*.cpp)
# The Voronoi cells (and the polygon helpers they use) are the one CGAL user, built apart:
# CGAL's interface adds -frounding-math, which must not reach the bond loop.
set(PERISHIP_VORONOI_SOURCES ${CMAKE_SOURCE_DIR}/src/field/voronoi_cells.cpp ${CMAKE_SOURCE_DIR}/src/field/polygon2.cpp)
list(REMOVE_ITEM PERISHIP_CORE_SOURCES ${PERISHIP_VORONOI_SOURCES})
add_library(periship_voronoi STATIC ${PERISHIP_VORONOI_SOURCES})
target_include_directories(periship_voronoi PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(periship_voronoi PRIVATE -Wall -Wextra)
target_link_libraries(periship_voronoi PRIVATE CGAL::CGAL)

add_library(periship_core STATIC ${PERISHIP_CORE_SOURCES})
target_include_directories(periship_core PUBLIC ${CMAKE_SOURCE_DIR}/src ${HDF5_INCLUDE_DIRS})
target_compile_options(periship_core PUBLIC ${PERISHIP_FLAGS})
target_link_libraries(periship_core PUBLIC OpenMP::OpenMP_CXX yaml-cpp ${HDF5_C_LIBRARIES}
                      Eigen3::Eigen PkgConfig::BULLET periship_voronoi)
# Header-only (io/json.hpp); public: run/'s headers pass the summary as io::Json.
target_link_libraries(periship_core PUBLIC nlohmann_json::nlohmann_json)

# The command line's logic is a library too, so the tests can drive a run without a process.
file(GLOB_RECURSE PERISHIP_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/run/*.cpp ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
list(REMOVE_ITEM PERISHIP_APP_SOURCES ${CMAKE_SOURCE_DIR}/src/cli/main.cpp)
add_library(periship_app STATIC ${PERISHIP_APP_SOURCES})
# CLI11 (header-only) reads the command line, in cli/command_line.cpp alone.
find_package(CLI11 CONFIG REQUIRED)
target_link_libraries(periship_app PUBLIC periship_core PRIVATE CLI11::CLI11)
# `periship --version`: the project's version and the commit the build folder was configured at
# ("unknown" outside a git checkout or without git).
set(PERISHIP_COMMIT unknown)
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                  RESULT_VARIABLE git_result OUTPUT_VARIABLE git_commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(git_result EQUAL 0)
    set(PERISHIP_COMMIT ${git_commit})
  endif()
endif()
add_executable(periship src/cli/main.cpp)
target_compile_definitions(periship PRIVATE PERISHIP_VERSION="${PROJECT_VERSION}" PERISHIP_COMMIT="${PERISHIP_COMMIT}")
target_link_libraries(periship PRIVATE periship_app)

if(PERISHIP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PERISHIP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
