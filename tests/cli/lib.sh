# lib.sh - what the kinhls CLI test scripts share; sourced after K (the kinhls binary) is set.
# Makes the scratch directory T (removed on exit) and the check counter n.
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
n=0

pass() { n=$((n + 1)); echo "ok $n - $1"; }
fail() {
    n=$((n + 1))
    echo "FAIL $n - $1"
    [ -s "$T/out" ] && { echo "--- stdout"; head -20 "$T/out"; }
    [ -s "$T/err" ] && { echo "--- stderr"; head -20 "$T/err"; }
    exit 1
}
# run INPUT ARGS...: kinhls with INPUT on stdin; sets rc, $T/out, $T/err
run() {
    local input=$1
    shift
    printf '%s' "$input" | "$K" "$@" >"$T/out" 2>"$T/err"
    rc=$?
}
# field ROW COL: column COL (1-based) of output data row ROW (1-based, after the header)
field() { awk -F, -v r=$(($1 + 1)) -v c="$2" 'NR == r { print $c }' "$T/out"; }
rows() { echo $(($(wc -l <"$T/out") - 1)); }
# near A B TOL: |A - B| <= TOL
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }'; }
