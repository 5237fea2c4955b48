#!/bin/sh
# Runs every libFuzzer harness for a bounded time over its seed corpus.
#   tests/fuzz/run.sh [SECONDS_EACH] [BUILD_DIR]     (defaults: 45, build/fuzz)
# Build first:  cmake --preset fuzz && cmake --build --preset fuzz
# Seeds: tests/fuzz/seeds/, the repository's route and forecast data, and
# ../shared/data when present. Each harness keeps its growing corpus in
# BUILD_DIR/corpus/<name>; a crash, timeout or sanitizer report leaves its
# input in BUILD_DIR/findings/<name>/ and makes the script exit 1: copy the
# input to tests/data/fuzz/<name>/ (replayed by test_app_cli), then fix it.
set -u
seconds=${1:-45}
build=${2:-build/fuzz}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
data="$root/tests/data"
shared="$root/../shared/data"
[ -d "$shared" ] || shared=""
# GDAL and PROJ keep caches for the life of the process: not leaks.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"

# seed_files NAME: the seed files of harness NAME, one a line.
seed_files() {
  case $1 in
    voyage)   find "$here/seeds/voyage" -type f ;;
    rtz)      find "$data/routefiles" ${shared:+"$shared/rtz_andynibbs"} -name '*.rtz' ;;
    rtzp)     find "$data/routefiles" ${shared:+"$shared/rtz_andynibbs"} -name '*.rtzp' ;;
    gpx)      find "$data/routefiles" -name '*.gpx' ;;
    geojson)  find "$data/routefiles" "$data/sea-routes" -name '*.geojson' -size -200k ;;
    kml)      find "$data/routefiles" -name '*.kml' ;;
    csv)      find "$data/routefiles" "$data/sea-routes" -name '*.csv' -size -200k ;;
    forecast) find "$data/forecast" ${shared:+"$shared/grib_pygrib" "$shared/grib_earthkit" "$shared/grib_opendrift" "$shared/grib_gribberish" "$shared/netcdf_52north_wrt"} \
                   -type f -size -400k \( -name '*.grib*' -o -name '*.grb' -o -name '*.nc' \) ;;
  esac
  [ -d "$data/fuzz/$1" ] && find "$data/fuzz/$1" -type f
}

# The largest input each harness makes: route files and voyages stay small;
# forecast seeds are up to 400 KB, and a mutation need not be larger.
max_len() { case $1 in forecast) echo 409600 ;; *) echo 65536 ;; esac; }

failed=0
for name in voyage rtz rtzp gpx geojson kml csv forecast; do
  binary="$build/tests/fuzz/fuzz_$name"
  [ -x "$binary" ] || { echo "run.sh: $binary is not built (cmake --build --preset fuzz)" >&2; exit 2; }
  corpus="$build/corpus/$name"
  findings="$build/findings/$name"
  mkdir -p "$corpus" "$findings"
  seed_files "$name" | while read -r f; do cp "$f" "$corpus/seed-$(basename "$f")"; done
  log="$build/fuzz-$name.log"
  "$binary" "$corpus" -max_total_time="$seconds" -max_len="$(max_len "$name")" -timeout=20 -rss_limit_mb=2560 \
      -artifact_prefix="$findings/" -print_final_stats=1 >"$log" 2>&1
  status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1)
  echo "fuzz_$name: ${runs:-?} runs in ${seconds} s, $cov, $ft, corpus $(ls "$corpus" | wc -l) files, exit $status"
  if [ $status -ne 0 ]; then
    failed=1
    grep -m3 -E 'ERROR|SUMMARY|runtime error|deadly signal|Test unit written' "$log" | sed 's/^/  /'
  fi
done
exit $failed
