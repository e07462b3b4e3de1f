#!/usr/bin/env bash
# pre-commit entry: `pdbt check` each policy file given, report all, fail if any fails.
# PDBT overrides the program (default: pdbt on PATH).
set -u
pdbt=${PDBT:-pdbt}
status=0
for file in "$@"; do
  "$pdbt" check "$file" || status=1
done
exit $status
