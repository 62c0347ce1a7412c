#!/usr/bin/env bash
# speechface: set up this machine, build, and run.
#
#   ./run.sh            install what is missing, build, run the built-in default
#   ./run.sh test       install what is missing, build, run the whole test suite
#   ./run.sh bench      install what is missing, build, run the benchmarks (tests/bench)
#   ./run.sh build      install what is missing and build only
#   ./run.sh loop [DIR] install, build, then record -> track -> evaluate on the simulated rig
#
# Debian 12. Installs its packages with apt-get (as root, or through sudo).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${SPEECHFACE_BUILD_DIR:-$here/build}"
jobs="$(nproc 2>/dev/null || echo 2)"

# Everything the build, the tests and the simulated rig need, as Debian packages.
packages=(
  build-essential cmake pkg-config git
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev zlib1g-dev
  libsndfile1-dev libsoxr-dev libfftw3-dev libflann-dev
  libopencv-dev
  libespeak-ng-dev espeak-ng
  libaravis-dev libusb-1.0-0-dev aravis-tools-cli libv4l-dev libasound2-dev alsa-utils
  aravis-tools  # arv-fake-gv-camera-0.8: the GigE Vision camera on loopback the tests start
  libavformat-dev libavcodec-dev libavutil-dev libswscale-dev ffmpeg
  libglfw3-dev libepoxy-dev libglm-dev libimgui-dev libgl1-mesa-dri libassimp-dev libstb-dev
  xvfb xauth xdotool imagemagick iproute2
)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "speechface: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "speechface: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
    sudo=(sudo)
  fi
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
}

configure_and_build() {
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  cmake --build "$build" -j "$jobs"
}

# Runs "$@" with an X display: the real one if there is one, else a virtual
# framebuffer (Mesa's software OpenGL).
with_display() {
  if [ -n "${DISPLAY:-}" ]; then "$@"; else xvfb-run -a -s "-screen 0 1920x1080x24" "$@"; fi
}

cmd="${1:-run}"
[ $# -gt 0 ] && shift
case "$cmd" in
  run)
    install_missing; configure_and_build
    exec "$build/app/speechface" start "$@" ;;
  test)
    install_missing; configure_and_build
    cd "$build"
    with_display ctest --output-on-failure -j "$jobs" --timeout 900 "$@" ;;
  bench)
    install_missing; configure_and_build
    for b in "$build"/tests/bench/bench_*; do [ -x "$b" ] && with_display "$b" "$@"; done ;;
  build)
    install_missing; configure_and_build ;;
  loop)
    install_missing; configure_and_build
    exec "$here/tests/loop/sim_loop.sh" "$build/app/speechface" "${1:-$build/sim-loop}" ;;
  *)
    echo "usage: ./run.sh [run|test|bench|build|loop] [args...]" >&2; exit 2 ;;
esac
