#!/bin/sh
# Runs every benchmark program of the build directory given ($1) and
# prints their tables, then the peers (bench/peer_sympy.py: SymPy builds
# the coefficient system; bench/peer_singular.sh: Singular's minAssGTZ
# decomposes it; bench/b-emit.c runs GSL's gsl_sf_elljac_e itself) and a
# table comparing orbital with them (ns and ulp where the row says so).
# Benchmarks measure; they never fail a build: a missing peer is reported
# and skipped.
build=${1:-build}
here=$(dirname "$0")
out=$(mktemp -d "${TMPDIR:-/tmp}/orbital-bench-XXXXXX") || exit 0
trap 'rm -rf "$out"' EXIT

# b-certify leaves its quartics here for bench/peer_mpmath.py
export ORBITAL_BENCH_QUARTIC="$out/quartic.txt"
for b in "$build"/bench/b-*; do
    [ -x "$b" ] || continue
    case "$b" in *.o|*.d) continue ;; esac
    echo "== $(basename "$b")"
    "$b" > "$out/$(basename "$b").txt"
    rc=$?
    cat "$out/$(basename "$b").txt"
    [ $rc -eq 0 ] || echo "   (benchmark exited with status $rc)"
done

echo "== peers"
if command -v python3 > /dev/null 2>&1 \
        && python3 -c 'import sympy' > /dev/null 2>&1; then
    for spec in "b 1 1 17/10 1/3 A=1,B=1,C=17/10" \
                "c 1 5/4 17/10 1/3 A=1,B=5/4,C=17/10"; do
        set -- $spec
        cmp=
        if [ -x "$build/orbital" ] && "$build/orbital" derive --json \
                --ansatz "gamma3 = $5" --set "$6" > "$out/$1.json"; then
            cmp="--compare $out/$1.json"
        fi
        python3 "$here/peer_sympy.py" --tag "$1" "$2" "$3" "$4" "$5" \
            $cmp > "$out/peer_sympy_$1.txt" 2>&1 \
            || echo "   (peer_sympy.py exited with status $?)"
        cat "$out/peer_sympy_$1.txt"
    done
else
    echo "peer_sympy: python3 with sympy not found (skipped)"
fi
sh "$here/peer_singular.sh" "$build" > "$out/peer_singular.txt" 2>&1 \
    || echo "   (peer_singular.sh exited with status $?)"
cat "$out/peer_singular.txt"

if [ -s "$out/quartic.txt" ]; then
    python3 "$here/peer_mpmath.py" "$out/quartic.txt" \
        > "$out/peer_mpmath.txt" 2>&1 \
        || echo "   (peer_mpmath.py exited with status $?)"
    cat "$out/peer_mpmath.txt"
else
    echo "peer_mpmath: no quartic from b-certify (skipped)"
fi

# the value of the line "name value unit" named $1, if any
get()
{
    cat "$out"/*.txt | awk -v k="$1" '$1 == k { print $2; exit }'
}

# row TASK ORBITAL_MS PEER_MS
row()
{
    awk -v t="$1" -v o="$2" -v p="$3" 'BEGIN {
        ratio = (o != "" && p != "" && p + 0 > 0) \
            ? sprintf("%.3g", o / p) : "-"
        if (o == "") o = "-"
        if (p == "") p = "-"
        printf "%-44s %12s %12s %10s\n", t, o, p, ratio
    }'
}

sum()
{
    [ -n "$1" ] && [ -n "$2" ] && awk -v a="$1" -v b="$2" \
        'BEGIN { printf "%.2f", a + b }'
}

echo "== orbital against its peers (ms; ratio < 1: orbital is faster)"
printf "%-44s %12s %12s %10s\n" "task" "orbital ms" "peer ms" \
    "ratio o/p"
for c in b c; do
    row "derive ($c) vs SymPy" "$(get derive.$c)" "$(get sympy_derive.$c)"
    row "solve ($c) vs Singular minAssGTZ" "$(get solve.$c)" \
        "$(get singular_minass.$c)"
    row "derive+solve ($c) vs SymPy+Singular" "$(get derive_solve.$c)" \
        "$(sum "$(get sympy_derive.$c)" "$(get singular_minass.$c)")"
done
row "derive+solve (a), all symbolic (no peer)" "$(get derive_solve.a)" ""
row "degree-1 ansatz, heavy (d1h): derive+solve" \
    "$(sum "$(get derive.d1h)" "$(get solve.d1h)")" ""
row "degree-1 ansatz, fluid (d1f): derive" "$(get derive.d1f)" ""
row "  solve, capped at 30000 steps" "$(get solve.d1f)" ""
row "degree-1 ansatz, fluid, B = 5/4 (d1c): derive" "$(get derive.d1c)" ""
row "  solve, capped at 30000 steps" "$(get solve.d1c)" ""
row "  solve, CPU time of all $(get workers.d1c) workers" "$(get solve_cpu.d1c)" ""
if [ -n "$(get solve.d1s)" ]; then
    row "degree-1 ansatz, all symbolic (d1s): derive" "$(get derive.d1s)" ""
    row "  solve, stopped at 60 s ($(get open.d1s) branches open)" \
        "$(get solve.d1s)" ""
fi
row "rational ansatz, heavy (rat): derive+solve" \
    "$(sum "$(get derive.rat)" "$(get solve.rat)")" ""
echo "(degree-1 targets: 5 s with A, B, C fixed, 60 s all symbolic; steps,"
echo " branches, completeness and peak memory: see b-ansatz above)"
for dg in 50 1000; do
    row "period at $dg digits (Arb, proven) vs mpmath" \
        "$(get period_${dg}_ms)" "$(get mpmath_period_${dg}_ms)"
done
for k in cn sn2; do
    row "emitted C state ($k) vs GSL elljac, ns/call" "$(get emit_ns.$k)" \
        "$(get gsl_ns.$k)"
    row "  worst ulp over 1 period ($k)" "$(get emit_ulp_1T.$k)" \
        "$(get gsl_ulp_1T.$k)"
    row "  worst ulp over 1000 periods ($k)" "$(get emit_ulp_1000T.$k)" \
        "$(get gsl_ulp_1000T.$k)"
done
for c in b c; do
    same=$(get sympy_same_equations.$c)
    [ "$same" = 0 ] && echo "note: SymPy's equations ($c) differ from ours"
done
exit 0
