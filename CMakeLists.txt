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

# Installation: `cmake --install build --prefix P` (docs/user-guide.md#installing). The layout
# is fixed, bin/ beside share/, as tools/locate.sh finds the binary and the cases from it.
install(TARGETS periship RUNTIME DESTINATION bin)
# Linked without a RUNPATH, as installed: it needs none (libhdf5_serial.so.103 is in the system's
# library folder; hdf5/serial/ holds only the link-time symlink), and ld drops the empty entry
# that ends CMake's build RUNPATH, so `cmake --install` could not rewrite it.
set_target_properties(periship PROPERTIES BUILD_WITH_INSTALL_RPATH ON)
# Case files with the meshes they name (paths inside a case are relative to its folder).
install(DIRECTORY cases/ DESTINATION share/periship/cases)
# The tools a user runs on a run's folder; not the ones that install packages or build the
# source tree (install_deps.sh, run_demo.sh, test*.sh) or format it (format.sh).
file(GLOB PERISHIP_PYTHON_TOOLS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/*.py)
install(PROGRAMS ${PERISHIP_PYTHON_TOOLS} tools/run_paper_cases.sh tools/run_free_running.sh tools/measure_scaling.sh
        DESTINATION share/periship/tools)
install(FILES tools/locate.sh DESTINATION share/periship/tools)
# README.md and docs/ keep their places relative to each other, so their links still resolve.
install(FILES README.md CHANGELOG.md DESTINATION share/doc/periship)
install(DIRECTORY docs/ DESTINATION share/doc/periship/docs)

# The Debian package: `cpack -G DEB` in the build folder. dpkg-shlibdeps finds the libraries'
# packages (libyaml-cpp0.7, libhdf5-103-1, libbullet3.24, libgomp1, ...); the Python tools'
# modules are listed by hand.
set(CPACK_PACKAGE_NAME periship)
set(CPACK_PACKAGE_CONTACT "periship maintainers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "peridynamic sea ice and a rigid ship: ship navigation in ice rubble")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "periship simulates a ship sailing through broken sea ice: the ice is a bond-based peridynamic
solid, the ship a rigid body stepped by Bullet. The package holds the periship program, the
example cases in /usr/share/periship/cases, the plot tools in /usr/share/periship/tools and
the documentation in /usr/share/doc/periship.")
if(PERISHIP_NATIVE)
  # -march=native binds the binary to CPUs like the build machine's.
  string(APPEND CPACK_DEBIAN_PACKAGE_DESCRIPTION
         "\nThis build is compiled for its build machine's CPU (-march=native); build with\n-DPERISHIP_NATIVE=OFF for a package that runs on any x86-64.")
endif()
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-matplotlib, python3-h5py, python3-numpy, python3-yaml")
# mpirun for `periship sweep` under MPI; ParaView reads results.xdmf.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "openmpi-bin, paraview")
include(CPack)
