#!/bin/bash
# Resume the two ablation runs the stop of 2026-12-22 15:26 kills (code: a clone of main at e7b60b4 or later in $CODE).
export OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 ACRG_DATA_DIR=/work/demodata PYTHONPATH=${CODE:-/tmp/lane41}
[ -d "$PYTHONPATH" ] || git clone -q /work/main "$PYTHONPATH"
B=/tmp/demo/.venv/bin/acrg-bench
C="--preset mini --features demosarpn-b --data-dir /work/demodata --threads 1"
R=/work/demodata/mini/runs
run() {  # variant
  D=$R/acrg-$1-demosarpn-b-s0
  echo "$(date) resume $D" >> /work/logs/lanes.events
  $B train --method acrg --variant $1 --seed 0 $C --out $D --resume >> /work/logs/acrg-$1-s0-resume.log 2>&1
  echo "$(date) end $D rc $?" >> /work/logs/lanes.events
  $B eval --method acrg --checkpoint $D/best.pt --split test $C --out $D/eval-test >> /work/logs/acrg-$1-s0-resume.log 2>&1
  echo "$(date) eval $D rc $?" >> /work/logs/lanes.events
}
run ${1:-gt-depth}
