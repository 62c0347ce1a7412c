pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)
pkg_check_modules(ARAVIS REQUIRED IMPORTED_TARGET aravis-0.8)
pkg_check_modules(ALSA REQUIRED IMPORTED_TARGET alsa)
pkg_check_modules(SOXR REQUIRED IMPORTED_TARGET soxr)
pkg_check_modules(V4L2 REQUIRED IMPORTED_TARGET libv4l2)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)

add_module(capture
  SOURCES
    src/alsa_microphone.cpp
    src/alsa_playback.cpp
    src/aravis_camera.cpp
    src/audio_clock.cpp
    src/av_ring.cpp
    src/csv.cpp
    src/device_clock.cpp
    src/frame.cpp
    src/line_file.cpp
    src/replay_camera.cpp
    src/sentence_script.cpp
    src/slot_assembler.cpp
    src/take_json.cpp
    src/take_reader.cpp
    src/take_recorder.cpp
    src/take_writer.cpp
    src/whole_file.cpp
    src/v4l2_camera.cpp
    src/video_file.cpp
  PUBLIC
    Threads::Threads
  PRIVATE
    PkgConfig::ALSA PkgConfig::ARAVIS PkgConfig::SOXR PkgConfig::V4L2 PkgConfig::LIBAV PkgConfig::SNDFILE nlohmann_json::nlohmann_json ZLIB::ZLIB)
