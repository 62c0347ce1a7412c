find_package(nlohmann_json REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
speechface_test(app_tests SERIAL
  SOURCES test_cli.cpp test_live_calibration.cpp test_live_devices.cpp test_live_markers.cpp test_live_model.cpp test_live_playback.cpp test_live_recording.cpp test_pipeline.cpp test_panel.cpp test_take_start_markers.cpp
  LIBS speechface_app speechface_synthetic_corpus nlohmann_json::nlohmann_json ${OpenCV_LIBS})
add_dependencies(app_tests speechface)
