find_package(benchmark REQUIRED)

add_library(speechface_bench_main STATIC bench_main.cpp)
target_link_libraries(speechface_bench_main PUBLIC benchmark::benchmark speechface_app)
target_include_directories(speechface_bench_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
speechface_warnings(speechface_bench_main)

# speechface_bench(<name> <sources...> LIBS <libs...>): not part of ctest; run
# with ./run.sh bench (speed is measured there, never asserted in a unit test).
function(speechface_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} speechface_bench_main)
  speechface_warnings(${name})
endfunction()

speechface_bench(bench_audio SOURCES bench_audio.cpp LIBS speechface::audio)
speechface_bench(bench_capture SOURCES bench_capture.cpp LIBS speechface_app speechface_test_support)
speechface_bench(bench_vision SOURCES bench_vision.cpp LIBS speechface::vision speechface_test_support)
speechface_bench(bench_render SOURCES bench_render.cpp LIBS speechface::render speechface_test_support)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BENCH_IMGUI REQUIRED IMPORTED_TARGET imgui)
speechface_bench(bench_panel SOURCES bench_panel.cpp LIBS speechface_app PkgConfig::BENCH_IMGUI)
