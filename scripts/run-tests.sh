#!/bin/sh
# Runs each test program given, prints PASS/FAIL per program, exits 1 if any
# failed.  The random seed is taken from ORBITAL_SEED when set.
fail=0
for t in "$@"; do
    if out=$("$t" 2>&1); then
        echo "PASS  $(basename "$t")  $(echo "$out" | tail -n 1)"
    else
        echo "FAIL  $(basename "$t")"
        echo "$out" | tail -n 40 | sed 's/^/    /'
        fail=1
    fi
done
exit $fail
