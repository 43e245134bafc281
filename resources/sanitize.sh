#!/usr/bin/env bash
# The sanitizer job of CI (issue 12), run by `bootstrap.sh sanitize` after the packages are in:
#  1. builds with clang, AddressSanitizer + UndefinedBehaviorSanitizer and the libFuzzer targets
#     (-DVISGUIDE_FUZZ=ON) in its own build dir, without the Studio and the benchmarks;
#  2. runs every test of that build there (the core's, the command line's, the server's and the
#     fuzz corpora) but the four that replay long simulated conveyor runs (their modules' own
#     tests run; the Studio's widget tests are left to the normal build: Qt's widgets are not
#     instrumented and they would double the build);
#  3. runs each fuzz target for VISGUIDE_FUZZ_SECONDS (default 15) from its seed corpus.
# Every finding is fatal: a sanitizer report aborts the process (no recovery), so the test or
# the fuzz run fails, and so does this script. The code is built at -O1, as AddressSanitizer's
# documentation advises (shorter builds than -O3, and the reports keep their inlined frames).
#   VISGUIDE_SANITIZE_BUILD_DIR  build dir (default build-sanitize)
#   VISGUIDE_FUZZ_SECONDS        seconds per fuzz target (0: no fuzzing)
#   VISGUIDE_FUZZ_SKIP           fuzz targets not fuzzed (default: none)
#   VISGUIDE_JOBS                parallel jobs (default: all cores)
#   VISGUIDE_SANITIZE_EXCLUDE    ctest regex of the tests left out (default: the four conveyor
#                                replays, 400 s of the 1,430 s the suite takes instrumented;
#                                '^$' for none)
#   VISGUIDE_SANITIZE_LABELS     ctest label regex of the tests run (default: all)
#   VISGUIDE_SANITIZE_CTEST_ARGS extra ctest arguments
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
build=${VISGUIDE_SANITIZE_BUILD_DIR:-build-sanitize}
seconds=${VISGUIDE_FUZZ_SECONDS:-15}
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
  -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" -DCMAKE_C_FLAGS_RELEASE="-O1 -DNDEBUG" \
  -DVISGUIDE_BUILD_UI=OFF -DVISGUIDE_BUILD_BENCHMARKS=OFF
cmake --build "$build" -j"$jobs"
built=$(date +%s)
echo "sanitize: build took $((built - start)) s"

# Left out: the conveyor replays (WorldErrorsTest, RunWorldErrorsTest, RunCellFileTest,
# RunServerCommandTest: hundreds of simulated frames each, through code CellRunTest, the cell
# modules' tests and ServeCommandTest already run instrumented).
exclude=${VISGUIDE_SANITIZE_EXCLUDE:-'^(WorldErrorsTest|RunWorldErrorsTest|RunCellFileTest|RunServerCommandTest)$'}
# shellcheck disable=SC2086 # the extra arguments are words
(cd "$build" && ctest --output-on-failure -j"$jobs" -L "${VISGUIDE_SANITIZE_LABELS:-.}" \
  -E "$exclude" ${VISGUIDE_SANITIZE_CTEST_ARGS:-})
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
