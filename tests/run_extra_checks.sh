#!/usr/bin/env bash
# The checks that need builds of their own, run by `./setup.sh test` after the normal suite:
#   1. the whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer (build-asan, the
#      compiler setup.sh builds with, CELRAY_SANITIZE=ON);
#   2. each libFuzzer target for a bounded time (build-fuzz, clang, CELRAY_BUILD_FUZZERS=ON),
#      from the seed corpus tests/fuzz/make_seeds.sh writes. A crash, a sanitizer report, a leak,
#      an input slower than 10 s or above 2 GiB fails the run, and the input is kept under
#      build-fuzz/run/artifacts.
# FUZZ_SECONDS (default 60) is the time per fuzz target; tests/fuzz/README.md has longer runs.
set -euo pipefail
cd "$(dirname "$0")/.."

jobs=$(nproc)
fuzz_seconds=${FUZZ_SECONDS:-60}
begin=$SECONDS
mark=$SECONDS
lap() { echo "extra-checks: $1 took $((SECONDS - mark)) s"; mark=$SECONDS; }

# --- 1. sanitizers --------------------------------------------------------------------------------
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCELRAY_SANITIZE=ON >/dev/null
cmake --build build-asan --parallel "$jobs"
lap "sanitizer build"
# Leak checking stays on (LeakSanitizer's default): the whole suite ran without a leak report,
# TBB's and Embree's worker threads included, so no suppression is needed. Any report fails the
# test that caused it.
# new_delete_type_mismatch is off for one defect outside celray: Debian's OpenImageIO 2.4 frees its
# TextureSystem in TextureSystem::destroy() with a sized delete of the wrong type (184 bytes
# allocated, 1 byte deleted: ASan's trace ends inside libOpenImageIO), which celray cannot avoid
# without leaking every render's texture cache. Every other ASan check stays on.
export ASAN_OPTIONS=detect_leaks=1:new_delete_type_mismatch=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# A failure here is reported at the end, after the fuzzers have run too.
failed=""
# A test that fails is run once more before it counts: under load, LeakSanitizer's own tracer can
# crash at exit ("Tracer caught signal 11 ... LeakSanitizer has encountered a fatal error") while
# Mesa's llvmpipe worker threads are being torn down, after the test itself passed. That is a fault
# of the tool, not a report; a real leak or ASan/UBSan report is deterministic and fails both runs.
# Mesa's shader-cache thread is one of those threads and is of no use here, so it is off.
export MESA_SHADER_CACHE_DISABLE=true
# Some tests meet that crash on every run under CTest, even alone, and never when their binary is
# run by hand (ObjFileCompare.TwoMtlMaterialsInOneObjShowBothColours did, then
# ObjFileCompare.FlatCubeFacesTakeTheirOwnBandsRasterised: each rasters and passes, then loses
# LeakSanitizer's tracer at exit with a read at a thread's TLS; LSan's use_tls=0 avoids it only by
# reporting thread-local storage as leaked); a test that runs `celray raster` meets it in the child
# (RasterCommand.WritesTheImageAndReportsTimesWithVerbose: the child's exit status is then 1). So a
# test that still fails after three runs alone, and whose every failed run lost the tracer, runs
# once more with leak checking off: ASan's and UBSan's checks stay on, that run must pass, and it is
# listed at the end. Any other failure fails the suite.
# Both runs are logged, so that every test that failed before it passed is listed at the end
# ("passed only on a rerun: ..."): such a test passes the checks but is a bug to fix, not noise.
logs=build-asan/ctest-logs
rm -rf "$logs"
mkdir -p "$logs"
tracer_lost=""
# The failed runs of test $1 in the alone log: "crash" when each lost the tracer.
only_tracer_crashes() {
  awk -v name="$1" '
    / Start +[0-9]+: / || /Test +#[0-9]+: / { cur = 0 }
    index($0, ": " name " ") && index($0, "***Failed") { cur = 1; runs++ }
    cur && index($0, "LeakSanitizer has encountered a fatal error") { lost[runs] = 1 }
    END { ok = runs > 0; for (i = 1; i <= runs; i++) if (!lost[i]) ok = 0; print ok ? "crash" : "other" }' "$logs/alone.log"
}
# CTest's list holds "number:name" lines, and a parameterised test's name has spaces and regex
# characters ("Suite/Test.Case/p  # GetParam() = ..."): each test is rerun by its number.
rerun_without_leak_checks() {
  local list=build-asan/Testing/Temporary/LastTestsFailed.log number name failed_tests
  [ -s "$list" ] || return 1
  failed_tests=$(cat "$list")  # read whole first: each rerun below rewrites the list
  while IFS=: read -r number name; do
    [ -n "$number" ] || continue
    [ "$(only_tracer_crashes "$name")" = crash ] || return 1
    ASAN_OPTIONS=detect_leaks=0:new_delete_type_mismatch=0 \
      ctest --test-dir build-asan -I "$number,$number" --no-tests=error --output-on-failure --timeout 900 -j 1 </dev/null 2>&1 |
      tee -a "$logs/no-leak-check.log" || return 1
    tracer_lost="$tracer_lost${tracer_lost:+, }$name"
  done <<<"$failed_tests"
}
ctest --test-dir build-asan --output-on-failure --timeout 900 -j "$jobs" --repeat until-pass:2 2>&1 |
  tee "$logs/parallel.log" ||
  ctest --test-dir build-asan --rerun-failed --output-on-failure --timeout 900 -j 1 --repeat until-pass:3 2>&1 |
  tee "$logs/alone.log" ||
  rerun_without_leak_checks ||
  failed="the sanitizer test suite"
[ -z "$tracer_lost" ] || echo "extra-checks: passed with leak checking off, LeakSanitizer's tracer having crashed at exit after every other run passed: $tracer_lost"
lap "sanitizer tests"
# The names of the tests with a failed attempt ("***Failed", "***Exception", "***Timeout") and a
# later passed one, in CTest's result lines "Test #12: Name ....   Passed", each once.
rerun_passes() {
  awk '
    match($0, /Test +#[0-9]+: [^ ]+/) {
      name = substr($0, RSTART, RLENGTH)
      sub(/^Test +#[0-9]+: /, "", name)
      if (index($0, "***")) failed[name] = 1
      else if ($0 ~ / Passed /) { if ((name in failed) && !(name in listed)) { listed[name] = 1; print name } }
    }' "$logs"/*.log | paste -sd, - | sed 's/,/, /g'
}

# --- 2. fuzzers -----------------------------------------------------------------------------------
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCELRAY_BUILD_FUZZERS=ON -DCELRAY_BUILD_TESTS=OFF >/dev/null
cmake --build build-fuzz --parallel "$jobs" --target fuzz_scene_file fuzz_mesh_loader fuzz_obj fuzz_gltf
lap "fuzzer build"

run=build-fuzz/run
rm -rf "$run"
mkdir -p "$run/artifacts" "$run/tmp"
tests/fuzz/make_seeds.sh "$run/corpus-scene_file" "$run/corpus-mesh_loader" "$run/corpus-obj" "$run/corpus-gltf"
unset ASAN_OPTIONS  # libFuzzer sets what it needs; leaks are reported by it
total_runs=0
for target in scene_file mesh_loader obj gltf; do
  log="$run/fuzz_$target.log"
  if ! TMPDIR="$run/tmp" "build-fuzz/tests/fuzz/fuzz_$target" -max_total_time="$fuzz_seconds" -timeout=10 \
        -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$run/artifacts/${target}-" \
        "$run/corpus-$target" >"$log" 2>&1; then
    tail -n 60 "$log"
    echo "extra-checks: fuzz_$target found a problem; the input is in $run/artifacts:" >&2
    ls -l "$run/artifacts" >&2
    failed="$failed${failed:+, }fuzz_$target"
    continue
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  total_runs=$((total_runs + ${runs:-0}))
  echo "extra-checks: fuzz_$target: ${runs:-?} executions in ${fuzz_seconds} s, no crash"
done
lap "fuzzing ($total_runs executions)"
reruns=$(rerun_passes)
if [ -n "$reruns" ]; then
  echo "extra-checks: passed only on a rerun: $reruns"
else
  echo "extra-checks: no test needed a rerun"
fi
if [ -n "$failed" ]; then
  echo "extra-checks: FAILED: $failed ($((SECONDS - begin)) s)" >&2
  exit 1
fi
echo "extra-checks: all passed in $((SECONDS - begin)) s"
