find_package(ZLIB REQUIRED)  # test_model_file writes a format-1 file with its checksum

add_library(speechface_synthetic_corpus STATIC ${CMAKE_CURRENT_SOURCE_DIR}/../support/synthetic_corpus.cpp)
target_include_directories(speechface_synthetic_corpus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(speechface_synthetic_corpus PUBLIC speechface::audio)
speechface_warnings(speechface_synthetic_corpus)

speechface_test(audio_tests
  SOURCES
    test_bark_features.cpp
    test_block_grid.cpp
    test_corpus.cpp
    test_level_meter.cpp
    test_model_file.cpp
    test_pitch.cpp
    test_predictor.cpp
    test_simulated_speaker.cpp
    test_streaming.cpp
  LIBS speechface::audio speechface_synthetic_corpus ZLIB::ZLIB)
