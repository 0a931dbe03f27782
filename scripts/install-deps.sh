#!/bin/sh
# Installs the Debian 12 packages orbital needs, and only those missing.
# Idempotent: a second run installs nothing.  Not root: prints the apt-get
# line to run instead.
#   build:  g++ pkg-config libginac-dev libflint-dev libflint-arb-dev
#           libmpfr-dev libgmp-dev
#   tests:  singular (a second CAS for completeness checks)
#   bench:  python3-sympy python3-mpmath libgsl-dev
set -u
# libgsl-dev is for the benchmarks only: bench/b-emit.c times the emitted
# C of a time solution against gsl_sf_elljac_e (skipped when missing)
PKGS="g++ make pkg-config libginac-dev libflint-dev libflint-arb-dev libmpfr-dev libgmp-dev singular python3-sympy python3-mpmath libgsl-dev"
missing=""
for p in $PKGS; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing="$missing $p"
    fi
done
[ -z "$missing" ] && exit 0
echo "install-deps: missing Debian packages:$missing"
if [ "$(id -u)" -ne 0 ]; then
    echo "install-deps: not root; run:"
    echo "  sudo apt-get install -y --no-install-recommends$missing"
    exit 1
fi
export DEBIAN_FRONTEND=noninteractive
if ! apt-get install -y --no-install-recommends $missing; then
    apt-get update && apt-get install -y --no-install-recommends $missing || {
        echo "install-deps: apt-get failed for:$missing" >&2
        exit 1
    }
fi
