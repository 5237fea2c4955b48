#!/bin/sh
# Runs every libFuzzer harness for a bounded time over its seed corpus.
#   tests/fuzz/run.sh [SECONDS_EACH] [BUILD_DIR]     (defaults: 45, build/fuzz)
#   PASSAGE_FUZZ_SEED=N   libFuzzer's -seed (default 1: a CI run mutates the same way each time,
#                         so it fails on what a change broke; 0 for a random seed)
#   PASSAGE_FUZZ_JOBS=N   harnesses run at once (default 1; packaging/dev.sh fuzz
#                         gives the number of cores), in batches of N
# Build first:  cmake --preset fuzz && cmake --build --preset fuzz
# Seeds: tests/fuzz/seeds/, the repository's route and forecast data, and
# ../shared/data when present. Each harness keeps its growing corpus in
# BUILD_DIR/corpus/<name>; a crash, timeout or sanitizer report leaves its
# input in BUILD_DIR/findings/<name>/ (the summary prints the path, and the
# input itself in base64 when under 64 KB, so a CI log is enough to get it
# back) and makes the script exit 1: copy the input to
# tests/data/fuzz/<name>/ (replayed by test_app_cli), then fix it.
set -u
seconds=${1:-45}
build=${2:-build/fuzz}
jobs=${PASSAGE_FUZZ_JOBS:-1}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
data="$root/tests/data"
shared="$root/../shared/data"
[ -d "$shared" ] || shared=""
# GDAL and PROJ keep caches for the life of the process: not leaks.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
harnesses="voyage rtz rtzp gpx geojson kml csv forecast"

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
# Seconds one input may take before it counts as a hang: a NetCDF input is
# read twice (in passage-forecast-probe, then in the harness), ~7 s under
# ASan on a busy machine, so forecast gets more room than the route parsers.
unit_timeout() { case $1 in forecast) echo 60 ;; *) echo 20 ;; esac; }

# run_one NAME: fuzzes harness NAME; its summary goes to BUILD_DIR/fuzz-NAME.summary,
# its exit status (0: nothing found) to BUILD_DIR/fuzz-NAME.status.
run_one() {
  name=$1
  binary="$build/tests/fuzz/fuzz_$name"
  corpus="$build/corpus/$name"
  findings="$build/findings/$name"
  log="$build/fuzz-$name.log"
  summary="$build/fuzz-$name.summary"
  mkdir -p "$corpus" "$findings"
  seed_files "$name" | while read -r f; do cp "$f" "$corpus/seed-$(basename "$f")"; done
  "$binary" "$corpus" -seed="${PASSAGE_FUZZ_SEED:-1}" -max_total_time="$seconds" -max_len="$(max_len "$name")" -timeout="$(unit_timeout "$name")" -rss_limit_mb=2560 \
      -artifact_prefix="$findings/" -print_final_stats=1 >"$log" 2>&1
  status=$?
  # A crash after the run's end prints the final stats a second time.
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1)
  echo "fuzz_$name: ${runs:-?} runs in $seconds s (${rate:-?}/s), $cov, $ft, corpus $(ls "$corpus" | wc -l) files, exit $status" >"$summary"
  if [ $status -ne 0 ]; then
    grep -m3 -E 'ERROR|SUMMARY|runtime error|deadly signal' "$log" | sed 's/^/  /' >>"$summary"
    echo "  log: $log" >>"$summary"
    sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$log" | sort -u | while read -r input; do
      echo "  crashing input kept at $input ($(wc -c <"$input") bytes)" >>"$summary"
      if [ "$(wc -c <"$input")" -lt 65536 ]; then
        echo "  its bytes (base64 -d > $(basename "$input")):" >>"$summary"
        base64 -w 100 "$input" | sed 's/^/    /' >>"$summary"
      fi
    done
  fi
  echo $status >"$build/fuzz-$name.status"
}

for name in $harnesses; do
  [ -x "$build/tests/fuzz/fuzz_$name" ] ||
    { echo "run.sh: $build/tests/fuzz/fuzz_$name is not built (cmake --build --preset fuzz)" >&2; exit 2; }
  rm -f "$build/fuzz-$name.status" "$build/fuzz-$name.summary"
done

# In batches of $jobs: every harness runs for the same time, so a batch ends
# together and the cores stay busy without a job queue.
running=0
for name in $harnesses; do
  run_one "$name" &
  running=$((running + 1))
  if [ $running -ge "$jobs" ]; then wait; running=0; fi
done
wait

failed=0
for name in $harnesses; do
  cat "$build/fuzz-$name.summary" 2>/dev/null || echo "fuzz_$name: no summary (the run was killed?)"
  [ "$(cat "$build/fuzz-$name.status" 2>/dev/null)" = 0 ] || failed=1
done
exit $failed
