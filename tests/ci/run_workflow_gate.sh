#!/usr/bin/env bash
# Runs the pdbt gate steps of examples/ci/github-workflow.yml locally, as CI would, with the
# freshly built program, and checks what they leave behind. Also runs the pre-commit hook.
# Usage: run_workflow_gate.sh PDBT_BINARY SOURCE_DIR
set -euo pipefail
pdbt=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
ln -s "$src/specs" "$work/specs"
mkdir -p "$work/bin" && ln -s "$pdbt" "$work/bin/pdbt"
export PATH="$work/bin:$PATH"

# The `run:` blocks after the "pdbt-gate" marker, one command per line.
awk '/pdbt-gate/ {gate=1}
     gate && /^ *run: \|/ {inrun=1; next}
     inrun && /^ *- / {inrun=0}
     inrun && /^ *(name|uses|if|with):/ {inrun=0}
     inrun && NF {sub(/^ +/, ""); print}' "$src/examples/ci/github-workflow.yml" > "$work/gate.sh"
[ -s "$work/gate.sh" ] || { echo "no gate commands found in the workflow"; exit 1; }
echo "gate commands:"; sed 's/^/  /' "$work/gate.sh"
(cd "$work" && bash -e gate.sh)

for sarif in "$work"/*.sarif; do
  grep -q '"version": *"2.1.0"' "$sarif" || { echo "$sarif is not SARIF 2.1.0"; exit 1; }
  grep -q '"runs"' "$sarif" || { echo "$sarif has no runs"; exit 1; }
done

# The pre-commit hook passes on the bundled policies and fails on a conflicting one.
PDBT="$pdbt" "$src/scripts/pre-commit-check.sh" "$src/specs/house_search/policies.policy"
printf 'atoms { a } actions { m }\npolicy A: a -> O m;\npolicy B: a -> F m;\n' > "$work/bad.policy"
if PDBT="$pdbt" "$src/scripts/pre-commit-check.sh" "$work/bad.policy" > /dev/null; then
  echo "the pre-commit hook accepted a conflicting policy file"; exit 1
fi
echo "workflow gate and pre-commit hook behave"
