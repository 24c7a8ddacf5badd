find_package(GTest REQUIRED)
# Optional: Debian's Open MPI launcher, for the test of `periship sweep` under mpirun.
find_program(PERISHIP_MPIRUN_PROGRAM mpirun)
if(NOT PERISHIP_MPIRUN_PROGRAM)
  set(PERISHIP_MPIRUN_PROGRAM "")
endif()
include(GoogleTest)
# One test program per source folder (tests mirror src/), plus `hard` (the hard cases of
# cases/hard), `input` (bad input across them: case checks, hull files, the fuzz test) and
# `free_running` (the check of free-running against prescribed-speed resistance) and `install`
# (cmake --install and the Debian package).
foreach(area numerics io peri field forces ship approx coupling scene run cli layout hard input free_running install)
  file(GLOB area_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(area_sources)
    add_executable(test_${area} ${area_sources})
    target_include_directories(test_${area} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(test_${area} PRIVATE periship_app GTest::gtest_main)
    target_compile_definitions(test_${area} PRIVATE
      PERISHIP_SOURCE_DIR="${CMAKE_SOURCE_DIR}" PERISHIP_BINARY="$<TARGET_FILE:periship>"
      PERISHIP_MPIRUN="${PERISHIP_MPIRUN_PROGRAM}")
    add_dependencies(test_${area} periship)
    # TIMEOUT: the two longest calibration runs take ~4-7 min when they share 2 cores.
    # Each program's tests carry its folder's name as a label: ctest -L hard, ctest -L input.
    # OMP_WAIT_POLICY=PASSIVE: tools/test.sh runs one OpenMP thread per test, but the tests
    # that set two threads themselves, and a plain `ctest -j2`, put two busy processes of two
    # threads on two cores, and a thread spinning at a barrier while its partner waits for a
    # core wastes its slice (plain ctest -j2: the suite took 610 s, the longest test 395 s
    # against 100 s alone; passive: 298 s; passive waiting costs that test 14 % alone).
    set(area_labels ${area})
    gtest_discover_tests(test_${area} DISCOVERY_TIMEOUT 60
                         PROPERTIES TIMEOUT 1200 LABELS "${area_labels}" ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
  endif()
endforeach()

# The Python tools (tools/periship_results.py, the plot scripts) on short runs of the built
# periship, label `tools`; exit 77 (skipped) when h5py, numpy, matplotlib or yaml is missing.
set(PERISHIP_PYTHON /usr/bin/python3 CACHE FILEPATH "the Python that runs tools/ (Debian's, with python3-h5py)")
if(EXISTS ${PERISHIP_PYTHON})
  foreach(tool_test results plots)
    add_test(NAME python.${tool_test}
             COMMAND ${PERISHIP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_${tool_test}.py $<TARGET_FILE:periship>)
    set_tests_properties(python.${tool_test} PROPERTIES LABELS tools SKIP_RETURN_CODE 77 TIMEOUT 600
                         ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE;MPLBACKEND=Agg")
  endforeach()
endif()
# The install test runs `cmake --install` and `cpack` on this build folder.
if(TARGET test_install)
  target_compile_definitions(test_install PRIVATE PERISHIP_CMAKE="${CMAKE_COMMAND}" PERISHIP_CPACK="${CMAKE_CPACK_COMMAND}"
                             PERISHIP_BUILD_DIR="${CMAKE_BINARY_DIR}")
endif()
