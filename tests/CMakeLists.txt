find_package(GTest REQUIRED)
include(GoogleTest)
# One test program per source folder (tests mirror src/), and `input` for bad input across
# them (case checks, hull files, the fuzz test), labelled so `ctest -L input` runs it alone.
foreach(area peri scene io ship coupling app input)
  file(GLOB area_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(area_sources)
    add_executable(test_${area} ${area_sources})
    target_include_directories(test_${area} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(test_${area} PRIVATE periship_app GTest::gtest_main)
    target_compile_definitions(test_${area} PRIVATE
      PERISHIP_SOURCE_DIR="${CMAKE_SOURCE_DIR}" PERISHIP_BINARY="$<TARGET_FILE:periship>")
    add_dependencies(test_${area} periship)
    # TIMEOUT: the two longest calibration runs take ~4-7 min when they share 2 cores.
    set(area_labels "")
    if(area STREQUAL "input")
      set(area_labels LABELS input)
    endif()
    gtest_discover_tests(test_${area} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200 ${area_labels})
  endif()
endforeach()
