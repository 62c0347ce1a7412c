add_library(speechface_take_fuzz STATIC take_reader_fuzz.cpp)
target_include_directories(speechface_take_fuzz PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(speechface_take_fuzz PUBLIC speechface::capture)
speechface_warnings(speechface_take_fuzz)

speechface_test(fuzz_tests SOURCES test_take_reader_mutations.cpp LIBS speechface_take_fuzz)

# The libFuzzer target itself, with clang: cmake -DSPEECHFACE_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++
option(SPEECHFACE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(SPEECHFACE_FUZZ)
  add_executable(fuzz_take_reader fuzz_take_reader_main.cpp)
  target_compile_options(fuzz_take_reader PRIVATE -fsanitize=fuzzer,address)
  target_link_options(fuzz_take_reader PRIVATE -fsanitize=fuzzer,address)
  target_link_libraries(fuzz_take_reader PRIVATE speechface_take_fuzz)
endif()
