#!/bin/sh
# Whole-pipeline tests of the command-line tool: the verification runs the
# foundation promises, bad input refused with file, line and reason, and
# outputs compared with checked-in expected files.
#   usage: sh tests/pipeline.sh path/to/orbital
set -u
tool=${1:?usage: pipeline.sh ORBITAL}
tmp=$(mktemp -d /tmp/orbital-pipeline-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fails=0
n=0

pass() { n=$((n + 1)); echo "PASS  pipeline: $1"; }
fail() { n=$((n + 1)); fails=$((fails + 1)); echo "FAIL  pipeline: $1"; }

# expect_status WANT NAME CMD...: runs CMD, output in $tmp/out
expect_status() {
    want=$1; name=$2; shift 2
    "$@" >"$tmp/out" 2>&1
    got=$?
    if [ "$got" -eq "$want" ]; then pass "$name"; else
        fail "$name (exit $got, expected $want)"; tail -n 5 "$tmp/out" | sed 's/^/    /'
    fi
}
# expect_no_file PATH NAME: a refused or failed command left no PATH
expect_no_file() {
    if [ -e "$1" ]; then fail "$2 (but $1 exists)"; else pass "$2"; fi
}
# expect_text TEXT NAME: the last command's output contains TEXT
expect_text() {
    if grep -qF -- "$1" "$tmp/out"; then pass "$2"; else
        fail "$2 (output lacks '$1')"; tail -n 5 "$tmp/out" | sed 's/^/    /'
    fi
}

# (5) against motions of (1)
expect_status 0 "check-reduced, 100 trials in double" \
    "$tool" check-reduced --trials 100
expect_text "100 of 100 trials pass" "check-reduced double summary"
expect_status 0 "check-reduced, 10 trials at 40 digits" \
    "$tool" check-reduced --trials 10 --digits 40
expect_text "10 of 10 trials pass" "check-reduced 40 digits summary"
expect_status 1 "check-reduced with the printed U fails" \
    "$tool" check-reduced --trials 10 --printed-U
expect_text "0 of 10 trials pass" "printed U: no trial passes"
# every trial that could be evaluated has a residual of order one
if awk '/^trial/ && /residual/ { if ($4 + 0 < 1e-2) bad = 1 } END { exit bad }' "$tmp/out"
then pass "printed U: residuals of order one"; else fail "printed U: a small residual"; fi
expect_status 0 "check-reduced on the heavy-gyrostat model" \
    "$tool" check-reduced --trials 10 --model data/models/heavy-gyrostat.model
expect_status 0 "check-reduced with a quartic potential" \
    "$tool" check-reduced --trials 10 --set s1=1/3 \
    --model tests/data/quartic.model

# bad input: file, line, column and reason; non-zero exit
expect_status 2 "zero denominator in a model file" \
    "$tool" equation --model tests/data/bad/zero-denominator.model
expect_text "tests/data/bad/zero-denominator.model:3:7: value of C, column 3: zero denominator" \
    "zero denominator message"
expect_status 2 "syntax error in a model file" \
    "$tool" equation --model tests/data/bad/syntax.model
expect_text "tests/data/bad/syntax.model:1:" "syntax error names the line"
expect_status 2 "l not affine" "$tool" equation --model tests/data/bad/not-affine.model
expect_text "not-affine.model:2: l2 must be affine in gamma" "not affine message"
expect_status 2 "unknown name in V" "$tool" equation --model tests/data/bad/unknown-name.model
expect_text "unknown name 'w'" "unknown name message"
expect_status 2 "missing model file" "$tool" equation --model "$tmp/none.model"
expect_text "cannot open" "missing file message"
expect_status 2 "--set with a zero denominator" "$tool" check-reduced --set A=1/0
expect_text "zero denominator" "--set zero denominator message"
expect_status 2 "--trials not a number" "$tool" check-reduced --trials x
expect_text "--trials: 'x' is not an integer" "--trials message"
printf 'model = nul\nV = s3*gamma3\000 + s1*gamma1\nl1 = 0\nl2 = 0\nl3 = 0\n' \
    >"$tmp/nul.model"
expect_status 2 "a model file with a NUL byte" \
    "$tool" equation --model "$tmp/nul.model"
expect_text "nul.model:2:14: NUL byte (not a text file)" "the NUL byte is placed"
expect_status 2 "an ansatz of degree above 100" \
    "$tool" derive --ansatz 'gamma3 = gamma1^999999999999999'
expect_text "total degree above 100" "the degree limit is named"
expect_status 2 "--set naming an unknown twice" \
    "$tool" derive --ansatz 'gamma3 = c' --set A=1,B=2,A=2
expect_text "--set, column 9: A is given twice" "the repeated name is placed"
printf 'model = twice\nA = 1\nV = s1*gamma1\nA = 2\n' >"$tmp/twice.model"
expect_status 2 "a model file giving a key twice" \
    "$tool" equation --model "$tmp/twice.model"
expect_text "twice.model:4:1: 'A' is given twice (first on line 2)" \
    "both lines of the repeated key are named"
printf 'model = big\nV = gamma1^99999999999999999999\n' >"$tmp/big.model"
expect_status 2 "a model whose V has a degree above 100" \
    "$tool" equation --model "$tmp/big.model"
expect_text "big.model:2: V has a degree in gamma above 100" \
    "the degree of V is refused with its line"
expect_status 2 "check-reduced refuses A = 0" \
    "$tool" check-reduced --set A=0 --trials 2
expect_text "A = 0: a moment of inertia must be positive" \
    "check-reduced: the reason for A = 0"
expect_status 2 "unknown command" "$tool" frobnicate
expect_status 2 "unknown option" "$tool" equation --frobnicate

# the coefficient system of gamma3 = c
expect_status 0 "derive, all 24 parameters symbolic" \
    "$tool" derive --ansatz 'gamma3 = c'
expect_text "30 equations (P0: 11, P1: 10, F0: 5, F1: 4)" "derive: the full system"
expect_text "nonzero: A, B, C, 1 - c^2" "derive: parameter conditions"
expect_status 0 "derive, A = B, C, c fixed, JSON" \
    "$tool" derive --ansatz 'gamma3 = 1/3' --set A=1,B=1,C=17/10 --json
expect_text '"origin": "F1, gamma1^1", "degree": 1' "derive JSON"
expect_status 1 "derive refuses c = 1" "$tool" derive --ansatz 'gamma3 = 1'
expect_text "degenerate" "c = 1 message"
expect_status 2 "derive refuses a zero denominator in c" \
    "$tool" derive --ansatz 'gamma3 = 1/0'
expect_text "zero denominator" "c = 1/0 message"
expect_status 2 "derive refuses another ansatz" \
    "$tool" derive --ansatz 'gamma2 = c'
expect_text "column 1: expected 'gamma3 = ...'" "ansatz message"

# the general ansatz gamma3 = P(gamma1) (doc/ansatz.md)
expect_status 0 "derive, degree-1 ansatz, heavy gyrostat" \
    "$tool" derive --ansatz 'gamma3 = c0 + c1*gamma1' \
    --model data/models/heavy-gyrostat.model --set A=1,B=1,C=17/10
expect_text "10 unknowns: s1 s2 s3 k1 k2 k3 f h c0 c1" "degree 1: constants after the model's unknowns"
expect_text "nonzero: 1 + c1^2 - c0^2" "degree 1: the plane meets the sphere in a circle"
"$tool" derive --ansatz 'gamma3 = c0 + c1*gamma1' --set A=1,B=1,C=17/10,c1=0 \
    | sed 's/c0/c/g; s/ms/ms/' | grep -v " ms" >"$tmp/lin"
"$tool" derive --ansatz 'gamma3 = c' --set A=1,B=1,C=17/10 | grep -v " ms" \
    | sed 's/ansatz gamma3 = c,/ansatz gamma3 = c + c1*gamma1,/' >"$tmp/circ"
if diff "$tmp/lin" "$tmp/circ" >/dev/null; then pass "degree 1 at c1 = 0 (--set) is gamma3 = c"
else fail "degree 1 at c1 = 0 (--set) is gamma3 = c"; diff "$tmp/lin" "$tmp/circ" | head -5; fi
expect_status 0 "solve, degree-1 ansatz, heavy gyrostat, A = B = C" \
    "$tool" solve --ansatz 'gamma3 = c0 + c1*gamma1' \
    --model data/models/heavy-gyrostat.model --set A=1,B=1,C=1
expect_text "complete: 2 branches" "degree 1, A = B = C: two branches"
expect_text "keeps |gamma3 - g(gamma1)| <=" "degree 1: a genuine motion off the circles gamma3 = c"
expect_text "k1 = -k3*c1" "degree 1: k along the normal of the plane"
expect_status 1 "derive refuses a plane that misses the sphere" \
    "$tool" derive --ansatz 'gamma3 = 2 + 1/2*gamma1'
expect_text "degenerate, 1 + (1/2)^2 - (2)^2 = -11/4" "plane message"
expect_status 2 "derive refuses a function in the ansatz" \
    "$tool" derive --ansatz 'gamma3 = c0 + sin(gamma1)'
expect_text "column 15: unknown function 'sin'" "function message"
expect_status 2 "derive refuses a division by constants alone" \
    "$tool" derive --ansatz 'gamma3 = gamma1/(a + b)'
expect_text "column 16: division by an expression in the constants alone" "constant-denominator message"
expect_status 1 "derive refuses a denominator left free of gamma1 by --set" \
    "$tool" derive --ansatz 'gamma3 = c0/(a + d*gamma1)' --set d=0
expect_text "denominator is free of gamma1" "denominator made constant message"
# the rational ansatz gamma3 = N/M (doc/ansatz.md)
expect_status 0 "solve, rational ansatz, heavy gyrostat, A = B = 1, C = 17/10" \
    "$tool" solve --ansatz 'gamma3 = c0/(1 + d*gamma1)' \
    --model data/models/heavy-gyrostat.model --set A=1,B=1,C=17/10
expect_text "66 equations in 10 unknowns; complete: 6 branches" "rational: the size and the branches"
expect_text "no arc on the sphere, at most isolated points" "rational: the point orbits c0 = +-1, d = 0 recognised exactly"
expect_status 0 "derive, rational ansatz" \
    "$tool" derive --ansatz 'gamma3 = c0/(1 + d*gamma1)' \
    --model data/models/heavy-gyrostat.model --set A=1,B=1,C=17/10
expect_text "nonzero: Res(N, M) in gamma1 (gamma3 = N/M in lowest terms)" "rational: N/M in lowest terms recorded"
expect_status 2 "derive refuses a model parameter as a constant" \
    "$tool" derive --ansatz 'gamma3 = f*gamma1'
expect_text "column 10: 'f' is a parameter of the model" "name clash message"
expect_status 2 "derive refuses gamma3 on the right" \
    "$tool" derive --ansatz 'gamma3 = gamma3^2'
expect_text "column 10: gamma3 on the right side" "gamma3 on the right message"
expect_status 0 "derive --circulating for a non-constant g (heavy, A = B = C = 1)" \
    "$tool" derive --ansatz 'gamma3 = c0 + c1*gamma1' \
    --model data/models/heavy-gyrostat.model --set A=1,B=1,C=1 --circulating
expect_text "(5) squared" "--circulating for a plane: (5) squared on the orbit"
expect_text "17 equations in 10 unknowns" "--circulating for a plane: its size"
# the ansatz gamma3^2 = P(gamma1) (doc/ansatz.md); the Bobylev-Steklov
# body (data/known/bobylev-steklov.txt): A = 2C, centre of mass on e1, k = 0
expect_status 0 "solve, gamma3^2 = a0 + a1*gamma1, heavy body A = 2C" \
    "$tool" solve --ansatz 'gamma3^2 = a0 + a1*gamma1' \
    --model data/models/heavy-gyrostat.model \
    --set A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0
expect_text "complete: 2 branches" "gamma3^2 affine, A = 2C: two branches"
expect_text "keeps |gamma3^2 - g(gamma1)| <=" "gamma3^2 affine: a genuine motion, both signs of gamma3"
expect_text "h = -1/2*s1*a1" "gamma3^2 affine: the Bobylev-Steklov member a0 = 0, f = 0"
expect_text "a1 != 0" "gamma3^2 affine: P not constant (Res(P, P') = a1) recorded"
expect_text "the direct route from (1): all its equations vanish (exact)" \
    "gamma3^2 affine: the direct route from (1) agrees"
"$tool" derive --ansatz 'gamma3^2 = c^2' --set A=1,B=1,C=17/10 | grep -v " ms" \
    | grep -v "is (c)^2" | sed 's/gamma3^2 = c^2,/gamma3 = c,/' >"$tmp/sq"
"$tool" derive --ansatz 'gamma3 = c' --set A=1,B=1,C=17/10 | grep -v " ms" >"$tmp/circ"
if diff "$tmp/sq" "$tmp/circ" >/dev/null; then pass "gamma3^2 = c^2 is derived as gamma3 = c"
else fail "gamma3^2 = c^2 is derived as gamma3 = c"; diff "$tmp/sq" "$tmp/circ" | head -5; fi
expect_status 2 "derive refuses gamma3^2 = a number" \
    "$tool" derive --ansatz 'gamma3^2 = 1/9'
expect_text "column 12: gamma3^2 = 1/9: P is a number" "gamma3^2 = number message"
expect_status 1 "derive refuses gamma3^2 = a constant not a square" \
    "$tool" derive --ansatz 'gamma3^2 = a0'
expect_text "use gamma3 = c (c^2 = P)" "gamma3^2 = a0 message"
expect_status 2 "derive refuses another power of gamma3" \
    "$tool" derive --ansatz 'gamma3^3 = a0'
expect_text "column 8: only gamma3 = P and gamma3^2 = P" "gamma3^3 message"
# the members with a0 != 0 of Bobylev-Steklov: the circulating case
expect_status 0 "solve --circulating, gamma3^2 = a0 + a1*gamma1, A = 2C" \
    "$tool" solve --ansatz 'gamma3^2 = a0 + a1*gamma1' \
    --model data/models/heavy-gyrostat.model \
    --set A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0 --circulating
expect_text "27 equations in 5 unknowns, complete: 2 branches" \
    "Bobylev-Steklov: two circulating branches"
expect_text "s1 = -1/2*f^2*a1/(a0^2)" "Bobylev-Steklov: f^2 = -2 s1 a0^2/a1"
expect_text "h = (1/2*f^2*a0 + 1/4*f^2*a1^2)/(a0^2)" \
    "Bobylev-Steklov: the energy"
expect_text "in the closure of branch adca71928888333b" \
    "Bobylev-Steklov: the a0 = 0 members in the closure of the family"
if [ "$(grep -c "one way, (R0 + R2 G)^2 = R1^2 G: all its equations vanish" \
        "$tmp/out")" = 2 ]; then
    pass "Bobylev-Steklov: both circulating branches on the one-way direct route"
else fail "Bobylev-Steklov: the one-way direct route"; fi
expect_text "genuine: real motion at a sample point" \
    "Bobylev-Steklov: a member confirmed by (1)"

# an antisymmetric part of L in l = k + L gamma is a total derivative
# (tests/data/fluid-gauge.model): the same systems as the paper's (10)
for an in 'gamma3 = c' 'gamma3 = c0 + c1*gamma1'; do
    "$tool" derive --ansatz "$an" --set A=1,B=5/4,C=17/10 | grep -v " ms" \
        | sed 1d >"$tmp/g0"
    "$tool" derive --ansatz "$an" --model tests/data/fluid-gauge.model \
        --set A=1,B=5/4,C=17/10 | grep -v " ms" | sed 1d >"$tmp/g1"
    if [ -s "$tmp/g0" ] && diff "$tmp/g0" "$tmp/g1" >/dev/null; then
        pass "l + w x gamma derives the system of (10) ($an)"
    else fail "l + w x gamma derives the system of (10) ($an)"; fi
done

# a coefficient of the model's own (params = q, doc/models.md)
expect_status 0 "solve, a model with a declared parameter" \
    "$tool" solve --ansatz 'gamma3 = c' --model tests/data/declared.model \
    --set A=1,B=1,C=17/10
expect_text "unknowns; complete:" "declared parameter: solved completely"
expect_text "the direct route from (1): all its equations vanish (exact)" \
    "declared parameter: the direct route agrees"
expect_text "genuine" "declared parameter: a genuine branch, (1) integrated with q's value"
expect_status 0 "solve, the shipped axisymmetric quartic model" \
    "$tool" solve --ansatz 'gamma3 = c' \
    --model data/models/axisymmetric-quartic.model --set A=1,B=1,C=17/10
expect_text "complete: 3 branches" "axisymmetric quartic: three branches"
expect_text "+ 14/17*b4*c^8" "axisymmetric quartic: h depends on the quartic coefficient"
expect_status 0 "solve, the general quartic model (46 unknowns)" \
    "$tool" solve --ansatz 'gamma3 = c' \
    --model data/models/quartic-general.model --set A=1,B=1,C=17/10
expect_text "16 equations in 46 unknowns; complete: 7 branches" "general quartic: solved completely"
expect_status 2 "certify refuses a model with declared parameters" \
    "$tool" certify --model tests/data/declared.model --fix A=1,B=1,C=17/10 \
    --ansatz 'gamma3 = 1/3' --branch 0 --set k3=1 --digits 30 \
    -o "$tmp/declared.json"
expect_text "covers models in the 24 parameters only" "certify: declared parameters message"
expect_no_file "$tmp/declared.json" "certify refusal leaves no file"

# the branches of gamma3 = c
expect_status 0 "solve, A = B = 1, C = 17/10, c = 1/3" \
    "$tool" solve --ansatz 'gamma3 = 1/3' --set A=1,B=1,C=17/10
expect_text "complete: 1 branches" "solve A = B: one branch"
expect_text "genuine, dimension 10" "solve A = B: a genuine family of dimension 10"
expect_text "the direct route from (1): all its equations vanish (exact)" \
    "solve A = B: the direct route agrees"
expect_status 0 "solve, A != B, JSON" \
    "$tool" solve --ansatz 'gamma3 = 1/3' --set A=1,B=5/4,C=17/10 --json
expect_text '"class": "equilibria"' "solve A != B: only equilibria"
expect_status 0 "solve, all 24 parameters symbolic" \
    "$tool" solve --ansatz 'gamma3 = c' --no-direct --samples 20
expect_text "complete: 15 branches" "solve symbolic: 15 branches"
if grep -q "FAILS" "$tmp/out"; then fail "solve symbolic: a check fails"
else pass "solve symbolic: every branch passes back-substitution"; fi

expect_status 0 "solve modulo the turn about the axis" \
    "$tool" solve --ansatz 'gamma3 = 1/3' --set A=1,B=1,C=17/10 --normalise
expect_text "genuine, dimension 9" "normalised: one dimension less"
expect_text "s2 = 373/1209*J23" "normalised: s2 follows J23"
expect_status 2 "--normalise needs A = B" \
    "$tool" solve --ansatz 'gamma3 = 1/3' --set A=1,B=2,C=17/10 --normalise
expect_status 0 "solve with the circulating case (heavy symmetric top)" \
    "$tool" solve --ansatz 'gamma3 = 1/3' \
    --model data/models/heavy-gyrostat.model \
    --set A=1,B=1,C=17/10,s1=0,s2=0,s3=1/2,k1=0,k2=0,k3=0 --circulating
expect_text "no real motion at 40 sample points" "heavy top: no generic motion"
# h is reduced modulo the relation of degree 2 in f
expect_text "h = -11205/5432*f*r0 + 423225/369376*r0^2 + 37/28" \
    "heavy top: regular precession"
expect_text "runs one way" "heavy top: the precession confirmed by (1), started both ways"

# a branch evaluated at given free values
evalargs="--fix A=1,B=1,C=17/10 --ansatz gamma3=1/3 --branch 4bcc03c18ef06ea0"
expect_status 0 "eval the symmetric branch" "$tool" eval $evalargs \
    --set K11=1/2,K13=1/3,K23=0,K33=1/5,J11=1/7,J13=0,J23=0,J33=1/3,f=1/2,h=2
if diff -u tests/expected/eval-symmetric.txt "$tmp/out" >"$tmp/diff"; then
    pass "eval output matches tests/expected/eval-symmetric.txt"
else
    fail "eval output differs"; head -n 20 "$tmp/diff" | sed 's/^/    /'
fi
expect_status 0 "eval a branch of the plane gamma3 = c0 + c1*gamma1" \
    "$tool" eval --model data/models/heavy-gyrostat.model --fix A=1,B=1,C=1 \
    --ansatz 'gamma3 = c0 + c1*gamma1' --branch 8754135cb9cd5298 \
    --set s3=-1/2,k3=1/3,c0=1/4,c1=1/5
expect_text "  s1   = 1/10" "eval on a plane: s along the normal (-c1, 0, 1)"
expect_text "  c1   = 1/5" "eval on a plane: the ansatz constants listed"
if grep -q "^  c    =" "$tmp/out"; then fail "eval on a plane lists c, which it does not use"
else pass "eval on a plane: no c"; fi
expect_status 2 "eval refuses a dependent unknown" "$tool" eval $evalargs \
    --set K11=1/2,s1=3
expect_text "s1 is a dependent unknown" "eval: dependent unknown named"
expect_status 2 "eval names a missing free value" "$tool" eval $evalargs \
    --set K11=1/2
expect_text "missing a value for the free unknown K13" "eval: missing value named"
expect_status 2 "eval: unknown branch" "$tool" eval --branch ffff --set A=1 \
    --fix A=1,B=1,C=17/10 --ansatz 'gamma3 = 1/3'

# the paper's conditions against the derivation
expect_status 0 "compare regenerates the comparison report" \
    "$tool" compare -o "$tmp/comparison.md"
if diff -u data/paper/comparison.md "$tmp/comparison.md" >"$tmp/diff"; then
    pass "compare output matches data/paper/comparison.md"
else
    fail "compare output differs from data/paper/comparison.md"
    head -n 20 "$tmp/diff" | sed 's/^/    /'
fi
expect_status 1 "compare refuses a bad paper file" \
    "$tool" compare --paper tests/data/bad/syntax.model
expect_status 1 "compare: a missing paper file" \
    "$tool" compare --paper "$tmp/none.txt" -o "$tmp/never.md"
expect_no_file "$tmp/never.md" "compare writes no partial output on error"

# (5) printed for a numeric model: against the checked-in expected output
expect_status 0 "equation for the Lagrange example" \
    "$tool" equation --format canonical \
    --model data/models/lagrange-example.model
if diff -u tests/expected/equation-lagrange.txt "$tmp/out" >"$tmp/diff"; then
    pass "equation output matches tests/expected/equation-lagrange.txt"
else
    fail "equation output differs from tests/expected/equation-lagrange.txt"
    head -n 20 "$tmp/diff" | sed 's/^/    /'
fi
expect_status 0 "equation in C" "$tool" equation --format c \
    --model data/models/lagrange-example.model
if grep -q "std::" "$tmp/out"; then fail "C output mentions std::"; else pass "C output is C"; fi

# ------------------------------------------------------------------
# certify and recheck (src/certify*.c, verify/recheck*.c)
cb="--fix A=1,B=1,C=17/10 --ansatz gamma3=1/3 --branch 4bcc03c18ef06ea0"
cs="--set K11=1/2,K13=1/3,K23=0,K33=1/5,J11=1/7,J13=0,J23=0,J33=1/3,f=1/2,h=2"
for dg in 30 300; do
    expect_status 0 "certify the A = B branch at $dg digits" \
        "$tool" certify $cb $cs --digits $dg -o "$tmp/c$dg.json"
    expect_text "6. the residual of the Euler equations of (1) lies in balls containing 0 at the sample points of the orbit: proven" \
        "all six statements proven at $dg digits"
    expect_status 0 "recheck the $dg-digit certificate" \
        "$tool" recheck "$tmp/c$dg.json"
done
expect_status 1 "certify refuses a forced dependent" \
    "$tool" certify $cb $cs --force k3=1/3 --digits 30 -o "$tmp/bad.json"
expect_text "refused: statement 2" "the forced dependent names statement 2"
expect_status 1 "certify refuses a free value moved by 1e-30" \
    "$tool" certify $cb $cs --perturb K11=1e-30 --digits 30 -o "$tmp/bad.json"
expect_text "refused: statement 2" "the perturbed point names statement 2"
expect_no_file "$tmp/bad.json" "a refused point leaves no file"
expect_status 3 "too low a precision is not proven" \
    "$tool" certify $cb $cs --digits 30 --prec 40
expect_text "not proven: T is known to" "low precision says why"
expect_status 2 "certify: unknown branch" \
    "$tool" certify $cb --branch 0000000000000000 $cs --digits 30
expect_text "no branch 0000000000000000" "unknown branch is named"
expect_status 2 "certify: missing value" \
    "$tool" certify $cb --set K11=1/2 --digits 30
expect_text "missing a value for the free unknown" "missing value is named"
expect_status 1 "certify: c = 1" \
    "$tool" certify --fix A=1,B=1,C=17/10 --ansatz gamma3=1 \
    --branch 4bcc03c18ef06ea0 $cs --digits 30
expect_text "c = 1: degenerate" "c = 1 is refused with its reason"
# a certificate on another orbit (doc/certificate.md, "Curves")
expect_status 0 "certify a point of a plane gamma3 = c0 + c1*gamma1" \
    "$tool" certify --model data/models/heavy-gyrostat.model \
    --fix A=1,B=1,C=1 --ansatz 'gamma3 = c0 + c1*gamma1' \
    --branch 8754135cb9cd5298 --set s3=-1/2,k3=1/3,c0=1/4,c1=1/5 \
    --digits 30 -o "$tmp/plane.json"
expect_text "4. a real motion exists on the orbit of the ansatz: proven" "plane certificate: a motion proven"
expect_text "6. the equations of the direct route from (1) vanish exactly at the point: proven" "plane certificate: the direct route exact"
expect_text "5. the period of gamma1(t) for that motion: proven" "plane certificate: the period proven"
expect_text "T = [4.2404080758528348038552034909843968 +/- 5.81e-37]" "plane certificate: the period's ball"
expect_status 0 "recheck the plane certificate" "$tool" recheck "$tmp/plane.json"
expect_text "statement 5's T contains the elliptic period of the exact gamma1dot^2 (degree 2, K(m) by the AGM)" \
    "recheck confirms the plane's period independently"
sed '/"name": "T"/s/"mid": "4\.24/"mid": "4.25/' "$tmp/plane.json" >"$tmp/plane-t.json"
expect_status 1 "recheck fails a plane certificate with one digit of T changed" \
    "$tool" recheck "$tmp/plane-t.json"
expect_text "statement 5, 'T'" "the plane's changed digit is named"
expect_text "does not contain the period 4 K(m)/sqrt(S)" \
    "the plane's changed digit fails the independent period"
# emit on the plane (gamma1dot^2 quadratic: m = 0, sin and cos)
expect_status 0 "emit the plane's closed form as C (m = 0)" \
    "$tool" emit "$tmp/plane.json" -o "$tmp/plane.c"
expect_text "(double, m = 0, branch 8754135cb9cd5298)" \
    "emit: the plane, m = 0"
expect_status 0 "the emitted plane file compiles clean (C99, pedantic)" \
    ${CC:-cc} -std=c99 -Wall -Wextra -Werror -pedantic -O2 -DSOLUTION_MAIN \
    "$tmp/plane.c" -o "$tmp/plane" -lm
expect_status 0 "the emitted plane program runs" "$tmp/plane" 0 1 1
# gamma3 = 1/4 + gamma1/5 at t = 0 (the lower turning point)
if awk 'NR == 1 { d = $4 - (0.25 + $2 / 5); if (d < 0) d = -d }
        END { exit !(NR == 2 && d < 1e-15) }' "$tmp/out"; then
    pass "the emitted plane state keeps gamma3 = 1/4 + gamma1/5"
else fail "the emitted plane state"
    head -n 2 "$tmp/out" | sed 's/^/    /'; fi
# gamma3^2 = P: the Bobylev-Steklov motion, gamma3^2 = -gamma1/2
# (src/timesol_sq.c; gamma3 = kap3 cn/den, den constant)
"$tool" certify --model data/models/heavy-gyrostat.model \
    --fix A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0 \
    --ansatz 'gamma3^2 = a0 + a1*gamma1' --branch c09f51a529d7fb2b \
    --set s1=1,a1=-1/2 --digits 30 -o "$tmp/sq.json" >/dev/null 2>&1
expect_status 0 "emit a certificate on gamma3^2 = P (Bobylev-Steklov)" \
    "$tool" emit "$tmp/sq.json" -o "$tmp/sq.c"
if grep -q "motion on the curve" "$tmp/sq.c" \
        && grep -q "gamma3^2 = p0 + p1 gamma1" "$tmp/sq.c"; then
    pass "the emitted file names the orbit gamma3^2 = p0 + p1 gamma1"
else fail "the emitted gamma3^2 = P file does not name its orbit"; fi
expect_status 0 "the emitted gamma3^2 = P file compiles clean (C99, pedantic)" \
    ${CC:-cc} -std=c99 -Wall -Wextra -Werror -pedantic -O2 -DSOLUTION_MAIN \
    "$tmp/sq.c" -o "$tmp/sq" -lm
# over the state's period 2T (T = 3.4730634628113780)
expect_status 0 "the emitted gamma3^2 = P program runs over 2T" \
    "$tmp/sq" 0 6.946126925622756 24
# gamma3^2 = -gamma1/2 on every line, gamma3 > 0 and < 0 both reached
if awk '{ d = $4 * $4 + $2 / 2; if (d < 0) d = -d; if (d > w) w = d
          if ($4 > 0.1) p = 1; if ($4 < -0.1) n = 1 }
        END { exit !(NR == 25 && w < 1e-15 && p && n) }' "$tmp/out"; then
    pass "the emitted state keeps gamma3^2 = -gamma1/2, gamma3 of both signs"
else fail "the emitted gamma3^2 = P state"
    head -n 3 "$tmp/out" | sed 's/^/    /'; fi
expect_status 0 "emit the gamma3^2 = P certificate as C (MPFR)" \
    "$tool" emit "$tmp/sq.json" -o "$tmp/sqm.c" --precision mpfr
expect_status 0 "the emitted gamma3^2 = P MPFR file compiles clean" \
    ${CC:-cc} -std=c99 -Wall -Wextra -Werror -pedantic -O2 -DSOLUTION_MAIN \
    "$tmp/sqm.c" -o "$tmp/sqm" -lmpfr -lgmp -lm
expect_status 0 "the emitted gamma3^2 = P MPFR program runs" "$tmp/sqm" 0 1 1
expect_text "0 -7.807764064044151374553524639935" \
    "the MPFR gamma3^2 = P state at t = 0 (gamma1 = a to 31 digits)"
# the great circle as a plane (gamma1dot^2 cubic): emitted, compiled, run
expect_status 0 "certify the great circle as the plane gamma3 = c0 + c1*g1" \
    "$tool" certify --model data/models/heavy-gyrostat.model \
    --fix A=1,B=1,C=17/10 --ansatz 'gamma3 = c0 + c1*gamma1' \
    --branch fb1a962589a1d3a7 --set s1=1/3,s2=0,k3=1/7,h=2 \
    --digits 30 -o "$tmp/gc.json"
expect_status 0 "emit the plane's closed form as C" \
    "$tool" emit "$tmp/gc.json" -o "$tmp/gc.c"
if grep -q "motion on the curve" "$tmp/gc.c"; then
    pass "the emitted file says it is on a curve"
else fail "the emitted plane file does not name the curve"; fi
expect_status 0 "the emitted plane file compiles clean (C99, pedantic)" \
    ${CC:-cc} -std=c99 -Wall -Wextra -Werror -pedantic -O2 -DSOLUTION_MAIN \
    "$tmp/gc.c" -o "$tmp/gc" -lm
expect_status 0 "the emitted plane program runs over a period" \
    "$tmp/gc" 0 4.1178001245632108 4
# t = 0 at gamma1 = -1 (gamma2 = 0), gamma1 = 1 at T/2
if awk 'NR == 1 && $2 + 0 == -1 && $3 + 0 == 0 { a = 1 }
        NR == 3 && $2 + 0 > 1 - 1e-15 && $3 + 0 < 1e-15 && $3 + 0 > -1e-15 {
            b = 1 } END { exit !(a && b) }' "$tmp/out"; then
    pass "the plane's state: gamma1 = -1 at t = 0, 1 at T/2, gamma2 = 0 there"
else fail "the emitted plane program's output"
    head -n 3 "$tmp/out" | sed 's/^/    /'; fi
expect_status 1 "certify refuses a plane point with an ansatz constant moved" \
    "$tool" certify --model data/models/heavy-gyrostat.model \
    --fix A=1,B=1,C=1 --ansatz 'gamma3 = c0 + c1*gamma1' \
    --branch 8754135cb9cd5298 --set s3=-1/2,k3=1/3,c0=1/4,c1=1/5 \
    --perturb c1=1/1000 --digits 30
expect_text "refused: statement 2" "the moved constant names statement 2"
expect_status 2 "certify refuses a value for a dependent ansatz constant" \
    "$tool" certify --model data/models/heavy-gyrostat.model \
    --fix A=1,B=1,C=1 --ansatz 'gamma3 = c0 + c1*gamma1' \
    --branch 20505f0c61302420 --set s1=1/2,s2=0,k3=1/3,h=1,c1=1/5,c0=1/4 \
    --digits 30
expect_text "c0 is a dependent unknown of branch 20505f0c61302420" "the dependent constant is named"
expect_status 1 "certify refuses a point where U + h vanishes on the whole orbit" \
    "$tool" certify --model data/models/heavy-gyrostat.model \
    --fix A=1,B=1,C=17/10 --ansatz 'gamma3 = c0/(1 + d*gamma1)' \
    --branch abbf2e813f25d361 --set c0=1/4,d=1/3 --digits 30 \
    -o "$tmp/equil.json"
expect_text "2D(U + h) vanishes identically on the orbit at the point (exact)" "the degenerate orbit condition is named"
expect_no_file "$tmp/equil.json" "a degenerate orbit leaves no file"
expect_status 2 "certify refuses a box on a plane" \
    "$tool" certify --model data/models/heavy-gyrostat.model \
    --fix A=1,B=1,C=1 --ansatz 'gamma3 = c0 + c1*gamma1' \
    --branch 8754135cb9cd5298 --set 's3=[-1/2,-1/4],k3=1/3,c0=1/4,c1=1/5' \
    --digits 30 -o "$tmp/planebox.json"
expect_text "a box (intervals) is certified on the circle gamma3 = c of the generic system only" "box on a plane: refused"
# one digit changed: the period's midpoint, then an input
sed '/"name": "T"/s/"mid": "3\.15/"mid": "3.16/' "$tmp/c30.json" >"$tmp/t1.json"
expect_status 1 "recheck fails a certificate with one digit of T changed" \
    "$tool" recheck "$tmp/t1.json"
expect_text "statement 5, 'T'" "the changed digit is named"
sed 's/"set": "K11=1\/2/"set": "K11=1\/3/' "$tmp/c30.json" >"$tmp/t2.json"
expect_status 1 "recheck fails a certificate with an input changed" \
    "$tool" recheck "$tmp/t2.json"
sed 's/"precision_bits": 129/"precision_bits": 1x9/' "$tmp/c30.json" \
    >"$tmp/t3.json"
expect_status 2 "recheck refuses a malformed certificate" \
    "$tool" recheck "$tmp/t3.json"
expect_text "t3.json: line" "the malformed certificate names its line"
# certificates cut or altered where the reader once overran or aborted
printf '{"schema": "\\u' >"$tmp/t4.json"
expect_status 2 "recheck refuses a certificate cut inside a \\u escape" \
    "$tool" recheck "$tmp/t4.json"
expect_text "t4.json: line 1: unterminated string" "the cut escape is named"
sed 's/"digits": "30"/"digits": "99999999999999999999999"/' "$tmp/c30.json" \
    >"$tmp/t5.json"
expect_status 2 "emit refuses a certificate with digits out of range" \
    "$tool" emit "$tmp/t5.json" -o "$tmp/t5.c"
expect_text "t5.json:13: inputs: digits must be an integer from 1 to 100000" \
    "the digits are named with their line"
expect_no_file "$tmp/t5.c" "no C file after the digits are refused"
sed 's/"digits": "30"/"digits": "30abc"/' "$tmp/c30.json" >"$tmp/t6.json"
expect_status 2 "recheck refuses digits with trailing text" \
    "$tool" recheck "$tmp/t6.json"
sed '0,/"arb": "0 0 0 0"/s//"arb": "0 0 0 -3"/' "$tmp/c30.json" >"$tmp/t7.json"
expect_status 1 "recheck refuses a ball dump arb cannot load" \
    "$tool" recheck "$tmp/t7.json"
expect_text "the arb dump does not parse" "the bad dump is named"
sed 's/"ansatz": "gamma3=1\/3"/"ansatz": "gamma3=1\/0"/' "$tmp/c30.json" \
    >"$tmp/t8.json"
expect_status 2 "recheck: inputs that no longer derive" \
    "$tool" recheck "$tmp/t8.json"
expect_text "t8.json:5: its inputs (model, fix, ansatz, branch) do not give back its branch" \
    "the certificate is named beside the ansatz's own message"
sed 's/"precision_bits": 129/"precision_bits": 129.5/' "$tmp/c30.json" \
    >"$tmp/t9.json"
expect_status 2 "recheck refuses a precision that is not a whole number of bits" \
    "$tool" recheck "$tmp/t9.json"
expect_text "t9.json:16: precision_bits is missing or not an integer" \
    "the precision's line is named"
# an output path that is not a regular file is left as it is
mkfifo "$tmp/fifo"
expect_status 2 "emit refuses to replace a FIFO" \
    "$tool" emit "$tmp/c30.json" -o "$tmp/fifo"
expect_text "fifo: exists and is not a regular file" "the FIFO is named"
if [ -p "$tmp/fifo" ]; then pass "the FIFO is still a FIFO"; else
    fail "the FIFO was replaced"; fi
expect_status 2 "emit names the path it cannot write, and why" \
    "$tool" emit "$tmp/c30.json" -o "$tmp/none/x.c"
expect_text "none/x.c: cannot write in $tmp/none: No such file or directory" \
    "the unwritable path and the reason are named"
expect_status 2 "certify refuses an output path that is a FIFO before its work" \
    "$tool" certify $cb $cs --digits 30 -o "$tmp/fifo"
if grep -q "statement" "$tmp/out"; then
    fail "certify worked before refusing the FIFO"
else pass "certify refused the FIFO before its work"; fi

# a box of free values: every statement for every point of it
cr="K13=1/3,K23=0,K33=1/5,J11=1/7,J13=0,J23=0,J33=1/3,f=1/2,h=2"
expect_status 0 "certify a narrow box around the A = B point" \
    "$tool" certify $cb --set "K11=[0.49,0.51],$cr" --digits 30 -o "$tmp/box.json"
expect_text "for every point of the box K11 in [49/100, 51/100]" "the box is named"
expect_text "6. the residual of the Euler equations of (1) lies in balls containing 0 at the sample points of the orbit: proven" \
    "all six statements proven over the narrow box"
expect_status 0 "recheck the box certificate" "$tool" recheck "$tmp/box.json"
expect_text "box (1 intervals)" "recheck reads the box"
expect_status 0 "certify the degenerate interval K11=[1/2,1/2]" \
    "$tool" certify $cb --set "K11=[1/2,1/2],$cr" --digits 30 -o "$tmp/deg.json"
if [ "$(grep -E '"(status|box)"|^    "[A-Za-z0-9]+": "' "$tmp/deg.json" | grep -v '"set"')" = \
     "$(grep -E '"(status|box)"|^    "[A-Za-z0-9]+": "' "$tmp/c30.json" | grep -v '"set"')" ]; then
    pass "[1/2,1/2] gives the point's statuses, point and no box"
else fail "[1/2,1/2] differs from the point 1/2"; fi
expect_status 3 "a box too wide for statement 5 is not proven" \
    "$tool" certify $cb --set "K11=[0.2,0.8],$cr" --digits 30 -o "$tmp/wide.json"
expect_text "not proven: the ball of m does not exclude 0 at 129 bits over the box; split the box" \
    "the wide box says to split it"
expect_status 3 "a box where 2D(U + h) may vanish on the orbit is not proven" \
    "$tool" certify $cb --digits 30 -o "$tmp/wideh.json" --set \
    "K11=[0.49,0.51],K13=[-1,1],K23=0,K33=1/5,J11=1/7,J13=0,J23=0,J33=1/3,f=1/2,h=[-5,5]"
expect_text "not proven: 2D(U + h) is not shown not identically zero on the orbit over the box" \
    "the box names the orbit condition"
expect_status 1 "a box on an equilibria branch is refused" \
    "$tool" certify --fix A=1,B=5/4,C=17/10 --ansatz 'gamma3 = 1/3' \
    --branch 75ad6fbdbf4bfebd --digits 30 -o "$tmp/eqbox.json" \
    --set "K33=[0.49,0.51],J33=1/3,f=1/5,h=1/7"
expect_text "disproven: 2D(U + h) vanishes identically on the orbit at the midpoint of the box (exact)" \
    "the equilibria box names statement 3's orbit condition"
expect_no_file "$tmp/eqbox.json" "a refused box leaves no file"
zb="--fix A=1,B=1,C=17/10 --ansatz gamma3=0 --branch 3caf75c9d89a052a"
zs="s1=13/32,s2=-13/32,k3=1/4,K23=-1/32,K33=-1/8,J11=-1/16,J12=31/32,J22=9/16,J33=-27/32,f=-25/32,h=-1/16"
expect_status 1 "statement 3 refuses a degenerate point (K13 = 0)" \
    "$tool" certify $zb --set "K13=0,$zs" --digits 30 -o "$tmp/deg3.json"
expect_text "refused: statement 3 (every nonzero condition of the branch and the system is nonzero at the point) is disproven: the branch condition K13 != 0 vanishes at the point (exact)" \
    "the degenerate point names statement 3 and K13 != 0"
expect_no_file "$tmp/deg3.json" "a degenerate point leaves no file"
expect_status 3 "a box so wide that a condition's ball contains 0" \
    "$tool" certify $zb --set "K13=[-1,3],$zs" --digits 30
expect_text "not proven: the ball of the branch condition K13 != 0 over the box contains 0 (at the midpoint it is nonzero); split the box" \
    "the wide box names the condition"
expect_status 3 "a box straddling the degenerate value K13 = 0" \
    "$tool" certify $zb --set "K13=[-1/1000,1/500],$zs" --digits 30
expect_text "3. every nonzero condition of the branch and the system is nonzero at the point: not proven" \
    "the straddling box is not proven"
expect_status 3 "a box of K13 away from 0 (statement 4: gamma2-odd there)" \
    "$tool" certify $zb --set "K13=[1/2,1],$zs" --digits 30
expect_text "3. every nonzero condition of the branch and the system is nonzero at the point: proven" \
    "the box K13 in [1/2, 1] proves statement 3"
expect_status 2 "a malformed interval is refused" \
    "$tool" certify $cb --set "K11=[0.49,0.51,$cr" --digits 30 -o "$tmp/mal.json"
expect_text "--set, column 5: unbalanced '['" "the malformed interval is named"
expect_status 2 "an empty interval is refused" \
    "$tool" certify $cb --set "K11=[0.51,0.49],$cr" --digits 30 -o "$tmp/mal.json"
expect_text "the interval of K11 is empty" "the empty interval is named"
expect_no_file "$tmp/mal.json" "a malformed interval leaves no file"
sed 's/"hi": "51\/100"/"hi": "13\/25"/' "$tmp/box.json" >"$tmp/box1.json"
expect_status 1 "recheck fails a box certificate with an end changed" \
    "$tool" recheck "$tmp/box1.json"
expect_text "box: K11 is not [49/100, 51/100]" "the changed end is named"
sed '/"name": "T"/s/"mid": "3\./"mid": "4./' "$tmp/box.json" >"$tmp/box2.json"
expect_status 1 "recheck fails a box certificate with T changed" \
    "$tool" recheck "$tmp/box2.json"
expect_text "statement 5, 'T'" "the changed T of the box is named"

# sweeps: one certificate per line
sweepargs="--fix A=1,B=1,C=17/10 --ansatz gamma3=1/3 --branch 4bcc03c18ef06ea0 --digits 30 --set K13=1/3,K23=0,K33=1/5,J11=1/7,J13=0,J23=0,J33=1/3,h=2"
expect_status 0 "certify a grid sweep" "$tool" certify $sweepargs \
    --grid K11=0:1:4,f=1/4:1:3 -o "$tmp/sweep.jsonl"
if [ "$(wc -l < "$tmp/sweep.jsonl")" -eq 12 ]; then pass "sweep: 12 certificates"
else fail "sweep: $(wc -l < "$tmp/sweep.jsonl") lines, expected 12"; fi
if [ "$(grep -c '"status": "proven"' "$tmp/sweep.jsonl")" -eq 12 ]; then
    pass "sweep: every line is a certificate"; else fail "sweep: bad lines"; fi
: > "$tmp/shards.jsonl"
for i in 1 2 3; do
    "$tool" certify $sweepargs --grid K11=0:1:4,f=1/4:1:3 --shard $i/3 \
        >> "$tmp/shards.jsonl" 2>/dev/null
done
if [ "$(grep -o '"set": "[^"]*"' "$tmp/shards.jsonl" | sort | md5sum)" = \
     "$(grep -o '"set": "[^"]*"' "$tmp/sweep.jsonl" | sort | md5sum)" ]; then
    pass "sweep: three shards give the same certificates"
else fail "sweep: the shards differ from the whole"; fi
expect_status 0 "certify a sweep from a points file" "$tool" certify \
    $sweepargs --points tests/data/sweep-points.txt
expect_status 2 "a bad points file" "$tool" certify $sweepargs \
    --points tests/data/bad/sweep-points.txt -o "$tmp/never.jsonl"
expect_text "sweep-points.txt:2: expected NAME=VALUE" "bad points file: line named"
expect_no_file "$tmp/never.jsonl" "a failed sweep writes no output"
printf 'K11=[0.49,0.51],f=1/2\n' >"$tmp/boxpoints.txt"
expect_status 0 "a points file with a box" "$tool" certify $sweepargs \
    --points "$tmp/boxpoints.txt" -o "$tmp/boxsweep.jsonl"
if grep -q '"box": {     "K11": {"lo": "49/100", "hi": "51/100"}' "$tmp/boxsweep.jsonl"; then
    pass "sweep: the box is in the certificate"; else fail "sweep: no box"; fi
expect_status 2 "a bad shard" "$tool" certify $sweepargs --grid K11=0:1:2,f=1:1:1 --shard 4/3

# ------------------------------------------------------------------
# emit: standalone C of the certified motion's time solution (src/emit*.c)
cc=${CC:-cc}
ccflags="-std=c99 -Wall -Wextra -Werror -pedantic -O2 -DSOLUTION_MAIN"
expect_status 0 "emit the 30-digit certificate as C (double)" \
    "$tool" emit "$tmp/c30.json" -o "$tmp/sol.c"
expect_text "emit $tmp/c30.json: $tmp/sol.c (double" "emit names what it wrote"
if grep -q "certificate:  $tmp/c30.json" "$tmp/sol.c" \
        && grep -q "system hash:  fnv1a64:93f5f2169fd09784" "$tmp/sol.c"; then
    pass "the emitted file names its certificate and system hash"
else fail "the emitted file does not name its certificate"; fi
expect_status 0 "the emitted double file compiles clean (C99, pedantic)" \
    $cc $ccflags "$tmp/sol.c" -o "$tmp/sol" -lm
expect_status 0 "the emitted program prints the state over a period" \
    "$tmp/sol" 0 3.1540359872034291 4
# t = 0 at the lower turning point g_lo = -sqrt(1 - c^2), gamma2 = 0 there
if awk 'NR == 1 && $2 + 0 == -0.94280904158206336 && $3 + 0 == 0 \
        && $4 + 0 == 0.33333333333333331 { ok = 1 } END { exit !ok }' \
        "$tmp/out" && [ "$(wc -l < "$tmp/out")" -eq 5 ]; then
    pass "the state at t = 0 is the lower turning point, 5 lines"
else fail "the emitted program's output"; head -n 2 "$tmp/out" | sed 's/^/    /'; fi
printf 'inf\nnan\n' | "$tmp/sol" - > "$tmp/out" 2>&1
if [ "$(grep -ci 'nan' "$tmp/out")" -eq 2 ]; then
    pass "the emitted state is NaN for a time that is not finite"
else fail "the emitted state for t = inf, nan"; fi
expect_status 0 "emit the 30-digit certificate as C (MPFR)" \
    "$tool" emit "$tmp/c30.json" -o "$tmp/solm.c" --precision mpfr
expect_status 0 "the emitted MPFR file compiles clean" \
    $cc $ccflags "$tmp/solm.c" -o "$tmp/solm" -lmpfr -lgmp -lm
expect_status 0 "the emitted MPFR program runs" "$tmp/solm" 0 1 2
expect_text "0 -9.428090415820633658677924828064" \
    "the MPFR state at t = 0 (gamma1 = g_lo to 31 digits)"
expect_status 2 "emit: a missing certificate" \
    "$tool" emit "$tmp/none.json" -o "$tmp/never.c"
expect_text "cannot read $tmp/none.json" "emit names the missing file"
expect_status 2 "emit: a malformed certificate" \
    "$tool" emit "$tmp/t3.json" -o "$tmp/never.c"
expect_text "t3.json: line" "emit names the malformed line"
expect_status 2 "emit: an unknown option" \
    "$tool" emit "$tmp/c30.json" -o "$tmp/never.c" --frobnicate
expect_status 2 "emit: an unknown precision" \
    "$tool" emit "$tmp/c30.json" -o "$tmp/never.c" --precision quad
"$tool" certify $cb $cs --digits 30 --prec 40 -o "$tmp/low.json" >/dev/null 2>&1
expect_status 1 "emit refuses a certificate whose statement 5 is not proven" \
    "$tool" emit "$tmp/low.json" -o "$tmp/never.c"
expect_text "refused: statement 5" "the refusal names statement 5"
awk '/"id": 5/ { f = 1 } f && /"status": "not proven"/ {
        sub(/"not proven"/, "\"proven\""); f = 0 } { print }' \
    "$tmp/low.json" > "$tmp/low5.json"
expect_status 1 "emit refuses a statement 5 claimed proven but not re-derived" \
    "$tool" emit "$tmp/low5.json" -o "$tmp/never.c"
expect_text "not proven when re-derived" "the re-derivation is what refuses"
if [ -e "$tmp/box.json" ]; then
    expect_status 1 "emit refuses a certificate of a box" \
        "$tool" emit "$tmp/box.json" -o "$tmp/never.c"
    expect_text "no single motion" "the box refusal says why"
fi
if [ -e "$tmp/never.c" ] || ls "$tmp"/never.c.tmp.* > /dev/null 2>&1; then
    fail "a refused emit left a file"
else pass "a refused emit leaves no file"; fi

# ------------------------------------------------------------------
# explore: a full run with a report, known solutions of data/known/
# (src/explore*.c, doc/explore.md, doc/known.md)
xset="A=1,B=1,C=17/10,s1=0,s2=0,k1=0,k2=0"
expect_status 0 "explore: heavy gyrostat, A = B, gamma3 = c, circulating" \
    "$tool" explore --ansatz 'gamma3 = c' --model heavy-gyrostat \
    --set "$xset" --circulating -o "$tmp/x.md" --latex "$tmp/x.tex"
expect_text "explore: gamma3 = c on heavy-gyrostat" "explore names its run"
cp "$tmp/x.md" "$tmp/out"
expect_text "| circulating (S^2 = lambda1 W) | 20 | 12 |" \
    "explore: the size of the circulating system"
expect_text "lagrange-precession: equal" "explore: the Lagrange match"
expect_text "lagrange-precession (data/known/lagrange-precession.txt," \
    "explore: the Lagrange file is compared"
expect_text "staude-symmetric: subfamily: the known family lies in" \
    "explore: Staude's rotations inside the S = 0 branch"
expect_text "bobylev-steklov (data/known/bobylev-steklov.txt): not compared: its ansatz is gamma3^2" \
    "explore: Bobylev-Steklov not compared, and why"
expect_text "6 proven" "explore: a certificate with statement 6 proven"
if [ "$(grep -c '^### Branch ' "$tmp/x.md")" -eq 10 ]; then
    pass "explore: every branch has its section"
else fail "explore: branch sections"; fi
# the LaTeX fragment: environments balanced and properly nested, braces
# balanced (pdflatex is not assumed)
if awk '{ line = $0; gsub(/\\[{}]/, "", line)
          nb += gsub(/{/, "{", line); nb -= gsub(/}/, "}", line)
          while (match(line, /\\(begin|end){[a-z*]+}/)) {
              t = substr(line, RSTART, RLENGTH); line = substr(line, RSTART + RLENGTH)
              e = t; sub(/.*{/, "", e); sub(/}/, "", e)
              if (t ~ /begin/) st[++d] = e
              else if (d == 0 || st[d--] != e) bad = 1 } }
        END { exit !(bad == 0 && d == 0 && nb == 0 && NR > 10) }' "$tmp/x.tex"
then pass "explore: the LaTeX fragment is balanced"
else fail "explore: the LaTeX fragment is unbalanced"; fi
if grep -q '\\begin{align\*}' "$tmp/x.tex" && grep -q '\\begin{tabular}' "$tmp/x.tex"
then pass "explore: the LaTeX has a table and align*"
else fail "explore: LaTeX table or align* missing"; fi
printf '\\begin{align*}\nx &= 1\n' > "$tmp/unbal.tex"
if awk '{ while (match($0, /\\(begin|end){[a-z*]+}/)) { t = substr($0, RSTART, RLENGTH)
          $0 = substr($0, RSTART + RLENGTH); if (t ~ /begin/) d++; else d-- } }
        END { exit d == 0 }' "$tmp/unbal.tex"
then pass "explore: the balance check sees an unbalanced fragment"
else fail "explore: the balance check is blind"; fi
expect_status 0 "explore: fluid model, A = B = 1, C = 17/10, gamma3 = 1/3" \
    "$tool" explore --ansatz 'gamma3 = 1/3' --set A=1,B=1,C=17/10
expect_text "| generic | 16 | 20 |" "explore: the size of the fluid system"
expect_text "1 proven; 2 proven; 3 proven; 4 proven; 5 proven; 6 proven" \
    "explore: the genuine branch certified"
expect_text "not compared: its ansatz is gamma3 = c0 + c1*gamma1" \
    "explore: the paper file needs its ansatz"
expect_status 0 "explore: fluid model, A = 1, B = 5/4, C = 17/10, gamma3 = c" \
    "$tool" explore --ansatz 'gamma3 = c' --set A=1,B=5/4,C=17/10
expect_text "| 94b59354b5606334 | generic | genuine | 12 | new | motion proven, 6 of 6 statements |" \
    "explore: the circle with A != B and 2D(U + h) odd in gamma2 certified in the plane's forms (6 of 6)"
expect_text "point 2 of seed 1 (s2, k2, K12, K23, J12, J23 set to 0 where free and no condition forbids it), free s1=1/32 s2=0 k3=-9/16 K13=1/16 K23=-1/32" \
    "explore: its second try sets s2, J12 to 0 but keeps K23 != 0, which its condition asks"
expect_status 0 "explore: fluid model, A = 1, B = 5/4, C = 17/10, gamma3^2 = a0 + a1*gamma1" \
    "$tool" explore --ansatz 'gamma3^2 = a0 + a1*gamma1' --set A=1,B=5/4,C=17/10
expect_text "| 4826102716aee3e7 | generic | genuine | 4 | new | motion proven, 6 of 6 statements |" \
    "explore: gamma3^2 = P with a1^2 = 53125/81648 certified at an algebraic point (6 of 6)"
expect_text "a1=~0.806634319950427" "explore: its point has a1 = ~sqrt(53125/81648)"
expect_status 0 "explore: the paper's family as gamma3 = c0 + c1*gamma1, c1 = 0" \
    "$tool" explore --ansatz 'gamma3 = c0 + c1*gamma1' \
    --set A=1,B=1,C=17/10,c1=0,c0=1/3 --normalise
expect_text "paper-symmetric: inside: the branch satisfies every relation" \
    "explore: the paper's symmetric family matched"
# refusals: exit 2, the reason, no file written
expect_status 2 "explore refuses a bad ansatz" \
    "$tool" explore --ansatz 'gamma3 = sin(gamma1)' -o "$tmp/never.md"
expect_text "column" "explore: the ansatz message names the column"
expect_status 2 "explore refuses a bad model file" \
    "$tool" explore --ansatz 'gamma3 = c' \
    --model tests/data/bad/zero-denominator.model -o "$tmp/never.md"
expect_text "zero-denominator.model:3:7:" "explore: file, line and column"
# the degree-1 ansatz on the paper's fluid model with A, B, C fixed: the
# whole run (about 30 s; not repeated under the sanitizers)
expect_status 0 "explore: degree-1 ansatz on the heavy gyrostat, A = 1, B = 5/4, C = 17/10" \
    "$tool" explore --model data/models/heavy-gyrostat.model --ansatz 'gamma3 = c0 + c1*gamma1' \
    --set A=1,B=5/4,C=17/10 -o "$tmp/hg1.md"
cp "$tmp/hg1.md" "$tmp/out"
expect_text "| 2d59c8d1fa68538b | generic | genuine | 2 | new | motion proven, 6 of 6 statements |" \
    "explore heavy d1: c0 of a quartic, c1 over Q(c0), certified at an algebraic point"
expect_text "| 0e5002a83fb80479 | generic | genuine | 1 | new | motion proven, 6 of 6 statements |" \
    "explore heavy d1: c1^2 = 50/153 certified at an algebraic point"
# an algebraic point: c1^2 = 5/9, c0^2 = 175/243 have no rational root
alg_args="--fix A=1,B=5/4,C=17/10 --ansatz gamma3=c0+c1*gamma1 --branch b8218aa7a6b93415 --digits 20"
alg_free="K13=-1/3,K22=1/2,K33=-1/4,J13=1/7,J33=1/2,h=1"
expect_status 0 "certify at an algebraic point (c0 = ~-0.85, c1 = ~0.75)" \
    "$tool" certify $alg_args --set "$alg_free,c0=~-0.85,c1=~0.75" -o "$tmp/alg.json"
if [ "$(grep -c ": proven$" "$tmp/out")" = 6 ]; then pass "algebraic point: all six statements proven"
else fail "algebraic point: all six statements proven"; fi
expect_text "T = [2.2120136181982186212" "algebraic point: the period"
expect_status 0 "recheck the algebraic certificate" "$tool" recheck "$tmp/alg.json"
expect_status 0 "the certificate states the root" grep -F '"c1": "the real root of c1^2 - 5/9 nearest 3/4"' "$tmp/alg.json"
expect_status 1 "emit refuses a certificate at an algebraic point" \
    "$tool" emit "$tmp/alg.json" -o "$tmp/alg_sol.c"
expect_text "refused: the certificate is at an algebraic point" "the emit refusal says why"
expect_no_file "$tmp/alg_sol.c" "a refused emit leaves no file"
expect_status 2 "certify refuses ~ on a free unknown" \
    "$tool" certify $alg_args --set "K13=~-0.3,K22=1/2,K33=-1/4,J13=1/7,J33=1/2,h=1,c0=~-0.85,c1=~0.75" -o "$tmp/algbad.json"
expect_text "K13 is not the unknown of a triangular relation" "the refusal names the unknown"
expect_status 2 "certify refuses a value halfway between two roots" \
    "$tool" certify $alg_args --set "$alg_free,c0=~-0.85,c1=~0" -o "$tmp/algbad.json"
expect_text "has no real root proven nearest the value given" "the refusal says no root is nearest"
expect_no_file "$tmp/algbad.json" "a refused algebraic point leaves no file"
case "$tool" in
*build-san*) ;;
*)
expect_status 1 "certify: a degenerate algebraic point of 5f8fd444027ac3a6" \
    "$tool" certify --fix A=1,B=5/4,C=17/10 --ansatz gamma3=c0+c1*gamma1 --branch 5f8fd444027ac3a6 --digits 20 \
    --set "s3=3/8,K22=3/8,K33=-7/8,J11=5/16,J33=-1/8,c0=~-0.4385196980129,c1=~-0.4458190662284" -o "$tmp/algdeg.json"
expect_text "vanishes at the algebraic point (exact" "the condition dividing the quartic in c0 over Q(c1) vanishes there (statement 3 disproven)"
expect_no_file "$tmp/algdeg.json" "a degenerate algebraic point leaves no file"
expect_status 0 "explore: the degree-1 fluid ansatz, A = 1, B = 5/4, C = 17/10" \
    "$tool" explore --ansatz 'gamma3 = c0 + c1*gamma1' --set A=1,B=5/4,C=17/10 \
    -o "$tmp/d1c.md"
cp "$tmp/d1c.md" "$tmp/out"
expect_text "| generic | 30 | 22 | 15 | 441 | 5877 |" "explore d1c: the size of the system"
expect_text "| 18 | complete |" "explore d1c: 18 branches, complete"
expect_text "| 63cb3ef63b138af0 | generic | genuine | 12 | new | motion proven, 6 of 6 statements |" \
    "explore d1c: the branch with 2D(U + h) odd in gamma2 certified (6 of 6)"
expect_text "| 7bccf46000cfd9bf | generic | genuine | 7 | new | motion proven, 6 of 6 statements |" \
    "explore d1c: the branch on a conic in (c0, c1) certified at a rational point of it (6 of 6)"
expect_text "| b8218aa7a6b93415 | generic | genuine | 6 | new | motion proven, 6 of 6 statements |" \
    "explore d1c: a branch with irrational c0, c1 certified at an algebraic point (6 of 6)"
expect_text "| d330383480936b04 | generic | genuine | 8 | new | motion proven, 6 of 6 statements |" \
    "explore d1c: c1^2 = 50/153 with 2D(U + h) odd in gamma2, at an algebraic point (6 of 6)"
if [ "$(grep -c "| genuine | .* | motion proven, 6 of 6 statements |" "$tmp/out")" = 7 ]
then pass "explore d1c: all six statements proven on each of the 7 genuine branches"
else fail "explore d1c: all six statements proven on each of the 7 genuine branches"; fi
expect_text "| 5f8fd444027ac3a6 | generic | non-physical | 5 | new | none |" \
    "explore d1c: 5f8fd444027ac3a6, all of whose real points are degenerate, has no real member"
expect_text "in c1, c0 alone, have 16 real solutions (every root isolated by Arb), and at each a nonzero condition in them vanishes" \
    "explore d1c: its 16 real points (c1, c0) lie where a condition of it vanishes (exact)"
if [ "$(grep -c "| genuine |" "$tmp/out")" = 7 ] \
   && [ "$(grep -c "direct route from (1): every equation vanishes on the whole branch" "$tmp/out")" = 18 ]
then pass "explore d1c: 7 genuine branches, all 18 on the direct route"
else fail "explore d1c: the genuine branches or the direct route"; fi
;;
esac
expect_status 0 "explore: gamma3^2 = a0 + a1*gamma1, circulating, A = 2C" \
    "$tool" explore --ansatz 'gamma3^2 = a0 + a1*gamma1' --model heavy-gyrostat \
    --set A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0 --circulating \
    -o "$tmp/bs.md"
cp "$tmp/bs.md" "$tmp/out"
expect_text "bobylev-steklov: equal" "explore: the whole Bobylev-Steklov family matched"
expect_text "bobylev-steklov-a0: equal" "explore: its members with a0 = 0 matched"
expect_text "bobylev-steklov-e3: equal" \
    "explore: Bobylev-Steklov stated in other axes, relabelled by its frame, matched"
expect_text "centre of mass on the third axis; relabelled from frame = e3, e2, -e1)" \
    "explore: the relabelled file says so"
expect_text "| circulating ((5) squared) | 27 | 5 |" \
    "explore: the size of (5) squared"
expect_text "motion proven, 6 of 6 statements" \
    "explore: the Bobylev-Steklov certificate: period and direct route proven too"
if [ "$(grep -c "motion proven, 6 of 6 statements" "$tmp/out")" -ge 2 ]
then pass "explore: the circulating Bobylev-Steklov family (a0 != 0) certified too"
else fail "explore: no certificate of the circulating Bobylev-Steklov branch"; fi
if [ "$(grep -c "direct route from (1) for a motion one way ((R0 + R2 G)^2 = R1^2 G): every equation vanishes on the whole branch" "$tmp/out")" = 2 ] \
   && [ "$(grep -c "direct route from (1): every equation vanishes on the whole branch" "$tmp/out")" = 2 ]
then pass "explore: every Bobylev-Steklov branch on the direct route (one way where circulating)"
else fail "explore: the direct route on the Bobylev-Steklov branches"; fi
# certify --circulating: a Bobylev-Steklov motion with a0 != 0, one way
expect_status 0 "certify --circulating (Bobylev-Steklov, a0 != 0)" \
    "$tool" certify --circulating --model data/models/heavy-gyrostat.model \
    --fix A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0 \
    --ansatz 'gamma3^2 = a0 + a1*gamma1' --branch adca71928888333b \
    --set f=1,a0=1/2,a1=1/4 --digits 30 -o "$tmp/circ.json"
expect_text "the motion one way has gamma1dot > 0 there" \
    "certify --circulating: the direction of the motion, from (1)"
expect_text "T = [4.72604714502407206894558554299375" \
    "certify --circulating: the period to 30 digits"
expect_status 0 "recheck a circulating certificate" "$tool" recheck "$tmp/circ.json"
expect_status 0 "emit a circulating certificate (a motion one way)" \
    "$tool" emit "$tmp/circ.json" -o "$tmp/circ.c"
if grep -q "sign(gamma2 gamma3 gamma1dot) = +1 throughout" "$tmp/circ.c"
then pass "the emitted file says the motion runs one way, and which"
else fail "the emitted circulating file does not state its direction"; fi
expect_status 0 "the emitted one-way program compiles clean (C99, pedantic)" \
    ${CC:-cc} -std=c99 -Wall -Wextra -Werror -pedantic -O2 -DSOLUTION_MAIN \
    "$tmp/circ.c" -o "$tmp/circ" -lm
# over 2T (T = 4.7260471450240721): gamma3^2 = 1/2 + gamma1/4, gamma3 > 0
# (one sheet), omega1 = -1/4 and omega2 = 0 (Bobylev-Steklov), gamma2 of
# both signs
expect_status 0 "the emitted one-way program runs over 2T" \
    "$tmp/circ" 0 9.452094290048144 24
if awk '{ d = $4 * $4 - 0.5 - $2 / 4; if (d < 0) d = -d; if (d > w) w = d
          e = $5 + 0.25; if (e < 0) e = -e; if (e > w) w = e
          e = $6; if (e < 0) e = -e; if (e > w) w = e
          if ($4 <= 0) z = 1; if ($3 > 0.1) p = 1; if ($3 < -0.1) n = 1 }
        END { exit !(NR == 25 && w < 1e-14 && !z && p && n) }' "$tmp/out"; then
    pass "the emitted one-way state: gamma3^2 = P, gamma3 > 0, omega = (-1/4, 0, .)"
else fail "the emitted one-way state"
    head -n 3 "$tmp/out" | sed 's/^/    /'; fi
sed 's/"case": "circulating"/"case": "generic"/' "$tmp/circ.json" >"$tmp/circ-bad.json"
expect_status 2 "recheck: an unknown case" "$tool" recheck "$tmp/circ-bad.json"
expect_text "case must be" "recheck: the case named"
grep -v '"case": "circulating"' "$tmp/circ.json" | sed 's/"prec": null,/"prec": null/' \
    >"$tmp/circ-gen.json"
expect_status 2 "recheck: a circulating certificate read as generic fails" \
    "$tool" recheck "$tmp/circ-gen.json"
# a branch with a triangular relation (s1 = 1 given: f^2 = -(a1/2)(2h +
# a1)^2): certified where the values solve it, refused where they do not
expect_status 0 "certify a point of a triangular branch (f = 3/4, h = 1, a1 = -1/2)" \
    "$tool" certify --circulating --model data/models/heavy-gyrostat.model \
    --fix A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0,s1=1 \
    --ansatz 'gamma3^2 = a0 + a1*gamma1' --branch 263562351b579a8c \
    --set f=3/4,h=1,a1=-1/2 --digits 30 -o "$tmp/tri.json"
expect_status 0 "recheck the triangular branch's certificate" "$tool" recheck "$tmp/tri.json"
rm -f "$tmp/tri2.json"
expect_status 2 "certify refuses values off the triangular relation" \
    "$tool" certify --circulating --model data/models/heavy-gyrostat.model \
    --fix A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0,s1=1 \
    --ansatz 'gamma3^2 = a0 + a1*gamma1' --branch 263562351b579a8c \
    --set f=1,h=1,a1=-1/2 --digits 30 -o "$tmp/tri2.json"
expect_text "its triangular relation in f is 7/16 there, not 0" \
    "certify: the triangular relation named, with its value"
expect_no_file "$tmp/tri2.json" "certify: no file for values off the branch"
# Lagrange's regular precession: the circle's circulating case (S form)
expect_status 0 "certify --circulating: Lagrange's precession (the circle)" \
    "$tool" certify --circulating --model data/models/heavy-gyrostat.model \
    --fix A=1,B=1,C=17/10,s1=0,s2=0,k1=0,k2=0 --branch 56b2e3d880d27690 \
    --set k3=1/2,f=1,c=1/3,r0=1 --digits 30 -o "$tmp/lag.json"
expect_text "T = [9.49459113084915289846487778057" \
    "Lagrange's precession: the period to 30 digits"
expect_status 0 "recheck the certificate of Lagrange's precession" \
    "$tool" recheck "$tmp/lag.json"
expect_status 0 "a sweep of Lagrange's precession (--circulating --grid)" \
    "$tool" certify --circulating --model data/models/heavy-gyrostat.model \
    --fix A=1,B=1,C=17/10,s1=0,s2=0,k1=0,k2=0 --branch 56b2e3d880d27690 \
    --set k3=1/2,c=1/3 --grid f=1:2:2,r0=-1:1:2 --digits 20 -o "$tmp/lag.jsonl"
if [ "$(grep -c '"case": "circulating"' "$tmp/lag.jsonl")" = 4 ]
then pass "the sweep's 4 certificates are of the circulating system"
else fail "the circulating sweep's certificates"; fi
expect_status 0 "emit Lagrange's precession" "$tool" emit "$tmp/lag.json" -o "$tmp/lag.c"
expect_status 0 "the emitted precession compiles clean (C99, pedantic)" \
    ${CC:-cc} -std=c99 -Wall -Wextra -Werror -pedantic -O2 -DSOLUTION_MAIN \
    "$tmp/lag.c" -o "$tmp/lag" -lm
expect_status 0 "the emitted precession runs over 2T" \
    "$tmp/lag" 0 18.989182261698306 24
# gamma3 = 1/3 and omega3 constant, gamma1^2 + gamma2^2 = 8/9
if awk 'NR == 1 { r = $7 }
        { d = $4 - 1 / 3; if (d < 0) d = -d; if (d > w) w = d
          d = $7 - r; if (d < 0) d = -d; if (d > w) w = d
          d = $2 * $2 + $3 * $3 - 8 / 9; if (d < 0) d = -d; if (d > w) w = d }
        END { exit !(NR == 25 && w < 1e-15) }' "$tmp/out"; then
    pass "the emitted precession: gamma3 = 1/3, omega3 constant, on the circle"
else fail "the emitted precession"
    head -n 3 "$tmp/out" | sed 's/^/    /'; fi
expect_status 2 "explore refuses --normalise without A = B" \
    "$tool" explore --ansatz 'gamma3 = c' --normalise
expect_status 2 "explore without --ansatz" "$tool" explore
expect_status 2 "explore: an unknown option" \
    "$tool" explore --ansatz 'gamma3 = c' --frobnicate
expect_status 2 "explore: a bad --set" \
    "$tool" explore --ansatz 'gamma3 = c' --set A=1/0 -o "$tmp/never.md"
expect_status 2 "explore: an unwritable report" \
    "$tool" explore --ansatz 'gamma3 = 1/3' --set A=1,B=1,C=17/10 \
    -o "$tmp/nodir/r.md"
if [ -e "$tmp/never.md" ] || ls "$tmp"/never.md.tmp.* "$tmp"/nodir > /dev/null 2>&1
then fail "a refused explore left a file"
else pass "a refused explore leaves no file"; fi

# ------------------------------------------------------------------
# a time limit on the solver: the run stops between steps, reports
# itself INCOMPLETE with its unsolved branches OPEN (neither checked nor
# classified), and exits 1
tset="A=1,B=5/4,C=17/10"
expect_status 1 "solve --time-limit 0.3: incomplete, exit 1" \
    "$tool" solve --ansatz 'gamma3 = c0 + c1*gamma1' --set "$tset" \
    --time-limit 0.3 --no-direct --samples 1
expect_text "INCOMPLETE (time limit)" "solve --time-limit names the limit"
expect_text "OPEN (the solver stopped before it was solved)" \
    "solve --time-limit lists the unsolved branches"
# (the closed branches are classified; which of them close within the
# limit depends on the machine, so only the open ones' blocks are read)
if [ "$(grep -c ': OPEN' "$tmp/out")" -ge 1 ] \
   && awk '/^branch / { open = /: OPEN/ }
           open && /sample|motion|back-substitution|direct route/ { bad = 1 }
           END { exit bad }' "$tmp/out"
then pass "solve --time-limit: no open branch checked or classified"
else fail "solve --time-limit: an open branch was checked or classified"; fi
expect_status 2 "solve --time-limit 0 is refused" \
    "$tool" solve --ansatz 'gamma3 = c' --time-limit 0
expect_text "--time-limit: '0' is not a number of seconds" \
    "solve --time-limit 0: the reason"
for bad in 0 65 two ''; do
    expect_status 2 "ORBITAL_THREADS='$bad' is refused" \
        env ORBITAL_THREADS="$bad" "$tool" solve --ansatz 'gamma3 = c'
    expect_text "ORBITAL_THREADS: '$bad' is not an integer from 1 to 64" \
        "ORBITAL_THREADS='$bad': the reason"
done
expect_status 0 "ORBITAL_THREADS=1: one worker" \
    env ORBITAL_THREADS=1 "$tool" solve --ansatz 'gamma3 = 1/3' \
    --set A=1,B=1,C=17/10
rm -f "$tmp/tl.md"
expect_status 1 "explore --time-limit 0.3: incomplete, exit 1" \
    "$tool" explore --ansatz 'gamma3 = c0 + c1*gamma1' --set "$tset" \
    --time-limit 0.3 --samples 1 -o "$tmp/tl.md"
if grep -qF "INCOMPLETE (time limit)" "$tmp/tl.md" \
   && grep -qF "OPEN (not solved)" "$tmp/tl.md" \
   && grep -qF "OPEN (not solved: the run is incomplete" "$tmp/tl.md"
then pass "explore --time-limit: the report shows the open branches"
else fail "explore --time-limit: the report lacks the open branches"; fi

# ------------------------------------------------------------------
# the main job (make run) end to end, in a scratch directory with data/
abstool=$(cd "$(dirname "$tool")" && pwd)/$(basename "$tool")
mkdir -p "$tmp/job" && ln -s "$(pwd)/data" "$tmp/job/data"
expect_status 0 "the main job, orbital run, on the paper's case" \
    sh -c "cd '$tmp/job' && '$abstool' run"
expect_text "All results as expected." "the main job: every result as expected"
expect_text "all six statements proven at 30 digits" "the main job certifies its point"
expect_text "ulps of the Arb reference" "the main job runs the emitted C"
for f in comparison.md certificate.json solution.c; do
    if [ -s "$tmp/job/out/$f" ]; then pass "the main job wrote out/$f"
    else fail "the main job did not write out/$f"; fi
done

echo "pipeline: $((n - fails)) of $n checks pass"
[ "$fails" -eq 0 ]
