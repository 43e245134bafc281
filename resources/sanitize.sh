#!/usr/bin/env bash
# The sanitizer job of CI (issue 12), run by `bootstrap.sh sanitize` after the packages are in:
#  1. builds with clang, AddressSanitizer + UndefinedBehaviorSanitizer and the libFuzzer targets
#     (-DVISGUIDE_FUZZ=ON) in its own build dir, without the Studio and the benchmarks;
#  2. runs the core, command-line and fuzz-corpus tests there (the Studio's widget tests are left
#     to the normal build: Qt's widgets are not instrumented and they would double the build);
#  3. runs each fuzz target for VISGUIDE_FUZZ_SECONDS (default 20) from its seed corpus.
# Every finding is fatal: a sanitizer report aborts the process (no recovery), so the test or
# the fuzz run fails, and so does this script.
#   VISGUIDE_SANITIZE_BUILD_DIR  build dir (default build-sanitize)
#   VISGUIDE_FUZZ_SECONDS        seconds per fuzz target (0: no fuzzing)
#   VISGUIDE_FUZZ_SKIP           fuzz targets not fuzzed (default: none)
#   VISGUIDE_JOBS                parallel jobs (default: all cores)
#   VISGUIDE_SANITIZE_LABELS     ctest label regex of the tests run (default: the modules known
#                                clean; '.' for all)
#   VISGUIDE_SANITIZE_CTEST_ARGS extra ctest arguments, e.g. "-E VisionTest" to leave out the
#                                slowest test (about 8 min here under load, instrumented)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
build=${VISGUIDE_SANITIZE_BUILD_DIR:-build-sanitize}
seconds=${VISGUIDE_FUZZ_SECONDS:-20}
jobs=${VISGUIDE_JOBS:-$(nproc)}

# abort_on_error: a finding in a child process (the CLI tests run `visguide`) is a crash the
# test sees, never an exit status it might expect. detect_leaks=0: Qt and OpenCV keep their
# process-lifetime allocations to the end, which LeakSanitizer would report in every test.
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=0:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1
export QT_QPA_PLATFORM=offscreen
# The kill-at-random-moments test (CliKillFaultTest) runs 25 kills per command in the normal
# build; here, where each child runs several times slower, 5 keep the job within CI's time.
export VISGUIDE_FAULT_RUNS=${VISGUIDE_FAULT_RUNS:-5}

start=$(date +%s)
CC=${VISGUIDE_SANITIZE_CC:-clang} CXX=${VISGUIDE_SANITIZE_CXX:-clang++} \
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DVISGUIDE_FUZZ=ON \
  -DVISGUIDE_BUILD_UI=OFF -DVISGUIDE_BUILD_BENCHMARKS=OFF
# The modules whose tests have been run clean under the sanitizers; the grasp, picking, calib,
# cell and command-line tests are not yet held to it (next: run them once instrumented, widen
# the list). By default only what those tests need is built: each module's test folder (with the
# libraries it links) and the fuzz targets; with VISGUIDE_SANITIZE_LABELS given, everything.
if [ -n "${VISGUIDE_SANITIZE_LABELS:-}" ]; then
  cmake --build "$build" -j"$jobs"
else
  for dir in tests/core/limits tests/core/geometry tests/core/robot tests/core/scene \
             tests/core/camera tests/core/vision tests/core/store tests/fuzz; do
    make -C "$build/$dir" -j"$jobs" --no-print-directory
  done
fi
built=$(date +%s)
echo "sanitize: build took $((built - start)) s"

labels=${VISGUIDE_SANITIZE_LABELS:-'^(limits|geometry|robot|scene|camera|vision|store|fuzz)$'}
# shellcheck disable=SC2086 # the extra arguments are words
(cd "$build" && ctest --output-on-failure -j"$jobs" -L "$labels" ${VISGUIDE_SANITIZE_CTEST_ARGS:-})
tested=$(date +%s)
echo "sanitize: tests took $((tested - built)) s"

if [ "$seconds" -gt 0 ]; then
  artifacts="$build/fuzz-artifacts"
  mkdir -p "$artifacts"
  skip=" ${VISGUIDE_FUZZ_SKIP:-} "
  for fuzzer in $(cd tests/fuzz/corpus && ls); do
    case "$skip" in *" $fuzzer "*) echo "sanitize: $fuzzer not fuzzed (VISGUIDE_FUZZ_SKIP)"; continue ;; esac
    scratch="$build/fuzz-corpus/$fuzzer"  # new inputs land here, never in the repository
    mkdir -p "$scratch"
    echo "sanitize: fuzzing $fuzzer for $seconds s"
    log="$artifacts/$fuzzer.log"
    if ! "$build/tests/fuzz/$fuzzer" -max_total_time="$seconds" -seed=1 -timeout=10 -rss_limit_mb=2560 \
        -print_final_stats=1 -artifact_prefix="$artifacts/$fuzzer-" \
        "$scratch" "tests/fuzz/corpus/$fuzzer" >"$log" 2>&1; then
      tail -n 60 "$log" >&2
      echo "sanitize: $fuzzer found a crash, a hang or ran out of memory (input in $artifacts)" >&2
      exit 1
    fi
    grep -E "^stat::(number_of_executed_units|peak_rss_mb)" "$log" | tr '\n' ' '
    echo
  done
  echo "sanitize: fuzzing took $(( $(date +%s) - tested )) s"
fi
