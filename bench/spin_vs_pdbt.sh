#!/usr/bin/env bash
# pdbt's explicit engine against SPIN on pdbt's Promela export, on the scalable house family
# (bench/house_family.py): rooms x hazards x operator orders. Per mission: verdicts of both
# (they must be equal), states, states/s, memory (peak RSS), bytes per state, pdbt's search
# time, pan's search time and SPIN's own cost (spin -a + gcc) separately.
#
#   bench/spin_vs_pdbt.sh [PDBT] [ROOMS...]     e.g. bench/spin_vs_pdbt.sh build/pdbt 11 50
# Environment: HAZARDS="4 8 16", OPERATOR="on off", TIMEOUT=300 (seconds, per run),
# OUT=/tmp/pdbt_spin_bench, CFLAGS_PAN="-O2 -DSAFETY -DNOFAIR", PAN_FLAGS="-m10000000 -c0 -w26",
# REUSE_PAN=1 (re-run an existing OUT/<model>/pan instead of spin -a + gcc again: gcc -O2 takes
# ~47 min on the 200-room pan.c; the table then shows the build time of the first run).
# Prints a Markdown table (bench/README.md, "SPIN vs pdbt").
set -u
PDBT=${1:-build/pdbt}
shift || true
ROOMS=${*:-11 50 200}
HAZARDS=${HAZARDS:-4 8 16}
OPERATOR=${OPERATOR:-on off}
TIMEOUT=${TIMEOUT:-300}
OUT=${OUT:-/tmp/pdbt_spin_bench}
CFLAGS_PAN=${CFLAGS_PAN:-"-O2 -DSAFETY -DNOFAIR"}
PAN_FLAGS=${PAN_FLAGS:-"-m10000000 -c0 -w26"}
HERE=$(cd "$(dirname "$0")" && pwd)

echo "pan built with: gcc $CFLAGS_PAN; run as ./pan $PAN_FLAGS; timeout ${TIMEOUT}s per run"
echo
echo "| rooms | hazards | operator | verdicts equal | pdbt states | pdbt s | pdbt states/s | pdbt MB | pdbt B/state | pan states | pan s | pan states/s | pan MB | pan B/state | spin -a + gcc s | pdbt/pan time |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for rooms in $ROOMS; do
  for hazards in $HAZARDS; do
    for op in $OPERATOR; do
      dir=$OUT/r${rooms}_h${hazards}_$op
      mkdir -p "$dir"
      python3 "$HERE/house_family.py" "$dir" "$rooms" "$hazards" "$op"
      /usr/bin/time -f "%e %M" -o "$dir/pdbt.time" timeout "$TIMEOUT" \
        "$PDBT" verify "$dir/mission.json" --engine explicit --format json > "$dir/pdbt.json" 2> "$dir/pdbt.err"
      "$PDBT" export promela "$dir/mission.json" -o "$dir/model.pml" 2>> "$dir/pdbt.err"
      if [[ -n ${REUSE_PAN:-} && -x $dir/pan && -f $dir/build.s ]]; then
        build=$(cat "$dir/build.s")
      else
        start=$(date +%s.%N)
        # shellcheck disable=SC2086
        (cd "$dir" && spin -a model.pml > spin.log 2>&1 && gcc $CFLAGS_PAN -w -o pan pan.c >> spin.log 2>&1)
        build=$(echo "$(date +%s.%N) - $start" | bc)
        echo "$build" > "$dir/build.s"
      fi
      (cd "$dir" && /usr/bin/time -f "%e %M" -o pan.time timeout "$TIMEOUT" ./pan $PAN_FLAGS > pan.out 2>&1)
      python3 - "$dir" "$build" <<'EOF'
import json, re, sys
d, build = sys.argv[1], float(sys.argv[2])
def tm(f):
    try:
        e, m = open(f).read().split()[-2:]
        return float(e), int(m) / 1024
    except Exception:
        return None, None
pe, pm = tm(d + "/pdbt.time")
se, sm = tm(d + "/pan.time")
try:
    p = json.load(open(d + "/pdbt.json"))
    pv = {x["name"]: x["verdict"] for x in p["properties"]}
    st = p["stats"]
    ps, psec, bps = st["states"], st["seconds"], st["bytes_per_state"]
except Exception:
    pv, ps, psec, bps = {}, None, pe, None
pan = open(d + "/pan.out").read()
names = re.findall(r"PROP (\d+): (\S+) \((\w+)\)", open(d + "/model.pml").read(2000000)[:200000])
done = "errors:" in pan and "max search depth too small" not in pan
sv = {}
for i, name, form in names:
    err = re.search(r"assertion violated ok_%s\b" % i, pan) is not None
    sv[name] = ("unknown" if not done else
                ("holds" if err else "violated") if form == "reachable" else
                ("violated" if err else "holds"))
m = re.search(r"(\d+) states, stored", pan)
ss = int(m.group(1)) if m else None
m = re.search(r"State-vector (\d+) byte", pan)
vec = int(m.group(1)) if m else None
m = re.search(r"pan: elapsed time ([\d.e+-]+) seconds", pan)
pan_s = float(m.group(1)) if m else se
m = re.search(r"([\d.]+)\s+total actual memory usage", pan)
pan_mb = float(m.group(1)) if m else sm
m = re.search(r"([\d.]+)\s+actual memory usage for states", pan)
pan_state_mb = float(m.group(1)) if m else None
equal = "yes" if pv and pv == sv and "unknown" not in pv.values() else \
    ("unknown (timeout)" if not done or "unknown" in pv.values() else "NO")
def f(x, fmt="{:.3g}"):
    return "-" if x is None else fmt.format(x)
rate = lambda n, s: None if not n or not s else n / s
bpp = None if not ss or pan_state_mb is None else pan_state_mb * 1048576 / ss
rooms, hazards, op = re.match(r".*/r(\d+)_h(\d+)_(\w+)$", d).groups()
ratio = None if not psec or not pan_s else psec / pan_s
print(f"| {rooms} | {hazards} | {op} | {equal} | {f(ps, '{}')} | {f(psec)} | {f(rate(ps, psec))} | {f(pm)} | {f(bps)} "
      f"| {f(ss, '{}')}{'' if done else ' (stopped)'} | {f(pan_s)} | {f(rate(ss, pan_s))} | {f(sm)} | {f(bpp)} | {f(build)} | {f(ratio)} |")
EOF
    done
  done
done
