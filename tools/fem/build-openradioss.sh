#!/bin/bash
# Build OpenRadioss (starter with the open reader, SMP engine) offline, out of
# the source folders, with the local fixes of tools/fem/open-reader-fixes.patch.
#
#   tools/fem/build-openradioss.sh OPENRADIOSS_SRC EXTLIB_SRC BUILD_DIR [starter|engine|both]
#
# OPENRADIOSS_SRC  checkout of github.com/OpenRadioss/OpenRadioss (read only)
# EXTLIB_SRC       checkout of github.com/OpenRadioss/OpenRadioss_extlib (read only)
# BUILD_DIR        where the tree is copied, patched and built (made if absent)
#
# Environment: NT (make threads per build, default 2), NICE (default 19).
# The two builds are independent; "both" runs them at the same time.
# See tools/fem/README.md.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
[ $# -ge 3 ] || { sed -n '2,14p' "$0" >&2; exit 2; }
src=$(cd "$1" && pwd); ext=$(cd "$2" && pwd)
mkdir -p "$3"; build=$(cd "$3" && pwd)
what=${4:-both}
nt=${NT:-2}; nicev=${NICE:-19}
tree=$build/OpenRadioss
patchfile=$here/open-reader-fixes.patch

die() { echo "build-openradioss: $*" >&2; exit 1; }
case "$what" in starter|engine|both) ;; *) die "target must be starter, engine or both";; esac
[ -f "$src/EXTLIB_VERSION.json" ] || die "$src does not look like an OpenRadioss tree"
[ -d "$ext/extlib" ] || die "$ext has no extlib/ folder"
case "$build/" in "$src"/*) die "build folder must be outside the source tree";; esac
for t in gfortran gcc g++ cmake make python3 patch; do
    command -v $t >/dev/null || die "$t not found (apt-get install gfortran g++ cmake make python3 patch)"
done

ver() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["version"])' "$1"; }

# 1. copy of the source tree (once)
if [ ! -f "$tree/.cushion-copied" ]; then
    echo "== copying $src -> $tree"
    mkdir -p "$tree"
    (cd "$src" && tar --exclude=./.git -cf - .) | (cd "$tree" && tar -xf -)
    touch "$tree/.cushion-copied"
fi

# 2. third-party libraries from the extlib repository instead of the download
need=$(ver "$src/EXTLIB_VERSION.json"); have=$(ver "$ext/EXTLIB_VERSION.json")
[ "$need" = "$have" ] || die "extlib version $have but the tree needs $need"
if [ ! -f "$tree/extlib/EXTLIB_VERSION.json" ]; then
    echo "== extlib v$have from $ext"
    rm -rf "$tree/extlib"
    (cd "$ext" && tar -cf - extlib) | (cd "$tree" && tar -xf -)
    cp "$ext/EXTLIB_VERSION.json" "$tree/extlib/EXTLIB_VERSION.json"
fi
[ -f "$tree/extlib/license/hm_reader_license.txt" ] || die "extlib/license/hm_reader_license.txt missing: load_extlib.py would try to download"
lapdir=$tree/extlib/lapack-3.10.0/lib_linux64_gf
if [ ! -s "$lapdir/liblapack.a" ]; then
    # the mirrors lack this large blob: Debian's reference LAPACK (liblapack-dev)
    deb=$(ls /usr/lib/*-linux-gnu/liblapack.a /usr/lib/liblapack.a 2>/dev/null | head -1 || true)
    [ -n "$deb" ] || die "no liblapack.a in extlib and none on the system (apt-get install liblapack-dev)"
    echo "== liblapack.a missing in extlib: using $deb"
    mkdir -p "$lapdir"; cp "$deb" "$lapdir/liblapack.a"
fi

# 3. local fixes (idempotent)
if patch -d "$tree" -p1 -R --dry-run -s -f < "$patchfile" >/dev/null 2>&1; then
    echo "== fixes already applied"
else
    echo "== applying $patchfile"
    patch -d "$tree" -p1 -f < "$patchfile"
fi

# 4. builds (each in its own cbuild_* folder inside the copy, binaries in exec/)
ulimit -s unlimited 2>/dev/null || true
run_starter() { cd "$tree/starter" && nice -n "$nicev" ./build_script.sh -arch=linux64_gf -release -open_reader -nt="$nt"; }
run_engine()  { cd "$tree/engine"  && nice -n "$nicev" ./build_script.sh -arch=linux64_gf -release -nt="$nt"; }
rc=0
case "$what" in
  starter) run_starter > "$build/starter-build.log" 2>&1 || rc=$? ;;
  engine)  run_engine  > "$build/engine-build.log"  2>&1 || rc=$? ;;
  both)
    run_starter > "$build/starter-build.log" 2>&1 & ps=$!
    run_engine  > "$build/engine-build.log"  2>&1 & pe=$!
    wait $ps || rc=$?; wait $pe || rc=$? ;;
esac
echo "== logs: $build/starter-build.log $build/engine-build.log"

# 5. where the binaries are
starter=$(ls "$tree"/exec/starter_linux64_gf 2>/dev/null || true)
engine=$(ls "$tree"/exec/engine_linux64_gf 2>/dev/null || true)
reader=$(ls "$tree"/exec/libopen_reader_linux64.so 2>/dev/null || true)
echo "starter: ${starter:-NOT BUILT}"
echo "engine:  ${engine:-NOT BUILT}"
echo "reader:  ${reader:-NOT BUILT}"
echo "run with: RAD_CFG_PATH=$tree/hm_cfg_files LD_LIBRARY_PATH=$tree/exec OMP_STACKSIZE=400m (ulimit -s unlimited)"
[ $rc -eq 0 ] || die "build failed (rc=$rc), see the logs"
