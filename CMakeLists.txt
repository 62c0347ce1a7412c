cmake_minimum_required(VERSION 3.25)
project(speechface VERSION 0.1.0 LANGUAGES C CXX)

# speechface: speech-driven facial animation (Kakumanu et al., PUI 2001).
# One static library per module (capture, vision, audio, render, ui), the
# `speechface` executable in app/, GoogleTest suites in tests/ and Google
# Benchmark targets in tests/bench.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SPEECHFACE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SPEECHFACE_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(SPEECHFACE_WERROR "Treat warnings in our own code as errors" ON)

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)

# Warnings apply to our own targets only; third-party headers come in as
# SYSTEM includes (pkg-config imported targets) and do not trip -Werror.
function(speechface_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           -Wnon-virtual-dtor)
  if(SPEECHFACE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# add_module(<name> SOURCES ... [PUBLIC ...] [PRIVATE ...])
# Creates the static library speechface_<name> (alias speechface::<name>) with
# public headers in <name>/include/<name>/ and private code in <name>/src/.
function(add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(speechface_${name} STATIC ${M_SOURCES})
  add_library(speechface::${name} ALIAS speechface_${name})
  target_include_directories(speechface_${name}
    PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(speechface_${name} PUBLIC ${M_PUBLIC} PRIVATE ${M_PRIVATE})
  speechface_warnings(speechface_${name})
endfunction()

# Where the shared real-data folder is expected (tests skip when it is absent).
set(SPEECHFACE_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder with the real test data (see ../shared/data/README.md)")
set(SPEECHFACE_ASSETS_DIR "${CMAKE_SOURCE_DIR}/assets")

add_subdirectory(capture)
add_subdirectory(audio)
add_subdirectory(vision)
add_subdirectory(render)
add_subdirectory(ui)
add_subdirectory(app)

if(SPEECHFACE_BUILD_TESTS OR SPEECHFACE_BUILD_BENCH)
  enable_testing()
  add_subdirectory(tests)
endif()
