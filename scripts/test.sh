#!/usr/bin/env bash
# ./scripts/test.sh: install what is missing, build (build/), run every test (GoogleTest under
# ctest) and the 100,000-run sweep benchmark; about 10 minutes on a 2-core machine.
# ./scripts/test.sh --all (what CI runs): the same, then the suite built with AddressSanitizer,
# LeakSanitizer and UndefinedBehaviorSanitizer (gcc, build-asan/), then each fuzz target of
# tests/fuzz for FUZZ_SECONDS (default 40) under libFuzzer (clang, build-fuzz/), and a sample of 4
# mutations that the focused tests must catch; under 60 minutes.
# Any failing test, crash, leak or undefined behaviour fails the script. Each stage's time is
# printed.
set -euo pipefail
cd "$(dirname "$0")/.."
all=0
case "${1:-}" in
  "") ;;
  --all) all=1 ;;
  *) echo "usage: scripts/test.sh [--all]" >&2; exit 2 ;;
esac
stage() {  # NAME COMMAND...: runs the command, then prints how long it took
  local name=$1 start=$SECONDS
  shift
  "$@"
  echo "test.sh: $name: $((SECONDS - start)) s" >&2
}
./scripts/setup.sh
jobs=$(nproc)
stage build ./scripts/build.sh
stage tests ctest --test-dir build --output-on-failure -j "$jobs"
# the 100,000-run sweep through shards and a merge: its figures for the record; it fails on a
# failed process or a run missing from the merge, never on a time (docs/cluster.md)
stage "sweep benchmark" build/benchmarks/sweep_scale 100000
((all)) || exit 0

# --all: the stages below
# asserts on (no NDEBUG), line tables for the sanitizers' reports
checked=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1")
export UBSAN_OPTIONS=print_stacktrace=1 LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan.supp
cmake -S . -B build-asan "${checked[@]}" -DMMBENCH_SANITIZE=ON >/dev/null
stage "sanitized build" cmake --build build-asan -j "$jobs"
# label long: paper_tables' 90 full-length runs, whose code the sanitized ablation tests cover
stage "sanitized tests" ctest --test-dir build-asan --output-on-failure -j "$jobs" -LE long

cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ "${checked[@]}" -DMMBENCH_FUZZ=ON >/dev/null
stage "fuzz build" cmake --build build-fuzz -j "$jobs" --target fuzz_scenario fuzz_overrides \
  fuzz_sweep fuzz_findings fuzz_import_urdf fuzz_report_markdown fuzz_report_folder \
  fuzz_plugin_registration fuzz_urdf_seeds
stage fuzzing tests/fuzz/run_fuzz.sh build-fuzz "${FUZZ_SECONDS:-40}"

# 4 of scripts/mutation_check.sh's mutations, drawn from the commit, each caught by its focused
# tests or the stage fails (applied in place to build/, every file put back; docs/testing.md)
stage "mutation sample" ./scripts/mutation_check.sh --sample 4 build
