#!/usr/bin/env bash
# foilcat: run every test (C unit tests, FMU tests through the C master, fmpy
# tests) after bringing the set-up and the build up to date; then every C test
# again in a build with AddressSanitizer and UndefinedBehaviorSanitizer (no
# recovery, leaks reported) in build-asan/. FC_NO_SANITIZERS=1 skips that stage.
#
#   tools/test.sh [extra ctest arguments, e.g. -R python]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/tools/setup.sh"
CMAKE=/usr/bin/cmake            # Debian's, not the ones in .venv/bin
CTEST=/usr/bin/ctest
[ -x "$CMAKE" ] || CMAKE="$(command -v cmake)"
[ -x "$CTEST" ] || CTEST="$(command -v ctest)"
status=0
"$CTEST" --test-dir "$ROOT/build" --output-on-failure -j2 "$@" || status=$?

if [ -z "${FC_NO_SANITIZERS:-}" ] && [ "$#" -eq 0 ]; then
  ASAN_BUILD="$ROOT/build-asan"
  echo "test: the C tests again under AddressSanitizer and UndefinedBehaviorSanitizer ($ASAN_BUILD)"
  if "$CMAKE" -S "$ROOT" -B "$ASAN_BUILD" -DFC_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug > "$ROOT/build-asan.log" 2>&1 &&
     "$CMAKE" --build "$ASAN_BUILD" -j2 >> "$ROOT/build-asan.log" 2>&1; then
    # the fmpy tests load the FMU into Python, which has no sanitizer runtime;
    # the reference results check the model's numbers (the first stage), the
    # master's code they run is the cli tests' here; the benchmark (label
    # bench) reruns those tests' scenarios with every solver
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      "$CTEST" --test-dir "$ASAN_BUILD" --output-on-failure -j2 -E '^(python|reference)\.' -LE '^bench$' ||
      status=$?
  else
    echo "test: the sanitizer build failed (log: build-asan.log)" >&2
    tail -n 30 "$ROOT/build-asan.log" >&2
    status=1
  fi
fi
if [ -z "${FC_NO_SANITIZERS:-}" ] && [ "$#" -eq 0 ]; then
  TSAN_BUILD="$ROOT/build-tsan"
  echo "test: two instances in parallel threads under ThreadSanitizer ($TSAN_BUILD)"
  if "$CMAKE" -S "$ROOT" -B "$TSAN_BUILD" -DFC_TSAN=ON -DCMAKE_BUILD_TYPE=Debug > "$ROOT/build-tsan.log" 2>&1 &&
     "$CMAKE" --build "$TSAN_BUILD" -j2 --target test_parallel fmu_package >> "$ROOT/build-tsan.log" 2>&1; then
    TSAN_OPTIONS="halt_on_error=1 suppressions=$ROOT/tests/fmu/tsan.supp" "$CTEST" --test-dir "$TSAN_BUILD" --output-on-failure -R '^fmu\.test_parallel$' ||
      status=$?
  else
    echo "test: the ThreadSanitizer build failed (log: build-tsan.log)" >&2
    tail -n 30 "$ROOT/build-tsan.log" >&2
    status=1
  fi
fi
exit "$status"
