pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(SOXR REQUIRED IMPORTED_TARGET soxr)
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
pkg_check_modules(FLANN REQUIRED IMPORTED_TARGET flann)
find_package(ZLIB REQUIRED)

add_module(audio
  SOURCES
    src/bark_filterbank.cpp
    src/block_grid.cpp
    src/corpus.cpp
    src/delay_line.cpp
    src/evaluation.cpp
    src/features.cpp
    src/fft.cpp
    src/lpc.cpp
    src/metrics.cpp
    src/model.cpp
    src/model_file.cpp
    src/neighbour_index.cpp
    src/normalizer.cpp
    src/pitch.cpp
    src/smoothing.cpp
    src/sound_file.cpp
    src/trajectory.cpp
  PUBLIC
    speechface::capture
  PRIVATE
    PkgConfig::SNDFILE PkgConfig::SOXR PkgConfig::FFTW3F PkgConfig::FLANN ZLIB::ZLIB)
