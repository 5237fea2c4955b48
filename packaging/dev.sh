#!/usr/bin/env bash
# The README's quick start: set up a Debian 12 machine, build, then
#   packaging/dev.sh run    open the planner on the built-in Tokyo -> San Francisco
#                           case (the CLI plan of it when there is no display)
#   packaging/dev.sh test   build and pass the tests
#   packaging/dev.sh asan   the core and CLI tests once more under AddressSanitizer + UBSan
#                           (the GUI is left out: Qt under ASan takes most of a CI run)
#   packaging/dev.sh fuzz   build the libFuzzer harnesses (clang, preset fuzz) and run each for
#                           PASSAGE_FUZZ_SECONDS (default 60), as many at once as there are cores;
#                           a crash fails, its input kept where tests/fuzz/run.sh says
# Idempotent: installs only missing packages, rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

mode="${1:-run}"
case "$mode" in run|test|asan|fuzz) ;; *) echo "usage: $0 run|test|asan|fuzz" >&2; exit 2 ;; esac

packages=(cmake ninja-build g++ pkg-config
          qt6-base-dev qt6-charts-dev qt6-svg-dev libqt6opengl6-dev
          libgdal-dev gdal-bin libproj-dev libeigen3-dev nlohmann-json3-dev libxml2-dev zlib1g-dev
          libgtest-dev libbenchmark-dev libxml2-utils fonts-dejavu-core xvfb xauth dpkg-dev file
          pybind11-dev python3-dev python3-pytest python3-distributed python3-psutil)
if [ "$mode" = fuzz ]; then packages+=(clang-14 libclang-rt-14-dev); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "passage: installing ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then sudo=sudo; else sudo=; fi
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

jobs="$(nproc)"
# The Python module and its tests are built for Debian's interpreter, the one
# python3-pytest and python3-distributed are installed for (not another
# python3 that may come first on PATH).
python="-DPython3_EXECUTABLE=/usr/bin/python3"
configure() { # dir, extra args
  local dir="$1"; shift
  if [ ! -f "$dir/build.ninja" ]; then
    cmake -S . -B "$dir" -G Ninja "$@"
  fi
  cmake --build "$dir" -j"$jobs"
}

case "$mode" in
  run)
    configure build/release -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr $python
    if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -x build/release/app/passage ]; then
      exec build/release/app/passage
    fi
    echo "passage: no display; planning the paper case with the CLI"
    exec build/release/app/passage-cli plan
    ;;
  test)
    configure build/release -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr $python
    ctest --test-dir build/release --output-on-failure -j"$jobs" --timeout 600
    ;;
  asan)
    configure build/asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPASSAGE_SANITIZE=ON -DPASSAGE_BUILD_BENCH=OFF \
      -DPASSAGE_BUILD_GUI=OFF
    ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 \
      ctest --test-dir build/asan --output-on-failure -j"$jobs" --timeout 1200
    ;;
  fuzz)
    [ -f build/fuzz/build.ninja ] || cmake --preset fuzz
    cmake --build --preset fuzz -j"$jobs"
    PASSAGE_FUZZ_JOBS="$jobs" tests/fuzz/run.sh "${PASSAGE_FUZZ_SECONDS:-60}" build/fuzz
    ;;
esac
