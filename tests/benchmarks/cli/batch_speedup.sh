#!/bin/sh
# Batch speed-up of rigscope-cli (--jobs 2 against --jobs 1) beside a control that tells what the machine
# gives two processes right now: the same files split in two halves, run one half after the other
# (control-seq) and both halves at the same time as two independent processes (control-par). On a machine
# shared with other work the control's ratio is the ceiling for --jobs 2. Needs hyperfine.
#
#   sh tests/benchmarks/cli/batch_speedup.sh CLI [RUNS] FILE...
#
# Prints, per command (info, map, bounds, optimize), hyperfine's table and the two ratios. Not a test.
set -eu
CLI=$1
shift
RUNS=10
case ${1:-} in ''|*[!0-9]*) ;; *) RUNS=$1; shift ;; esac
[ $# -ge 2 ] || { echo "usage: $0 CLI [RUNS] FILE FILE..." >&2; exit 2; }
command -v hyperfine >/dev/null || { echo "hyperfine not found" >&2; exit 77; }

# Halves balanced by size: files sorted largest first, dealt alternately.
HALF_A=""
HALF_B=""
i=0
for f in $(ls -S "$@"); do
    if [ $((i % 2)) -eq 0 ]; then HALF_A="$HALF_A $f"; else HALF_B="$HALF_B $f"; fi
    i=$((i + 1))
done
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

for cmd in info map bounds optimize; do
    run="$CLI $cmd --json"
    hyperfine -N --warmup 2 --runs "$RUNS" --export-json "$TMP/$cmd.json" --style basic \
        -n jobs1 "$run --jobs 1 $*" \
        -n jobs2 "$run --jobs 2 $*" \
        -n control-seq "sh -c '$run --jobs 1 $HALF_A >/dev/null; $run --jobs 1 $HALF_B >/dev/null'" \
        -n control-par "sh -c '$run --jobs 1 $HALF_A >/dev/null & $run --jobs 1 $HALF_B >/dev/null; wait'" \
        >"$TMP/$cmd.txt" 2>&1 || { cat "$TMP/$cmd.txt"; exit 1; }
    node -e '
const r = require(process.argv[1]).results;
const m = Object.fromEntries(r.map((x) => [x.command, x]));
const fmt = (x) => `${(x.median * 1000).toFixed(0)} ms (min ${(x.min * 1000).toFixed(0)}, user+sys ${((x.user + x.system) * 1000).toFixed(0)})`;
console.log(`${process.argv[2]}: jobs1 ${fmt(m.jobs1)}, jobs2 ${fmt(m.jobs2)}, speed-up ${(m.jobs1.median / m.jobs2.median).toFixed(2)}x; ` +
  `control seq ${fmt(m["control-seq"])}, par ${fmt(m["control-par"])}, speed-up ${(m["control-seq"].median / m["control-par"].median).toFixed(2)}x`);
' "$TMP/$cmd.json" "$cmd"
done
