#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang, AddressSanitizer and UndefinedBehaviorSanitizer
# (the whole project instrumented alike) into build-fuzz/, and runs each for SECONDS, printing how many
# inputs each executed. New inputs the fuzzers find go to build-fuzz/corpus/<target>/ (the seed corpora in
# tests/fuzz/corpus/ are only read); a crashing input goes to build-fuzz/crashes/<target>/ and the script
# fails: copy it to tests/fuzz/crashes/<target>/ and add it to tests/reliability/fuzz_regression_test.cpp.
# Usage: tools/fuzz.sh [SECONDS] [TARGET...]   (default 60 s each; targets: scenario override memory map_image trajectory)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

seconds=${1:-60}
shift || true
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(scenario override memory map_image trajectory)
[[ "$seconds" =~ ^[0-9]+$ && "$seconds" -ge 1 ]] || { echo "usage: tools/fuzz.sh [SECONDS] [TARGET...]" >&2; exit 2; }

# install-deps.sh adds clang and its sanitizer and libFuzzer runtime when asked.
export GROUNDHOG_WITH_CLANG=1
build="${GROUNDHOG_FUZZ_BUILD_DIR:-$GROUNDHOG_ROOT/build-fuzz}"
mkdir -p "$build"
"$GROUNDHOG_ROOT/tools/install-deps.sh"
# RelWithDebInfo without NDEBUG: a failed assertion is a bug the fuzzers should report.
CC=clang CXX=clang++ cmake -S "$GROUNDHOG_ROOT" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g" -DGROUNDHOG_SANITIZE=ON -DGROUNDHOG_BUILD_FUZZERS=ON \
  -DGROUNDHOG_BUILD_TESTS=OFF >"$build/configure.log" 2>&1 || { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" -j "$GROUNDHOG_JOBS" --target fuzzers

# An input that makes the code ask for more than this is a finding (a header that lies about its size);
# raise it to look past one that is known and not fixed yet.
malloc_limit=${GROUNDHOG_FUZZ_MALLOC_LIMIT_MB:-2048}
export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:print_stacktrace=1:detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
# OpenCV's decoders (GDAL among them) write the bytes to temporary files: keep them in the build folder, and
# keep OpenCV's own error chatter out of the logs.
export OPENCV_TEMP_PATH="$build/tmp"
export OPENCV_LOG_LEVEL=OFF
mkdir -p "$OPENCV_TEMP_PATH"
failed=()
summary=()
for target in "${targets[@]}"; do
  program="$build/tests/fuzz/fuzz_$target"
  seeds="$GROUNDHOG_ROOT/tests/fuzz/corpus/$target"
  [[ -x "$program" && -d "$seeds" ]] || { echo "no fuzz target '$target'" >&2; exit 2; }
  corpus="$build/corpus/$target"
  crashes="$build/crashes/$target"
  mkdir -p "$corpus" "$crashes"
  options=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb="$malloc_limit" -max_len=65536
           -print_final_stats=1 -artifact_prefix="$crashes/")
  [[ -f "$GROUNDHOG_ROOT/tests/fuzz/$target.dict" ]] && options+=(-dict="$GROUNDHOG_ROOT/tests/fuzz/$target.dict")
  echo "fuzzing $target for $seconds s" >&2
  log="$build/fuzz_$target.log"
  # The first folder collects what is new; the seeds are read from the second.
  status=0
  started=$SECONDS
  (cd "$build" && "$program" "${options[@]}" "$corpus" "$seeds") >"$log" 2>&1 || status=$?
  elapsed=$(( SECONDS - started > 0 ? SECONDS - started : 1 ))
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  summary+=("$(printf '%-11s %12s executions in %s s (%s/s), corpus %s files%s' "$target" "${runs:-?}" "$elapsed" \
    "$(( ${runs:-0} / elapsed ))" "$(find "$corpus" -type f | wc -l)" "$([[ $status -ne 0 ]] && echo ', STOPPED by a finding')")")
  if [[ $status -ne 0 ]]; then
    failed+=("$target")
    echo "fuzz_$target failed (exit $status); its log: $log" >&2
    # What failed and where: the assertion or sanitizer line, and the first stack's frames.
    grep -E "==[0-9]+== ?ERROR|SUMMARY|Test unit written|runtime error|Assertion .* failed|^ +#[0-9]+ " "$log" |
      head -40 >&2 || true
  fi
done

printf '%s\n' "${summary[@]}"
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "fuzzing found problems in: ${failed[*]} (inputs in $build/crashes/)" >&2
  exit 1
fi
