#!/bin/bash
# method $1 (org|vtnet|acrg), seed ${2:-0}, on store demosarpn-noisy (oracle-noisy boxes, the demo SARPN), default
# mini recipe, then test eval. Code: a clone of main in /tmp/lane52 (or $CODE).
export OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 ACRG_DATA_DIR=/work/demodata PYTHONPATH=${CODE:-/tmp/lane52}
[ -d "$PYTHONPATH" ] || git clone -q /work/main "$PYTHONPATH"
B=/tmp/demo/.venv/bin/acrg-bench
C="--preset mini --features demosarpn-noisy --data-dir /work/demodata --threads 1"
M=$1; S=${2:-0}; D=/work/demodata/mini/runs/$M-demosarpn-noisy-s$S
R=""; [ -f $D/last.pt ] && R="--resume"
echo "$(date) start $M noisy s$S $R (code $(git -C $PYTHONPATH rev-parse --short HEAD))" >> /work/logs/lanes.events
$B train --method $M $C --seed $S --out $D $R >> /work/logs/$M-noisy-s$S.log 2>&1
echo "$(date) end $M noisy s$S rc $?" >> /work/logs/lanes.events
$B eval --method $M --checkpoint $D/best.pt --split test $C --out $D/eval-test >> /work/logs/$M-noisy-s$S.log 2>&1
echo "$(date) eval $M noisy s$S rc $?" >> /work/logs/lanes.events
