#!/usr/bin/env bash
# foilcat: build the libFuzzer targets (clang, -DFC_FUZZ=ON, in build-fuzz/)
# and fuzz one of them for a given time, starting from its committed corpus.
#
#   tools/fuzz.sh TARGET [SECONDS] [extra libFuzzer options]
#     TARGET: config | stl | fmi; SECONDS: wall time (default 600)
#
# Run one target at a time per tree (the build step is not safe to run
# concurrently on build-fuzz/); start a second one after the first is fuzzing.
# New inputs go to build-fuzz/corpus/TARGET (the committed corpus in
# tests/fuzz/corpus/TARGET is only read); crashes to build-fuzz/artifacts/.
# To fold new interesting inputs into the committed corpus, keeping it small:
#   build-fuzz/bin/fuzz_TARGET -merge=1 tests/fuzz/corpus/TARGET build-fuzz/corpus/TARGET
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TARGET="${1:?usage: tools/fuzz.sh config|stl|fmi [SECONDS] [libFuzzer options]}"
SECONDS_TOTAL="${2:-600}"
shift $(( $# >= 2 ? 2 : 1 ))
case "$TARGET" in config|stl|fmi) ;; *) echo "fuzz: unknown target '$TARGET' (config, stl, fmi)" >&2; exit 2;; esac
CMAKE=/usr/bin/cmake
[ -x "$CMAKE" ] || CMAKE="$(command -v cmake)"
CC="${CC:-$(command -v clang || command -v clang-14)}"
BUILD="$ROOT/build-fuzz"
LOG="$BUILD/build-$TARGET.log"
mkdir -p "$BUILD"
"$CMAKE" -S "$ROOT" -B "$BUILD" -DFC_FUZZ=ON -DCMAKE_C_COMPILER="$CC" -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$LOG" 2>&1 ||
  { tail -n 30 "$LOG" >&2; exit 1; }
"$CMAKE" --build "$BUILD" -j2 --target "fuzz_$TARGET" >> "$LOG" 2>&1 || { tail -n 30 "$LOG" >&2; exit 1; }
mkdir -p "$BUILD/corpus/$TARGET" "$BUILD/artifacts"
case "$TARGET" in
  config) LIMITS=(-max_len=16384 -dict="$ROOT/tests/fuzz/config.dict") ;;
  stl) LIMITS=(-max_len=4096 -dict="$ROOT/tests/fuzz/stl.dict") ;;
  fmi) LIMITS=(-max_len=768 -len_control=0) ;;
esac
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
exec "$BUILD/bin/fuzz_$TARGET" "${LIMITS[@]}" -max_total_time="$SECONDS_TOTAL" -timeout=20 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$BUILD/artifacts/$TARGET-" "$@" \
  "$BUILD/corpus/$TARGET" "$ROOT/tests/fuzz/corpus/$TARGET"
