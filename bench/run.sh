#!/bin/sh
# Runs every benchmark program of the build directory given ($1) and
# prints their tables.  Benchmarks measure; they never fail a build.
build=${1:-build}
for b in "$build"/bench/b-*; do
    [ -x "$b" ] || continue
    echo "== $(basename "$b")"
    "$b" || echo "   (benchmark exited with status $?)"
done
