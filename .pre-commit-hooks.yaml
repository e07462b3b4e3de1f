# pre-commit (https://pre-commit.com) hook: check every changed policy file with `pdbt check`.
# Needs `pdbt` on PATH (see the README's Quick start). Exit codes: 0 consistent, 1 conflicting,
# 2 input error, 3 unknown; any non-zero code fails the commit.
- id: pdbt-check
  name: pdbt check (policy conflicts)
  description: Finds unresolved deontic conflicts in .policy files with Z3.
  entry: scripts/pre-commit-check.sh
  language: script
  files: \.policy$
