#!/bin/sh
# What --jobs 2 can give on two otherwise idle cores, measured from CPU time rather than wall time (which a
# shared machine makes meaningless): perf samples every thread's CPU time (task-clock, 0.1 ms per sample);
# T1 is the whole CPU time with --jobs 1, T2 the main thread's plus the busiest worker's with --jobs 2, and
# T1 / T2 the speed-up that scheduling, serial start-up and the workers' extra work (page faults of a second
# arena, contention) leave. Needs perf.
#
#   sh tests/benchmarks/cli/batch_critical_path.sh CLI [RUNS] FILE...
set -eu
CLI=$1
shift
RUNS=3
case ${1:-} in ''|*[!0-9]*) ;; *) RUNS=$1; shift ;; esac
[ $# -ge 2 ] || { echo "usage: $0 CLI [RUNS] FILE FILE..." >&2; exit 2; }
command -v perf >/dev/null || { echo "perf not found" >&2; exit 77; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

# Per run: "main busiest total" in milliseconds; prints the median run by total.
profile() {
    jobs=$1
    shift
    for r in $(seq "$RUNS"); do
        perf record -q -e task-clock -c 100000 -o "$TMP/p.data" "$@" --jobs "$jobs" >/dev/null 2>&1
        perf script -i "$TMP/p.data" -F pid,tid 2>/dev/null | tr '/' ' ' | awk '
            { n[$2]++; pid = $1 }
            END { main = n[pid] + 0; busiest = 0; total = 0
                  for (t in n) { total += n[t]; if (t != pid && n[t] > busiest) busiest = n[t] }
                  printf "%.1f %.1f %.1f\n", main / 10, busiest / 10, total / 10 }'
    done | sort -n -k3 | awk -v m=$(((RUNS + 1) / 2)) 'NR == m'
}

for cmd in info map bounds optimize; do
    one=$(profile 1 "$CLI" "$cmd" --json "$@")
    two=$(profile 2 "$CLI" "$cmd" --json "$@")
    echo "$cmd $one $two" | awk '{ t1 = $4; t2 = $5 + $6
        printf "%s: jobs1 CPU %.0f ms; jobs2 CPU %.0f ms (main %.0f + busiest worker %.0f = critical path %.0f ms); T1/T2 %.2fx\n",
               $1, t1, $7, $5, $6, t2, t1 / t2 }'
done
