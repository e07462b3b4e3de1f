#!/usr/bin/env bash
# Installs the Debian packages pdbt needs, only those that are missing. Idempotent; quiet when all
# is present. Runs as root, or through sudo when available.
#
#   bash scripts/setup.sh           what the build needs
#   bash scripts/setup.sh --tests   also the small tools the test suite cross-checks against
#                                   (SPIN, Graphviz, ABC); a missing one only skips its tests
#   bash scripts/setup.sh --all     also Chromium (the report's browser test, ~600 MiB) and clang
#                                   with its sanitizer runtime (fuzzing, fuzz/README.md)
set -euo pipefail

required=(cmake g++ make pkg-config libz3-dev libbox2d-dev libeigen3-dev nlohmann-json3-dev
          libgtest-dev libgmock-dev libtinyxml2-dev libcli11-dev libbenchmark-dev)
test_tools=(spin graphviz berkeley-abc)
heavy_tools=(chromium clang libclang-rt-14-dev)

optional=()
for arg in "$@"; do
  case "$arg" in
    --tests) optional+=("${test_tools[@]}") ;;
    --all) optional+=("${test_tools[@]}" "${heavy_tools[@]}") ;;
    *) echo "setup: unknown option '$arg' (use --tests or --all)" >&2; exit 2 ;;
  esac
done

missing() {
  local pkg
  for pkg in "$@"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || echo "$pkg"
  done
}

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; elif command -v sudo >/dev/null; then sudo "$@"; else
    echo "setup: need root (or sudo) to install: ${*: -1}" >&2; return 1; fi
}

need=($(missing "${required[@]}"))
want=($(missing "${optional[@]}"))
[ ${#need[@]} -eq 0 ] && [ ${#want[@]} -eq 0 ] && exit 0

export DEBIAN_FRONTEND=noninteractive
as_root apt-get update -qq >/dev/null
if [ ${#need[@]} -gt 0 ]; then
  echo "setup: installing ${need[*]}"
  as_root apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
fi
for pkg in "${want[@]}"; do
  as_root apt-get install -y -qq --no-install-recommends "$pkg" >/dev/null 2>&1 ||
    echo "setup: optional package $pkg could not be installed; the tests that need it will skip"
done
