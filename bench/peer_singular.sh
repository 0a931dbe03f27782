#!/bin/sh
# peer_singular.sh: the peer of the solve step of bench/b-solve (b) and
# (c): Singular's minAssGTZ (minimal associated primes) on the coefficient
# system of gamma3 = 1/3 that `orbital derive --json` prints, median of 5
# runs timed inside Singular (rtimer, ms).  Prints "name value unit" lines;
# prints a note and exits 0 when Singular or the tool is missing.
# usage: bench/peer_singular.sh [BUILD]
build=${1:-build}
tool="$build/orbital"
if ! command -v Singular > /dev/null 2>&1; then
    echo "peer_singular: Singular not on PATH (skipped)"
    exit 0
fi
if [ ! -x "$tool" ]; then
    echo "peer_singular: $tool not built (skipped)"
    exit 0
fi
dir=$(mktemp -d "${TMPDIR:-/tmp}/peer-singular-XXXXXX") || exit 0
trap 'rm -rf "$dir"' EXIT

run() # tag, --set list
{
    if ! "$tool" derive --json --ansatz 'gamma3 = 1/3' --set "$2" \
            > "$dir/$1.json"; then
        echo "peer_singular: orbital derive failed for $2 (skipped)"
        return
    fi
    vars=$(sed -n 's/^ *"unknowns": \[\(.*\)\],*$/\1/p' "$dir/$1.json" \
           | tr -d '" ')
    polys=$(sed -n 's/.*"poly": "\([^"]*\)".*/\1/p' "$dir/$1.json" \
            | paste -sd, -)
    cat > "$dir/$1.sing" <<EOF
LIB "primdec.lib";
system("--ticks-per-sec", 1000);
ring r = 0, ($vars), dp;
ideal I = $polys;
int k; int t; list L;
for (k = 1; k <= 5; k++)
{
  t = rtimer;
  L = minAssGTZ(I);
  print("TIME " + string(rtimer - t));
}
print("PRIMES " + string(size(L)));
EOF
    Singular -q --no-warn --no-rc "$dir/$1.sing" < /dev/null \
        > "$dir/$1.out" 2>&1
    med=$(sed -n 's/^TIME //p' "$dir/$1.out" | sort -n | sed -n 3p)
    np=$(sed -n 's/^PRIMES //p' "$dir/$1.out")
    if [ -z "$med" ]; then
        echo "peer_singular: Singular failed on $2 (skipped):"
        head -5 "$dir/$1.out"
        return
    fi
    printf '%-30s %12s ms\n' "singular_minass.$1" "$med"
    printf '%-30s %12s primes\n' "singular_primes.$1" "$np"
}

run b "A=1,B=1,C=17/10"
run c "A=1,B=5/4,C=17/10"
exit 0
