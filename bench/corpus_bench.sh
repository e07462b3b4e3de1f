#!/usr/bin/env bash
# Every tree of ../shared/corpus as a new user would verify it (bench/README.md, "Corpus"):
# `pdbt init TREE --policies bench/corpus/policies.policy`, then `pdbt verify` with the default
# engine (the portfolio) and `--timeout T`, then ABC's `pdr` on the AIGER export of each property,
# within T seconds each. Prints one Markdown table row per tree and a summary line.
# Usage, from the source folder after a build:  bench/corpus_bench.sh [TIMEOUT_S] [CORPUS_DIR]
set -u
timeout=${1:-10}
corpus=$(realpath "${2:-../shared/corpus}")
pdbt=$(realpath "${PDBT:-build/pdbt}")
policies=$(realpath bench/corpus/policies.policy)
models="$corpus/nav2/nav2_tree_nodes.xml"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp "$policies" "$tmp/policies.policy"  # beside the mission, which then reads only the tree outside
have_abc=$(command -v berkeley-abc >/dev/null && echo 1 || echo 0)

summarise() {  # verify JSON -> "states|decided/total|unknown names|engines"
  python3 - "$1" <<'EOF'
import json, sys
try:
    d = json.load(open(sys.argv[1]))
except ValueError:
    print("-|-|verify gave no JSON|-")
    sys.exit()
ps = d["properties"]
unknown = [p["name"] for p in ps if p["verdict"] == "unknown"]
engines = sorted({p.get("engine", "?") for p in ps if p["verdict"] != "unknown"})
print("%s|%d/%d|%s|%s" % (d["stats"].get("states", "-"), len(ps) - len(unknown), len(ps),
                          ", ".join(unknown) or "-", ", ".join(engines) or "-"))
EOF
}

verdicts() {  # verify JSON -> "name verdict form" lines
  python3 -c 'import json,sys
for p in json.load(open(sys.argv[1]))["properties"]: print(p["name"], p["verdict"], p["form"])' \
    "$1" 2>/dev/null
}

main_tree_option() {  # a file of several trees and no main_tree_to_execute: its first tree
  python3 -c 'import sys, xml.etree.ElementTree as E
r = E.parse(sys.argv[1]).getroot()
ids = [t.get("ID") for t in r.iter("BehaviorTree")]
if len(ids) > 1 and not r.get("main_tree_to_execute"): print("--main-tree", ids[0])' "$1" \
    2>/dev/null
}

# ABC's answer in pdbt's words: "Property proved" is holds, "asserted" a violation, except for a
# `reachable` property, whose output is its witness (docs/verification.md, "AIGER export").
abc_property() {  # mission name form -> "holds|violated|unknown|refused|slow SECONDS"
  timeout "$timeout" "$pdbt" export aiger "$1" --property "$2" --binary -o "$tmp/p.aig" \
    --allow-outside "$corpus" 2>/dev/null
  case $? in
    0) ;;
    124) echo "slow 0" && return ;;  # the export did not finish in time
    *) echo "refused 0" && return ;; # a kind the bit-level encoding refuses (located error)
  esac
  local start answer end
  start=$(date +%s.%N)
  answer=$(timeout "$timeout" berkeley-abc -c "read_aiger $tmp/p.aig; pdr" 2>&1)
  end=$(date +%s.%N)
  local verdict=unknown
  local proved=holds asserted=violated
  [ "$3" = reachable ] && proved=violated asserted=holds
  grep -q "Property proved" <<<"$answer" && verdict=$proved
  grep -q "was asserted" <<<"$answer" && verdict=$asserted
  echo "$verdict $(echo "$end - $start" | bc)"
}

echo "| tree | nodes | states | decided | unknown | deciding engines | pdbt s | ABC s | ABC's verdicts |"
echo "|---|---:|---:|---:|---|---|---:|---:|---|"
trees=0 loaded=0 all_decided=0 under=0 disagree=0
while IFS= read -r tree; do
  trees=$((trees + 1))
  name=${tree#"$corpus"/}
  m="$tmp/m.json"
  rm -f "$m"
  if ! (cd "$tmp" && "$pdbt" init "$tree" --policies policies.policy --models "$models" --out m.json \
      $(main_tree_option "$tree") \
      >/dev/null 2>"$tmp/init.err"); then
    echo "| $name | - | - | - | does not load: $(head -c 120 "$tmp/init.err" | tr '\n|' '  ') | | | | |"
    continue
  fi
  loaded=$((loaded + 1))
  nodes=$(python3 -c 'import sys, xml.etree.ElementTree as E
print(sum(len(list(t.iter())) - 1 for t in E.parse(sys.argv[1]).getroot().iter("BehaviorTree")))' \
    "$tree" 2>/dev/null || echo -)
  start=$(date +%s.%N)
  "$pdbt" verify "$m" --timeout "$timeout" --allow-outside "$corpus" --format json \
    >"$tmp/v.json" 2>/dev/null
  end=$(date +%s.%N)
  seconds=$(printf '%.2f' "$(echo "$end - $start" | bc)")
  IFS='|' read -r states decided unknown engines <<<"$(summarise "$tmp/v.json")"
  [ "$unknown" = "-" ] && all_decided=$((all_decided + 1))
  [ "$unknown" = "-" ] && [ "$(echo "$seconds < $timeout" | bc)" = 1 ] && under=$((under + 1))
  abc_total=0 agrees=equal answered=0 refused=0 slow=0
  if [ "$have_abc" = 1 ]; then
    while read -r prop verdict form; do
      read -r abc_verdict abc_s <<<"$(abc_property "$m" "$prop" "$form")"
      abc_total=$(echo "$abc_total + $abc_s" | bc)
      case "$abc_verdict" in
        refused) refused=$((refused + 1)) ;;
        slow) slow=$((slow + 1)) ;;
        unknown) ;;
        *) answered=$((answered + 1)) ;;
      esac
      case "$abc_verdict" in
        unknown | refused | slow) ;;
        *) if [ "$verdict" != unknown ] && [ "$abc_verdict" != "$verdict" ]; then
             agrees="NO ($prop: pdbt $verdict, ABC $abc_verdict)"
             disagree=$((disagree + 1))
           fi ;;
      esac
    done < <(verdicts "$tmp/v.json")
    abc_total=$(printf '%.2f' "$abc_total")
    agrees="$agrees: $answered answered"
    [ $refused -gt 0 ] && agrees="$agrees, $refused not exported (refused kinds)"
    [ $slow -gt 0 ] && agrees="$agrees, $slow exports over $timeout s"
  else
    abc_total="-" agrees="ABC not installed"
  fi
  echo "| $name | $nodes | $states | $decided | $unknown | $engines | $seconds | $abc_total | $agrees |"
done < <(find "$corpus" -name '*.xml' ! -name 'nav2_tree_nodes.xml' | sort)
echo
echo "$trees trees, $loaded load; every property decided on $all_decided, of them in under" \
  "$timeout s: $under; verdicts that differ from ABC's: $disagree"
