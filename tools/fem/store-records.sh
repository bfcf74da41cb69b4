#!/bin/bash
# Put the records of finished FEM runs into the repository: re-extract each run
# (fem_extract.py, uniform grid DT, default 2e-4 s) into CASES_DIR/NAME.csv and write
# CASES_DIR/validation.yaml (make_validation.py) pairing each record with its scene.
#   BUILD=BUILD_DIR tools/fem/store-records.sh RUNS_DIR CASES_DIR CUSHION.yaml SCENE_DIR RUN_NAME...
# RUN_NAME is a folder of RUNS_DIR made by run-matrix.sh (SCENE-hMESH); its scene is
# SCENE_DIR/SCENE.yaml.  BUILD is the folder given to build-openradioss.sh (the OpenRadioss
# commit is read from it); DECK_OPTS the deck options the runs used (for the header).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
[ $# -ge 5 ] || { sed -n '2,9p' "$0" >&2; exit 2; }
runs=$1; out=$2; cushion=$3; scenes=$4; shift 4
dt=${DT:-2e-4}
commit=$(cat "${BUILD:?set BUILD to the folder given to build-openradioss.sh}/OpenRadioss/.source-commit")
mkdir -p "$out"
pairs=()
for n in "$@"; do
    r=$runs/$n
    [ -f "$r/CUSHIONT01.csv" ] || { echo "store-records: $r has no time history" >&2; exit 1; }
    scene=$scenes/${n%-h*}.yaml
    [ -f "$scene" ] || { echo "store-records: no scene $scene for $n" >&2; exit 1; }
    mesh=${n##*-h}
    cmd="tools/fem/cushion_deck.py $(realpath --relative-to="$(pwd)" "$scene") RUN --mesh $mesh ${DECK_OPTS:-} (run: $(cat "$r/runtime.txt" 2>/dev/null || echo '?'))"
    python3 "$here/fem_extract.py" "$r" "$out/$n.csv" --dt "$dt" --commit "$commit" --command "$cmd"
    pairs+=("$out/$n.csv:$scene")
done
python3 "$here/make_validation.py" "$out/validation.yaml" "$cushion" "${pairs[@]}"
