find_package(CLI11 CONFIG QUIET)
find_package(nlohmann_json REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

# Everything but main(): the commands, the live pipeline and its wiring, as a
# library the tests link too.
add_library(speechface_app STATIC
  src/assets.cpp
  src/capture_session.cpp
  src/cmd_calibrate.cpp
  src/cmd_devices.cpp
  src/cmd_track.cpp
  src/cmd_export.cpp
  src/image_file.cpp
  src/marker_fap_file.cpp
  src/memory_policy.cpp
  src/cmd_inspect.cpp
  src/cmd_record.cpp
  src/device_discovery.cpp
  src/devices.cpp
  src/take_report.cpp
  src/take_start_markers.cpp
  src/cmd_demo_corpus.cpp
  src/cmd_evaluate.cpp
  src/cmd_import_mocha.cpp
  src/cmd_start.cpp
  src/corpus_evaluation.cpp
  src/cmd_features.cpp
  src/cmd_panel.cpp
  src/cmd_predict.cpp
  src/cmd_render.cpp
  src/face_setup.cpp
  src/job_queue.cpp
  src/live_session.cpp
  src/live_session_devices.cpp
  src/live_session_jobs.cpp
  src/live_session_panel.cpp
  src/model_building.cpp
  src/panel_app.cpp
  src/panel_window.cpp
  src/playback_delay.cpp
  src/thread_name.cpp
  src/background_thread.cpp
  src/cmd_train.cpp
  src/evaluation_report.cpp
  src/model_options.cpp
  src/trajectory_plot.cpp)
target_include_directories(speechface_app PUBLIC src)
target_include_directories(speechface_app SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(speechface_app PUBLIC
  speechface::audio speechface::vision speechface::capture speechface::render speechface::ui nlohmann_json::nlohmann_json
  PRIVATE ${OpenCV_LIBS} PkgConfig::IMGUI PkgConfig::GLFW PkgConfig::EPOXY)
target_compile_definitions(speechface_app PRIVATE SPEECHFACE_ASSETS_DIR="${SPEECHFACE_ASSETS_DIR}")
speechface_warnings(speechface_app)

add_executable(speechface src/main.cpp)
target_link_libraries(speechface PRIVATE speechface_app)
speechface_warnings(speechface)

