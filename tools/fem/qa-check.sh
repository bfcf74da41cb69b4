#!/bin/bash
# Run OpenRadioss's /MONVOL/AIRBAG1 QA test (qa-tests/miniqa/LOIS/LEAK_MAT/run2_LAW19_quads)
# with the binaries of build-openradioss.sh and compare with the reference listing:
# NORMAL TERMINATION and the reference's number of cycles (3817).
#   tools/fem/qa-check.sh BUILD_DIR WORK_DIR
set -euo pipefail
[ $# -eq 2 ] || { sed -n '2,5p' "$0" >&2; exit 2; }
build=$(cd "$1" && pwd); work=$2
tree=$build/OpenRadioss; ex=$tree/exec
qa=$tree/qa-tests/miniqa/LOIS/LEAK_MAT/run2_LAW19_quads
mkdir -p "$work"; cp "$qa"/data/* "$work"/; cd "$work"
export RAD_CFG_PATH=$tree/hm_cfg_files LD_LIBRARY_PATH=$ex${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
export OMP_STACKSIZE=400m OMP_NUM_THREADS=2
ulimit -s unlimited 2>/dev/null || true
nice -n "${NICE:-19}" "$ex/starter_linux64_gf" -i RBPLI_0000.rad -np 1 > starter.log 2>&1 || true
grep -qE "NORMAL TERMINATION|TERMINATION WITH WARNING" RBPLI_0000.out || { echo "QA: starter did not terminate normally (see $work/RBPLI_0000.out, starter.log)"; tail -20 starter.log; exit 1; }
nice -n "${NICE:-19}" "$ex/engine_linux64_gf" -i RBPLI_0001.rad -nt 2 > engine.log 2>&1 || true
ref=$(sed -n 's/.*TOTAL NUMBER OF CYCLES *: *\([0-9]*\).*/\1/p' "$qa/reference/RBPLI_0001.out")
got=$(sed -n 's/.*TOTAL NUMBER OF CYCLES *: *\([0-9]*\).*/\1/p' RBPLI_0001.out)
term=$(grep -c "NORMAL TERMINATION" RBPLI_0001.out || true)
echo "QA run2_LAW19_quads: normal termination: $([ "$term" -gt 0 ] && echo yes || echo NO), cycles $got (reference $ref)"
# last energy line of both listings, for the record
for f in "$qa/reference/RBPLI_0001.out" RBPLI_0001.out; do
    awk '/^ *[0-9]+ +[0-9.E+-]+ +[0-9.E+-]+ +[A-Z]+/{l=$0} END{print "  last cycle line: " l}' "$f"
done
[ "$term" -gt 0 ] && [ "$got" = "$ref" ]
