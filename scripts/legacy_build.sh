#!/usr/bin/env bash
# Builds the C++ core and its gtests against the old toolchain libraries of ROS Noetic robots:
# FCL 0.6.1 (what ros-noetic-fcl ships) and Eigen 3.3.9, taken from Debian bullseye and unpacked
# into a private prefix. Nothing is installed on the system: apt runs with its own sources list,
# package lists, cache and dpkg status file (all under build/legacy/apt), `apt-get download`
# fetches the .debs and `dpkg-deb -x` unpacks them into build/legacy/prefix.
#
#   bash scripts/legacy_build.sh               # download (once), configure, build, run the gtests
#   bash scripts/legacy_build.sh --offline     # reuse build/legacy/debs, never touch the network
#   bash scripts/legacy_build.sh --system-cxx  # the system's C++ compiler instead of GCC 10
#
# Prints the FCL and Eigen versions the core was compiled against (read from the headers the
# compiler actually used) and the gtest summary; exits 1 when anything fails, 3 when Debian's
# archive cannot be reached (no .debs yet).
# The compiler is bullseye's GCC 10 (g++-10 and its libstdc++ 10 headers, unpacked into
# build/legacy/gcc10 and run from there), or the system's with --system-cxx. urdfdom, gtest and
# Boost are the system's (built by GCC 12; only FCL, libccd, octomap, Eigen and GCC come from
# bullseye), and so is the libstdc++ runtime linked against; so this checks the core's own
# code with GCC 10's compiler and headers, not a whole Noetic toolchain.
# Needs scripts/setup.sh first (the eiquadprog wheel in .venv). Takes ~1-2 min (2 cores).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
L="$ROOT/build/legacy"
OFFLINE=0
SYSTEM_CXX=0
for arg in "$@"; do
  case "$arg" in
    --offline) OFFLINE=1 ;;
    --system-cxx) SYSTEM_CXX=1 ;;
    *) echo "legacy_build.sh: unknown option $arg" >&2; exit 2 ;;
  esac
done
# bullseye packages: FCL 0.6.1 and what its CMake config needs (libccd, octomap), Eigen 3.3.9.
PACKAGES=(libfcl-dev libfcl0.6 libccd-dev libccd2 liboctomap-dev liboctomap1.9 libeigen3-dev)
# bullseye's GCC 10 (runs from its unpacked folder: gcc finds cc1plus and its headers relative
# to itself; as/ld are the system's binutils).
GCC_PACKAGES=(g++-10 gcc-10 cpp-10 libstdc++-10-dev libgcc-10-dev gcc-10-base)
[ "$SYSTEM_CXX" = 1 ] && GCC_PACKAGES=()
EXPECT_FCL="0.6.1"
EXPECT_EIGEN="3.3.9"
START=$(date +%s)
say() { echo "legacy: $*"; }
fail() { echo "legacy: FAILED: $*" >&2; exit 1; }

# ------------------------------------------------------------------ private apt, download
mkdir -p "$L/apt/lists/partial" "$L/apt/cache/archives/partial" "$L/apt/etc/sources.list.d" \
  "$L/apt/etc/preferences.d" "$L/debs"
KEYRING=/usr/share/keyrings/debian-archive-bullseye-stable.gpg
[ -f "$KEYRING" ] || KEYRING=/usr/share/keyrings/debian-archive-keyring.gpg
echo "deb [signed-by=$KEYRING] http://deb.debian.org/debian bullseye main" \
  >"$L/apt/etc/sources.list"
[ -f "$L/apt/status" ] || : >"$L/apt/status"   # an empty dpkg status: nothing is "installed"
APT_OPTS=(
  -o "Dir::Etc::SourceList=$L/apt/etc/sources.list"
  -o "Dir::Etc::SourceParts=$L/apt/etc/sources.list.d"
  -o "Dir::Etc::PreferencesParts=$L/apt/etc/preferences.d"
  -o "Dir::State::Lists=$L/apt/lists"
  -o "Dir::Cache=$L/apt/cache"
  -o "Dir::State::Status=$L/apt/status"
  -o "Debug::NoLocking=1"
  -o "APT::Architecture=amd64" -o "APT::Architectures=amd64"
  -o "APT::Sandbox::User=root"
)
have_all_debs() {
  local pkg
  for pkg in "${PACKAGES[@]}" "${GCC_PACKAGES[@]}"; do
    compgen -G "$L/debs/${pkg}_*.deb" >/dev/null || return 1
  done
}
if ! have_all_debs; then
  [ "$OFFLINE" = 1 ] && fail "--offline but build/legacy/debs lacks some of: ${PACKAGES[*]}"
  say "apt-get update (bullseye, private lists in build/legacy/apt)"
  apt-get "${APT_OPTS[@]}" update >"$L/apt-update.log" 2>&1 \
    || { tail -n 20 "$L/apt-update.log" >&2; echo "legacy: Debian bullseye unreachable" >&2; exit 3; }
  say "apt-get download ${PACKAGES[*]} ${GCC_PACKAGES[*]}"
  ( cd "$L/debs" && apt-get "${APT_OPTS[@]}" download "${PACKAGES[@]}" "${GCC_PACKAGES[@]}" ) \
    >"$L/apt-download.log" 2>&1 \
    || { tail -n 20 "$L/apt-download.log" >&2; echo "legacy: Debian bullseye unreachable" >&2; exit 3; }
fi

# ------------------------------------------------------------------ unpack into the prefix
P="$L/prefix"
rm -rf "$P"; mkdir -p "$P"
for pkg in "${PACKAGES[@]}"; do
  for deb in "$L/debs/${pkg}"_*.deb; do dpkg-deb -x "$deb" "$P"; done
done
CXX_ARGS=()
B="$L/build-system-cxx"
if [ "${#GCC_PACKAGES[@]}" -gt 0 ]; then
  GCC_P="$L/gcc10"
  rm -rf "$GCC_P"; mkdir -p "$GCC_P"
  for pkg in "${GCC_PACKAGES[@]}"; do
    for deb in "$L/debs/${pkg}"_*.deb; do dpkg-deb -x "$deb" "$GCC_P"; done
  done
  # libstdc++-10-dev's libstdc++.so points at ../../../x86_64-linux-gnu/libstdc++.so.6 (the
  # runtime, not unpacked): link against the system's runtime, which the system libraries
  # (urdfdom, gtest: GCC 12) need anyway; it is backward compatible with GCC 10's headers.
  mkdir -p "$GCC_P/usr/lib/x86_64-linux-gnu"
  ln -sf /usr/lib/x86_64-linux-gnu/libstdc++.so.6 "$GCC_P/usr/lib/x86_64-linux-gnu/libstdc++.so.6"
  CXX="$GCC_P/usr/bin/x86_64-linux-gnu-g++-10"
  "$CXX" --version >/dev/null 2>&1 || fail "bullseye's g++-10 does not run from $GCC_P"
  CXX_ARGS=(-DCMAKE_CXX_COMPILER="$CXX")
  B="$L/build"
else
  CXX=c++
fi
LIBDIR="$P/usr/lib/x86_64-linux-gnu"
# FCL's exported target names /usr/include and /usr/lib/.../libccd.so by absolute path (where
# the package installs them): point them at the prefix, or the system's FCL 0.7 headers and
# libccd would be picked up instead.
sed -i -e 's|"/usr/include|"${_IMPORT_PREFIX}/include|g' \
  -e 's|/usr/lib/x86_64-linux-gnu/libccd.so|${_IMPORT_PREFIX}/lib/x86_64-linux-gnu/libccd.so|' \
  "$LIBDIR/cmake/fcl/fcl-targets.cmake"
grep -q '"/usr/include' "$LIBDIR/cmake/fcl/fcl-targets.cmake" \
  && fail "fcl-targets.cmake still names /usr/include"
say "unpacked $(( ${#PACKAGES[@]} + ${#GCC_PACKAGES[@]} )) bullseye packages into build/legacy/"

# ------------------------------------------------------------------ configure + build
# A build folder configured with another compiler is started afresh (CMake cannot switch).
if [ -f "$B/CMakeCache.txt" ] && [ "$SYSTEM_CXX" = 0 ] \
   && ! grep -q "^CMAKE_CXX_COMPILER:[A-Z]*=$CXX\$" "$B/CMakeCache.txt"; then
  rm -rf "$B"
fi
TIAGO_URDF=$(ls "$ROOT"/.venv/lib/python3*/site-packages/cmeel.prefix/share/example-robot-data/robots/tiago_description/robots/tiago_dual.urdf 2>/dev/null | head -1 || true)
say "configuring ${B#$ROOT/} (fcl_DIR, Eigen3_DIR, octomap_DIR from the prefix; $CXX)"
cmake -S "$ROOT" -B "$B" -DCMAKE_BUILD_TYPE=Release "${CXX_ARGS[@]}" \
  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
  -Dfcl_DIR="$LIBDIR/cmake/fcl" \
  -DEigen3_DIR="$P/usr/share/eigen3/cmake" \
  -Doctomap_DIR="$P/usr/share/octomap" \
  -DCMAKE_FIND_PACKAGE_PREFER_CONFIG=ON \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 \
  -DSAFE_TELEOP_TIAGO_URDF="$TIAGO_URDF" >"$L/cmake-configure.log" 2>&1 \
  || { tail -n 30 "$L/cmake-configure.log" >&2; fail "cmake configure"; }
# every gtest executable ctest lists: test_core, and test_bridge_parts (the node's ROS-free parts)
say "building the core and its gtests (test_core, test_bridge_parts)"
cmake --build "$B" --target test_core test_bridge_parts -j"$(nproc)" >"$L/cmake-build.log" 2>&1 \
  || { grep -E 'error|Error' "$L/cmake-build.log" | head -n 30 >&2; fail "cmake build"; }

# ------------------------------------------------------------------ what was compiled against
# The versions come from the headers the compiler resolves with collision.cpp's own flags.
FLAGS=$(python3 - "$B/compile_commands.json" <<'EOF'
import json, shlex, sys
for entry in json.load(open(sys.argv[1])):
    if entry["file"].endswith("src/collision.cpp"):
        args, keep = shlex.split(entry["command"])[1:], []
        for i, a in enumerate(args):
            if a.startswith(("-I", "-isystem", "-D", "-std")):
                keep += [a] + ([args[i + 1]] if a in ("-isystem", "-I") else [])
        print(" ".join(shlex.quote(a) for a in keep))
        break
EOF
)
[ -n "$FLAGS" ] || fail "collision.cpp not in compile_commands.json"
DEFINES=$(printf '#include <fcl/config.h>\n#include <Eigen/Core>\n' \
  | eval "\"$CXX\" $FLAGS -x c++ -E -dM -" )
FCL_V=$(echo "$DEFINES" | sed -n 's/^#define FCL_VERSION "\(.*\)"/\1/p')
EIGEN_V=$(echo "$DEFINES" | awk '/EIGEN_WORLD_VERSION/{w=$3} /EIGEN_MAJOR_VERSION/{a=$3} /EIGEN_MINOR_VERSION/{b=$3} END{print w"."a"."b}')
CXX_V=$("$CXX" -dumpfullversion 2>/dev/null || "$CXX" -dumpversion)
USED=$(python3 -c 'import json,sys; print([e["command"].split()[0] for e in json.load(open(sys.argv[1])) if e["file"].endswith("src/collision.cpp")][0])' "$B/compile_commands.json")
say "compiled against FCL $FCL_V, Eigen $EIGEN_V with $USED: $("$USED" --version | head -1) ($CXX_V)"
[ "$SYSTEM_CXX" = 1 ] || case "$CXX_V" in 10.*) ;; *) fail "expected GCC 10, got $CXX_V";; esac
[ "$FCL_V" = "$EXPECT_FCL" ] || fail "expected FCL $EXPECT_FCL headers, the compiler saw $FCL_V"
[ "$EIGEN_V" = "$EXPECT_EIGEN" ] || fail "expected Eigen $EXPECT_EIGEN headers, the compiler saw $EIGEN_V"
FCL_SO=$(ldd "$B/cpp_bridge/test_core" | awk '/libfcl/{print $3}')
say "test_core loads $FCL_SO"
case "$FCL_SO" in "$LIBDIR"/libfcl.so.0.6*) ;; *) fail "test_core does not load the prefix's libfcl.so.0.6";; esac

# ------------------------------------------------------------------ gtests
say "running the gtests (ctest)"
rc=0
LD_LIBRARY_PATH="$LIBDIR${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
  ctest --test-dir "$B" --output-on-failure >"$L/ctest.log" 2>&1 || rc=$?
grep -E 'tests passed|Failed|\*\*\*' "$L/ctest.log" || true
[ $rc -eq 0 ] || { tail -n 40 "$L/ctest.log" >&2; fail "gtests against FCL $FCL_V"; }
say "done in $(( $(date +%s) - START )) s: core + gtests pass against FCL $FCL_V, Eigen $EIGEN_V (GCC $CXX_V)"
