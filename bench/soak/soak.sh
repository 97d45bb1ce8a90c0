#!/usr/bin/env bash
# Soak (issue 17): a 25 Hz wall-clock loop (soak_task.xml) runs for DURATION seconds while its
# filter is swapped between two implementations and re-parameterised every SWAP_EVERY seconds
# through the control socket. Every 10 s the run's resident memory, open files and mapped
# libraries are sampled from /proc; at the end the summary gives their first and last values,
# the number of swaps and the overruns (missed cycles) from the run's report.
#   bench/soak/soak.sh [DURATION_S=3600] [SWAP_EVERY_S=3] [OUT=out/soak]
set -euo pipefail
cd "$(dirname "$0")/../.."
duration=${1:-3600}
swap_every=${2:-3}
out=${3:-out/soak}
agarre=${AGARRE:-build/release/bin/agarre}
mkdir -p "$out"
socket="$out/control.sock"
rm -f "$socket"
"$agarre" run bench/soak/soak_task.xml -q --control "$socket" --report "$out/report.json" > "$out/log.txt" 2>&1 &
pid=$!
for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
echo "time_s,rss_kb,open_files,mapped_libraries,swaps" > "$out/samples.csv"
start=$(date +%s)
swaps=0
next_sample=0
while :; do
  now=$(( $(date +%s) - start ))
  [ "$now" -ge "$duration" ] && break
  kill -0 "$pid" 2> /dev/null || { echo "soak: the run ended early (see $out/log.txt)"; exit 1; }
  if [ $(( swaps % 2 )) -eq 0 ]; then
    "$agarre" ctl --socket "$socket" swap filter demo.gain > /dev/null
  else
    "$agarre" ctl --socket "$socket" swap filter demo.lowpass > /dev/null
    "$agarre" ctl --socket "$socket" set filter alpha 0.$(( (swaps % 9) + 1 )) > /dev/null
  fi
  swaps=$(( swaps + 1 ))
  if [ "$now" -ge "$next_sample" ]; then
    rss=$(awk '/VmRSS/ {print $2}' "/proc/$pid/status")
    files=$(ls "/proc/$pid/fd" | wc -l)
    libs=$(awk '$6 ~ /\.so/ {print $6}' "/proc/$pid/maps" | sort -u | wc -l)
    echo "$now,$rss,$files,$libs,$swaps" >> "$out/samples.csv"
    next_sample=$(( now + 10 ))
  fi
  sleep "$swap_every"
done
"$agarre" ctl --socket "$socket" stop > /dev/null
wait "$pid" || true
python3 - "$out" << 'PY'
import csv, json, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(f"{out}/samples.csv")))
report = json.load(open(f"{out}/report.json"))
first, last = rows[1] if len(rows) > 1 else rows[0], rows[-1]  # the first sample after start-up
peak = max(int(r["rss_kb"]) for r in rows[1:] or rows)
print(f"soak: {last['time_s']} s, {last['swaps']} swaps, {report['cycles']} cycles, {report['overruns']} overrun(s), "
      f"{len(report.get('failures', []))} failure(s)")
print(f"  resident memory {first['rss_kb']} -> {last['rss_kb']} kB (peak {peak}), open files {first['open_files']} -> "
      f"{last['open_files']}, mapped libraries {first['mapped_libraries']} -> {last['mapped_libraries']}")
PY
