#!/bin/bash
# One FEM run of a Cushion scene: deck, starter, engine, time history, record.
#   tools/fem/run-case.sh BUILD_DIR SCENE.yaml RUN_DIR OUT.csv [cushion_deck.py options...]
# BUILD_DIR as given to build-openradioss.sh (binaries in BUILD_DIR/OpenRadioss/exec,
# th_to_csv in BUILD_DIR/tools).  Runs niced (NICE, default 19) with NT engine threads
# (default 2).  Logs in RUN_DIR; OUT.csv is the drop-test record (fem_extract.py).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
[ $# -ge 4 ] || { sed -n '2,7p' "$0" >&2; exit 2; }
build=$(cd "$1" && pwd); scene=$2; run=$3; out=$4; shift 4
nt=${NT:-2}; nicev=${NICE:-19}
ex=$build/OpenRadioss/exec
for b in starter_linux64_gf engine_linux64_gf; do
    [ -x "$ex/$b" ] || { echo "run-case: $ex/$b not built" >&2; exit 1; }
done
th2csv=$build/tools/th_to_csv
[ -x "$th2csv" ] || { echo "run-case: $th2csv not built (see tools/fem/README.md)" >&2; exit 1; }
mkdir -p "$run"
cmd="tools/fem/cushion_deck.py $scene RUN $*"
python3 "$here/cushion_deck.py" "$scene" "$run" "$@"
export RAD_CFG_PATH=$build/OpenRadioss/hm_cfg_files
export LD_LIBRARY_PATH=$ex${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
export OMP_STACKSIZE=400m OMP_NUM_THREADS=$nt
ulimit -s unlimited 2>/dev/null || true
cd "$run"
t0=$(date +%s)
nice -n "$nicev" "$ex/starter_linux64_gf" -i CUSHION_0000.rad -np 1 > starter.log 2>&1 || { echo "run-case: starter failed, see $run/starter.log and CUSHION_0000.out" >&2; exit 1; }
grep -qE "NORMAL TERMINATION|TERMINATION WITH WARNING" CUSHION_0000.out || { echo "run-case: starter did not terminate normally, see $run/CUSHION_0000.out" >&2; exit 1; }
t1=$(date +%s)
nice -n "$nicev" "$ex/engine_linux64_gf" -i CUSHION_0001.rad -nt "$nt" > engine.log 2>&1 || { echo "run-case: engine failed, see $run/engine.log" >&2; exit 1; }
t2=$(date +%s)
echo "starter $((t1-t0)) s, engine $((t2-t1)) s wall (niced, shared machine)" | tee runtime.txt
"$th2csv" CUSHIONT01 > th_to_csv.log 2>&1
commit=$(cat "$build/OpenRadioss/.source-commit" 2>/dev/null || echo unknown)
cd - >/dev/null
python3 "$here/fem_extract.py" "$run" "$out" --commit "$commit" --command "$cmd (run: $(cat "$run/runtime.txt"))"
