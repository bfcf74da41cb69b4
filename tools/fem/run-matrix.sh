#!/bin/bash
# Run a list of scenes one at a time through run-case.sh, with one mesh size.
#   tools/fem/run-matrix.sh BUILD_DIR RUNS_DIR RECORDS_DIR MESH SCENE.yaml... [-- deck options]
# Each scene NAME.yaml runs in RUNS_DIR/NAME-hMESH and gives RECORDS_DIR/NAME-hMESH.csv.
# A failed case is reported and the next one runs.  Summary in RUNS_DIR/matrix-hMESH.log.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
[ $# -ge 5 ] || { sed -n '2,6p' "$0" >&2; exit 2; }
build=$1; runs=$2; recs=$3; mesh=$4; shift 4
scenes=(); while [ $# -gt 0 ] && [ "$1" != "--" ]; do scenes+=("$1"); shift; done
[ "${1:-}" = "--" ] && shift
mkdir -p "$runs" "$recs"
log=$runs/matrix-h$mesh.log
for sc in "${scenes[@]}"; do
    n=$(basename "$sc" .yaml)-h$mesh
    echo "$(date -u +%FT%TZ) start $n" >> "$log"
    if "$here/run-case.sh" "$build" "$sc" "$runs/$n" "$recs/$n.csv" --mesh "$mesh" "$@" > "$runs/$n.log" 2>&1; then
        echo "$(date -u +%FT%TZ) done  $n: $(tail -1 "$runs/$n.log")" >> "$log"
    else
        echo "$(date -u +%FT%TZ) FAIL  $n: $(tail -3 "$runs/$n.log" | tr '\n' ' ')" >> "$log"
    fi
done
