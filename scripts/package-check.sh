#!/usr/bin/env bash
# landsite as a user gets it: `cmake --install` into a scratch prefix, and the Debian package of
# `cpack -G DEB` unpacked into a scratch root, each run from a folder outside the source tree with
# no LANDSITE_SHADER_DIR, and once with the source tree (and build/ in it) out of sight. Reuses
# build/ (configured here if it is not yet); CI runs it after scripts/test.sh. Each check prints
# one "package-check: ok: ..." line (or "skipped: ..." saying why); the first failure stops it with
# "package-check: FAIL: ...".
set -euo pipefail
cd "$(dirname "$0")/.."
src=$(pwd -P)
jobs=${LANDSITE_JOBS:-$(nproc 2>/dev/null || echo 2)}

if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
# The install rules' targets only: installing and packaging take what the last build made.
cmake --build build -j"$jobs" --target landsite >/dev/null

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
unset LANDSITE_SHADER_DIR LANDSITE_MODULE_DIR

ok() { echo "package-check: ok: $*"; }
skip() { echo "package-check: skipped: $*"; }
fail() {
  echo "package-check: FAIL: $*" >&2
  exit 1
}

# synth and render with the landsite at $1, from a fresh folder outside the source tree; $2 names
# the run. The PNG must pass 1 KB: a flat picture of that size compresses to less.
check_render() {
  local landsite=$1 name=$2 run="$tmp/run-$2" log="$tmp/run-$2.log"
  mkdir "$run"
  if ! (cd "$run" && "$landsite" synth --size 160x120 -o "$run/s.ppm" && "$landsite" render "$run/s.ppm" -o "$run/x.png") \
      >"$log" 2>&1; then
    cat "$log" >&2
    fail "$name: $landsite synth + render failed"
  fi
  local size
  size=$(stat -c %s "$run/x.png")
  [ "$size" -gt 1024 ] || fail "$name: $run/x.png is only $size bytes"
  ok "$name: $landsite render wrote a ${size}-byte PNG from $run"
}

# The landsite at $1 loads its V4L2 module: a file that is no camera is then the camera's error,
# not the loader's.
check_module() {
  local landsite=$1 name=$2 not_a_camera="$tmp/not-a-camera-$2" out
  : >"$not_a_camera"
  out=$(cd "$tmp" && "$landsite" capture --source "v4l2:$not_a_camera" --frames 1 -o "$tmp/capture-$2" 2>&1 || true)
  case "$out" in
    *"cannot be opened as a V4L2 camera"*) ok "$name: the V4L2 module loads" ;;
    *) fail "$name: the V4L2 module does not load: $out" ;;
  esac
  # And its Open3D module: a PCD written and read back (reading is Open3D's).
  if out=$(cd "$tmp" && "$landsite" synth --size 80x60 -o "$tmp/cloud-$2.ppm" >/dev/null &&
           "$landsite" convert "$tmp/cloud-$2.ppm" "$tmp/cloud-$2.pcd" >/dev/null &&
           "$landsite" convert "$tmp/cloud-$2.pcd" "$tmp/back-$2.ppm" 2>&1) &&
     cmp -s "$tmp/cloud-$2.ppm" "$tmp/back-$2.ppm"; then
    ok "$name: the Open3D module loads (a PCD round trip is exact)"
  else
    fail "$name: the Open3D module does not load or the round trip differs: $out"
  fi
}

# What the loader sees: no RPATH or RUNPATH (the system's folders serve every library).
check_no_rpath() {
  local file=$1
  if readelf -d "$file" | grep -qE '\((RPATH|RUNPATH)\)'; then
    fail "$file has an RPATH: $(readelf -d "$file" | grep -E 'RPATH|RUNPATH')"
  fi
  ok "no RPATH or RUNPATH in $file"
}

# --- cmake --install
prefix="$tmp/prefix"
cmake --install build --prefix "$prefix" >/dev/null
for f in bin/landsite lib/landsite/liblandsite_v4l2.so lib/landsite/liblandsite_open3d.so share/doc/landsite/README.md; do
  [ -f "$prefix/$f" ] || fail "cmake --install gave no $f"
done
ok "cmake --install: $(cd "$prefix" && find . -type f ! -path './share/doc/landsite/docs/*' | sort | tr '\n' ' ')"
check_no_rpath "$prefix/bin/landsite"
check_no_rpath "$prefix/lib/landsite/liblandsite_v4l2.so"
check_no_rpath "$prefix/lib/landsite/liblandsite_open3d.so"
shader_paths=$(strings "$prefix/bin/landsite" | grep -cF "$src/shaders" || true)
[ "$shader_paths" -eq 0 ] || fail "bin/landsite names $src/shaders $shader_paths times"
ok "bin/landsite names no shader folder of the source tree ($src/shaders: 0 times)"
check_render "$prefix/bin/landsite" prefix
check_module "$prefix/bin/landsite" prefix

# The prefix moved elsewhere keeps working: nothing in it points at where it was installed.
cp -a "$prefix" "$tmp/moved"
check_render "$tmp/moved/bin/landsite" moved-prefix
check_module "$tmp/moved/bin/landsite" moved-prefix

# The source tree gone: an empty folder mounted over it in a private mount namespace (the tree
# itself is untouched, and no other process sees the mount).
mkdir "$tmp/probe"
namespace=""
for try in "unshare --mount" "unshare --mount --map-root-user"; do
  if $try mount -t tmpfs none "$tmp/probe" 2>/dev/null; then
    namespace=$try
    break
  fi
done
if [ -n "$namespace" ]; then
  if ! $namespace bash -c "mount -t tmpfs none '$src' && [ -z \"\$(ls -A '$src')\" ] && \
      cd '$tmp' && '$prefix/bin/landsite' render '$tmp/run-prefix/s.ppm' -o '$tmp/source-gone.png'" \
      >"$tmp/source-gone.log" 2>&1; then
    cat "$tmp/source-gone.log" >&2
    fail "source tree hidden: landsite render failed"
  fi
  ok "source tree hidden: landsite render wrote a $(stat -c %s "$tmp/source-gone.png")-byte PNG with $src empty"
else
  skip "source tree hidden: unshare cannot make a mount namespace here; the moved prefix stands in"
fi

# --- cpack -G DEB
(cd build && cpack -G DEB -B "$tmp/deb" >"$tmp/cpack.log" 2>&1) || { cat "$tmp/cpack.log" >&2; fail "cpack -G DEB failed"; }
deb=$(ls "$tmp"/deb/landsite_*.deb)
ok "cpack -G DEB: $(basename "$deb")"
depends=$(dpkg-deb -I "$deb" | sed -n 's/^ Depends: //p')
[ -n "$depends" ] || fail "dpkg-deb -I $(basename "$deb") shows no Depends line"
ok "dpkg-deb -I: Depends: $depends"
# Every package named (alternatives and versions aside) is one Debian knows.
unknown=""
for p in $(echo "$depends" | tr ',|' '\n\n' | sed 's/(.*)//; s/ //g'); do
  dpkg-query -W "$p" >/dev/null 2>&1 || apt-cache show "$p" >/dev/null 2>&1 || unknown="$unknown $p"
done
[ -z "$unknown" ] || fail "Depends names packages Debian does not know:$unknown"
ok "every package in Depends is a Debian package"
root="$tmp/root"
dpkg-deb -x "$deb" "$root"
[ -f "$root/usr/lib/landsite/liblandsite_v4l2.so" ] || fail "the package has no usr/lib/landsite/liblandsite_v4l2.so"
[ -f "$root/usr/lib/landsite/liblandsite_open3d.so" ] || fail "the package has no usr/lib/landsite/liblandsite_open3d.so"
check_no_rpath "$root/usr/bin/landsite"
check_render "$root/usr/bin/landsite" deb
check_module "$root/usr/bin/landsite" deb
echo "package-check: all checks passed"
