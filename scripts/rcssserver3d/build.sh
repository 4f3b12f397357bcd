#!/usr/bin/env bash
# build.sh - build SimSpark (spark) and rcssserver3d from source into a prefix,
# headless: no Qt input/OpenGL plugins, no Carbon/Qt GUI, no Qt monitor.
#
# Usage:
#   scripts/rcssserver3d/build.sh [options] SRC_DIR PREFIX
#
#   SRC_DIR  a SimSpark source tree: a directory holding spark/ and
#            rcssserver3d/ (e.g. a checkout of the SimSpark repository, with
#            spark 0.3.x and rcssserver3d 0.7.x).
#   PREFIX   install prefix, e.g. /opt/simspark. The server ends up as
#            PREFIX/bin/rcssserver3d, its libraries in PREFIX/lib/simspark and
#            PREFIX/lib/rcssserver3d, its data in PREFIX/share/rcssserver3d.
#
# Options:
#   --jobs N         parallel make jobs (default: number of cores)
#   --build-dir DIR  where the source copy and the CMake build trees go; kept
#                    afterwards so a second run is incremental (default: a
#                    fresh temporary directory, removed after a successful build)
#   --no-deps        do not apt-get install the Debian 12 build dependencies
#   --no-ldconfig    do not register PREFIX's library dirs in
#                    /etc/ld.so.conf.d (then run the server with
#                    LD_LIBRARY_PATH=PREFIX/lib/simspark:PREFIX/lib/rcssserver3d,
#                    which scripts/rcssserver3d/launch does by itself)
#   -h, --help       show this help
#
# SRC_DIR is never modified: both projects are copied into the build dir and
# the copy is patched there (the Qt plugins inputqt/openglsysqt and the Carbon
# GUI parts are left out of CMake; spark is configured with BUILD_CARBON=OFF).
# Known good on Debian 12: gcc 12, Boost 1.74, Ruby 3.1, ODE 0.16.2.
# Takes roughly 10 min (spark) + 3 min (rcssserver3d) on 2 cores.
set -euo pipefail

usage() { sed -n '2,/^set -euo/{/^set -euo/d;s/^# \{0,1\}//;p}' "$0"; }

jobs=$(nproc 2>/dev/null || echo 2)
build_dir=""
want_deps=1
want_ldconfig=1
args=()
while (($#)); do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --jobs) jobs="${2:?--jobs needs a number}"; shift 2 ;;
    --jobs=*) jobs="${1#*=}"; shift ;;
    --build-dir) build_dir="${2:?--build-dir needs a directory}"; shift 2 ;;
    --build-dir=*) build_dir="${1#*=}"; shift ;;
    --no-deps) want_deps=0; shift ;;
    --no-ldconfig) want_ldconfig=0; shift ;;
    --) shift; args+=("$@"); break ;;
    -*) echo "build.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) args+=("$1"); shift ;;
  esac
done
if ((${#args[@]} != 2)); then
  echo "build.sh: need SRC_DIR and PREFIX (see --help)" >&2
  exit 2
fi
src_dir=$(cd "${args[0]}" && pwd)
prefix="${args[1]}"
mkdir -p "$prefix"
prefix=$(cd "$prefix" && pwd)
for p in spark rcssserver3d; do
  if [ ! -f "$src_dir/$p/CMakeLists.txt" ]; then
    echo "build.sh: $src_dir/$p/CMakeLists.txt not found: SRC_DIR must hold spark/ and rcssserver3d/" >&2
    exit 2
  fi
done

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
log() { echo "build.sh: $*" >&2; }

# ---- 1. Debian 12 build dependencies ----
if ((want_deps)); then
  packages=(
    build-essential cmake pkg-config
    ruby ruby-dev
    libboost-dev libboost-thread-dev libboost-regex-dev libboost-system-dev libboost-date-time-dev
    libode-dev libfreetype-dev libdevil-dev libsdl1.2-dev
    libgl-dev libglu1-mesa-dev zlib1g-dev
  )
  missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    log "installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    # Another apt/dpkg may hold the lock: wait for it (and retry update,
    # whose list lock is not covered by DPkg::Lock::Timeout).
    for try in 1 2 3 4 5 6 7 8 9 10; do
      $SUDO apt-get -o DPkg::Lock::Timeout=600 update -qq && break
      log "apt-get update failed (try $try), retrying in 15 s"; sleep 15
    done
    aptlog=$(mktemp "${TMPDIR:-/tmp}/simspark-apt.XXXXXX")
    $SUDO apt-get -o DPkg::Lock::Timeout=1200 install -y -qq --no-install-recommends "${missing[@]}" \
      > "$aptlog" 2>&1 || { tail -30 "$aptlog" >&2; log "apt-get install failed (log: $aptlog)"; exit 1; }
    rm -f "$aptlog"
  fi
fi

# ---- 2. private copy of the sources, patched ----
keep_build=1
if [ -z "$build_dir" ]; then
  build_dir=$(mktemp -d "${TMPDIR:-/tmp}/simspark-build.XXXXXX")
  keep_build=0
fi
mkdir -p "$build_dir"
build_dir=$(cd "$build_dir" && pwd)
copy="$build_dir/src"
mkdir -p "$copy"
for p in spark rcssserver3d; do
  log "copying $src_dir/$p -> $copy/$p"
  # cp -a keeps timestamps, so a kept build dir rebuilds only what changed.
  # Skip in-tree build dirs of the user's own builds.
  mkdir -p "$copy/$p"
  (cd "$src_dir/$p" && find . -mindepth 1 -maxdepth 1 ! -name build ! -name 'build-*' -print0 |
     xargs -0 -I{} cp -a {} "$copy/$p/")
done

# Comment out add_subdirectory(NAME) lines in FILE (idempotent).
drop_subdirs() {
  local file="$1"; shift
  local name
  for name in "$@"; do
    if grep -Eq "^[[:space:]]*add_subdirectory\([[:space:]]*${name}[[:space:]]*\)" "$file"; then
      sed -i -E "s/^([[:space:]]*)(add_subdirectory\([[:space:]]*${name}[[:space:]]*\))/\1# headless build: \2/" "$file"
      log "left out $name (${file#"$copy"/})"
    elif ! grep -Eq "# headless build: add_subdirectory\($name\)" "$file"; then
      log "note: no add_subdirectory($name) in ${file#"$copy"/} (other version?)"
    fi
  done
}
drop_subdirs "$copy/spark/plugin/CMakeLists.txt" inputqt openglsysqt
drop_subdirs "$copy/spark/CMakeLists.txt" carbon guiplugin guilayout
drop_subdirs "$copy/rcssserver3d/CMakeLists.txt" guiplugin sparkgui

# ---- 3. configure, build, install ----
export CMAKE_PREFIX_PATH="$prefix${CMAKE_PREFIX_PATH:+:$CMAKE_PREFIX_PATH}"
export SPARK_DIR="$prefix"   # FindSpark.cmake of rcssserver3d looks here first
for p in spark rcssserver3d; do
  bdir="$build_dir/build-$p"
  mkdir -p "$bdir"
  extra=()
  [ "$p" = spark ] && extra+=(-DBUILD_CARBON=OFF)
  log "configuring $p"
  start=$(date +%s)
  cmake -S "$copy/$p" -B "$bdir" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_INSTALL_PREFIX="$prefix" "${extra[@]}" > "$bdir/cmake.log" 2>&1 ||
    { tail -40 "$bdir/cmake.log" >&2; log "cmake failed for $p (full log: $bdir/cmake.log)"; exit 1; }
  log "building $p with $jobs jobs (log: $bdir/make.log)"
  make -C "$bdir" -j"$jobs" > "$bdir/make.log" 2>&1 ||
    { grep -n -m20 -E "error|Error" "$bdir/make.log" >&2 || true; tail -20 "$bdir/make.log" >&2
      log "make failed for $p (full log: $bdir/make.log)"; exit 1; }
  log "installing $p into $prefix"
  if [ -w "$prefix" ]; then make -C "$bdir" install > "$bdir/install.log" 2>&1
  else $SUDO make -C "$bdir" install > "$bdir/install.log" 2>&1; fi
  log "$p done in $(( $(date +%s) - start )) s"
done

# ---- 4. library path ----
libdirs=("$prefix/lib/simspark" "$prefix/lib/rcssserver3d")
if ((want_ldconfig)); then
  conf="/etc/ld.so.conf.d/simspark$(echo "$prefix" | tr -c 'A-Za-z0-9\n' '-').conf"
  printf '%s\n' "${libdirs[@]}" | $SUDO tee "$conf" > /dev/null
  $SUDO ldconfig
  log "registered ${libdirs[*]} in $conf"
fi

if ((keep_build)); then log "build trees kept in $build_dir"; else rm -rf "$build_dir"; fi

bin="$prefix/bin/rcssserver3d"
[ -x "$bin" ] || { log "$bin missing after install"; exit 1; }
if ! ldd "$bin" | grep -q "not found"; then
  log "OK: $bin"
else
  log "OK: $bin (run it with LD_LIBRARY_PATH=$(IFS=:; echo "${libdirs[*]}"))"
fi
