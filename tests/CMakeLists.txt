find_package(GTest REQUIRED)
include(GoogleTest)

# Test helpers: paths to the shared real data and to the built executable.
add_library(speechface_test_support STATIC support/test_paths.cpp support/child_process.cpp
  support/raw_pcm.cpp)
target_include_directories(speechface_test_support PUBLIC support)
target_compile_definitions(speechface_test_support PRIVATE
  SPEECHFACE_SHARED_DATA="${SPEECHFACE_SHARED_DATA}"
  SPEECHFACE_ASSETS_DIR="${SPEECHFACE_ASSETS_DIR}"
  SPEECHFACE_BINARY="$<TARGET_FILE:speechface>")
target_link_libraries(speechface_test_support PUBLIC GTest::gtest speechface::capture)
speechface_warnings(speechface_test_support)

# speechface_test(<name> [SERIAL] SOURCES <sources...> LIBS <libs...>)
# SERIAL: real-time tests (devices on loopback) that must not share the CPU
# with other tests.
function(speechface_test name)
  cmake_parse_arguments(T "SERIAL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} speechface_test_support GTest::gtest_main)
  speechface_warnings(${name})
  if(T_SERIAL)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endfunction()

if(SPEECHFACE_BUILD_TESTS)
  add_subdirectory(capture)
  add_subdirectory(audio)
  add_subdirectory(vision)
  add_subdirectory(render)
  add_subdirectory(fuzz)
  add_subdirectory(app)
endif()
if(SPEECHFACE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
