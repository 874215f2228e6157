#!/usr/bin/env bash
# foilcat set-up: Debian packages, the Python virtual environment, the build.
#
#   tools/setup.sh
#
# Idempotent and quick when everything is in place:
#   1. installs the Debian packages the build needs, only those missing
#      (dpkg-query first; `apt-get update` once, only when something is missing;
#      as root directly, otherwise through sudo);
#   2. creates .venv from requirements.txt when it is missing, broken, or when
#      requirements.txt, tools/analysis/pyproject.toml or the python3 on PATH
#      changed (stamp in .venv), and installs the analysis package
#      tools/analysis (foilcat_analysis, the command foilcat-analysis) into it
#      editable: the package's code is used from the tree as it is;
#   3. unpacks the Debian source packages of the libraries that the portable
#      FMU binaries link (platforms/sources.sh, into build/sources; quick when
#      present);
#   4. configures build/ with CMake (first run only) and builds it (-j2): the
#      FMU for linux64 and win64 (docs/platforms.md), the tools and tests.
#
# Environment: FC_JOBS (default 2) parallel build jobs; FC_BUILD_TYPE (default
# RelWithDebInfo) for the first configure; FC_SKIP_BUILD=1 stops after step 2;
# FC_VERBOSE=1 shows the build's output (otherwise in build/build.log).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="$ROOT/build"
VENV="$ROOT/.venv"
REQ="$ROOT/requirements.txt"
PKG="$ROOT/tools/analysis"
JOBS="${FC_JOBS:-2}"
STAMP="$VENV/.foilcat-requirements.stamp"

say() { printf 'setup: %s\n' "$*"; }
die() { printf 'setup: error: %s\n' "$*" >&2; exit 1; }

# Only one set-up at a time in this tree (main.sh and test.sh may both call it).
mkdir -p "$BUILD"
if command -v flock >/dev/null 2>&1; then
  exec 9>"$BUILD/.setup.lock"
  flock 9
fi

# ---- 1. Debian packages -----------------------------------------------------
PACKAGES=(
  build-essential   # gcc, make, libc headers
  cmake
  pkg-config        # finds libzip
  binutils          # nm, readelf (tests of the FMU's exports and NEEDED list)
  libsundials-dev   # CVODE, ARKODE static libraries
  libxml2-dev
  libzip-dev        # the C master unzips the .fmu
  zlib1g-dev        # (libzip's; its source package is built for the portable binaries)
  python3
  python3-venv
  dpkg-dev          # dpkg-source: unpacks the source packages (platforms/sources.sh)
  gcc-mingw-w64-x86-64  # the win64 binary, foilcat.exe for Windows
  wine64            # runs them in the tests
  util-linux        # unshare, mount: the clean-room test
  chromium-headless-shell  # draws the report page in its test (tests/python/test_report.py)
  locales           # de_DE's definition: the FMU under a decimal-comma locale (tests/python/test_locale.py)
)

as_root() {
  if [ "$(id -u)" -eq 0 ]; then
    "$@"
  elif command -v sudo >/dev/null 2>&1; then
    sudo "$@"
  else
    die "need root (or sudo) to run: $*"
  fi
}

apt_updated=0
apt_install() {
  command -v apt-get >/dev/null 2>&1 || die "missing packages ($*) and no apt-get on this machine"
  if [ "$apt_updated" -eq 0 ]; then
    say "apt-get update"
    as_root env DEBIAN_FRONTEND=noninteractive apt-get update -q
    apt_updated=1
  fi
  say "apt-get install $*"
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "$@"
}

missing=()
for p in "${PACKAGES[@]}"; do
  status="$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)"
  [ "$status" = "install ok installed" ] || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  apt_install "${missing[@]}"
else
  say "Debian packages present"
fi

# ---- 2. Python virtual environment ------------------------------------------
PY="$(command -v python3 || true)"
[ -n "$PY" ] || die "python3 not found on PATH"
# The stamp covers the requirements and the interpreter the venv was made from.
want_stamp="$( { sha256sum "$REQ" "$PKG/pyproject.toml" | cut -d' ' -f1; "$PY" -c 'import sys; print(sys.version)'; } | sha256sum | cut -d' ' -f1)"
have_stamp="$(cat "$STAMP" 2>/dev/null || true)"

if [ "$want_stamp" = "$have_stamp" ] && "$VENV/bin/python" -c '' >/dev/null 2>&1; then
  say ".venv up to date"
else
  say "creating .venv from requirements.txt"
  rm -rf "$VENV"
  if ! "$PY" -m venv "$VENV" >/dev/null 2>&1; then
    # Debian's python3 needs python3-venv (and python3.X-venv) for ensurepip.
    rm -rf "$VENV"
    pyver="$("$PY" -c 'import sys; print("%d.%d" % sys.version_info[:2])')"
    apt_install python3-venv "python${pyver}-venv" || apt_install python3-venv
    "$PY" -m venv "$VENV" || die "python3 -m venv failed"
  fi
  "$VENV/bin/python" -m pip install --disable-pip-version-check --no-input -q -r "$REQ" \
    || { rm -rf "$VENV"; die "pip install -r requirements.txt failed"; }
  # the analysis package, editable, with the setuptools of requirements.txt
  "$VENV/bin/python" -m pip install --disable-pip-version-check --no-input -q \
      --no-build-isolation --no-deps -e "$PKG" \
    || { rm -rf "$VENV"; die "pip install -e tools/analysis failed"; }
  echo "$want_stamp" > "$STAMP"
  say ".venv ready ($("$VENV/bin/python" --version))"
fi

[ "${FC_SKIP_BUILD:-0}" = 1 ] && exit 0

# ---- 3. source packages of the portable binaries' libraries -----------------
# (not for a build configured with -DFC_PORTABLE=OFF, which uses Debian's)
if ! grep -q '^FC_PORTABLE:BOOL=OFF$' "$BUILD/CMakeCache.txt" 2>/dev/null; then
  "$ROOT/platforms/sources.sh" "$BUILD/sources"
fi

# ---- 4. CMake configure and build -------------------------------------------
# Debian's cmake, not the one fmpy's pip dependency puts into .venv/bin.
CMAKE=/usr/bin/cmake
[ -x "$CMAKE" ] || CMAKE="$(command -v cmake)"
# Configure on the first run, and again when an earlier configure did not get
# as far as writing the build system (later runs re-configure by themselves).
if [ ! -f "$BUILD/CMakeCache.txt" ] || { [ ! -f "$BUILD/Makefile" ] && [ ! -f "$BUILD/build.ninja" ]; }; then
  say "configuring build/"
  "$CMAKE" -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE="${FC_BUILD_TYPE:-RelWithDebInfo}"
fi
# The build's output goes to build/build.log (FC_VERBOSE=1: to the terminal);
# its tail is shown when it fails.
if [ "${FC_VERBOSE:-0}" = 1 ]; then
  say "building build/ (-j$JOBS)"
  "$CMAKE" --build "$BUILD" -j "$JOBS"
else
  say "building build/ (-j$JOBS; log in build/build.log)"
  if ! "$CMAKE" --build "$BUILD" -j "$JOBS" > "$BUILD/build.log" 2>&1; then
    tail -n 60 "$BUILD/build.log" >&2
    die "build failed (full log: build/build.log)"
  fi
fi
say "build up to date"
