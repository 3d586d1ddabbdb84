#!/usr/bin/env bash
# make fuzz: build the libFuzzer targets of tests/fuzz (clang, ASan + UBSan, build/fuzz) and run
# each for FUZZ_TIME seconds. A crash, a sanitizer report, an abort (a broken invariant), a hang of
# more than 10 s or more than 2 GB counts as a finding: the input is written to
# build/fuzz/findings/<target>/ and the script fails.
# usage: scripts/fuzz.sh BUILD_DIR SECONDS_PER_TARGET [TARGET ...]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$1" && pwd)/fuzz
secs=$2
shift 2
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_csv fuzz_robot fuzz_fp fuzz_models fuzz_driver)

CC=clang CXX=clang++ cmake -S "$top" -B "$build" -G Ninja -DKH_FUZZ=ON -DKH_WITH_RTL=OFF \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
cmake --build "$build" --target "${targets[@]}"

# seeds besides the committed corpus: the files the tests already use
declare -A extra=(
    [fuzz_robot]="$top/specs/robots $top/tests/robots/valid $top/tests/robots/invalid"
)
fails=0
for t in "${targets[@]}"; do
    work="$build/corpus/$t" found="$build/findings/$t"
    mkdir -p "$work" "$found"
    echo "fuzz: $t for $secs s"
    # shellcheck disable=SC2086
    if "$build/bin/$t" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="$found/" "$work" "$top/tests/fuzz/corpus/$t" ${extra[$t]:-} > "$build/$t.log" 2>&1; then
        grep -E "^stat::number_of_executed_units|^Done" "$build/$t.log" | tr '\n' ' '; echo
    else
        echo "fuzz: $t: FINDING (see $build/$t.log and $found/)"
        grep -E "ERROR|SUMMARY" "$build/$t.log" | head -5
        fails=$((fails + 1))
    fi
done
[ $fails -eq 0 ] || { echo "fuzz: $fails target(s) with findings"; exit 1; }
echo "fuzz: no findings"
