pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(SOXR REQUIRED IMPORTED_TARGET soxr)
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
pkg_check_modules(FLANN REQUIRED IMPORTED_TARGET flann)
pkg_check_modules(ESPEAK REQUIRED IMPORTED_TARGET espeak-ng)
find_package(ZLIB REQUIRED)

add_module(audio
  SOURCES
    src/bark_filterbank.cpp
    src/block_grid.cpp
    src/coarticulation.cpp
    src/corpus.cpp
    src/delay_line.cpp
    src/evaluation.cpp
    src/features.cpp
    src/level_meter.cpp
    src/fft.cpp
    src/lpc.cpp
    src/metrics.cpp
    src/mocha_ema.cpp
    src/model.cpp
    src/model_file.cpp
    src/neighbour_index.cpp
    src/normalizer.cpp
    src/pitch.cpp
    src/simulated_microphone.cpp
    src/simulated_speaker.cpp
    src/smoothing.cpp
    src/streaming_lip_sync.cpp
    src/sound_file.cpp
    src/speech_synth.cpp
    src/trajectory.cpp
  PUBLIC
    speechface::capture
  PRIVATE
    PkgConfig::SNDFILE PkgConfig::SOXR PkgConfig::FFTW3F PkgConfig::FLANN PkgConfig::ESPEAK ZLIB::ZLIB)

# FLANN's distance functors are templates compiled here; -O3 lets GCC vectorise
# their unrolled float loops (the exact 2 k-row query: 54 -> 40 us, tests/bench).
set_source_files_properties(src/neighbour_index.cpp PROPERTIES COMPILE_OPTIONS "-O3")
