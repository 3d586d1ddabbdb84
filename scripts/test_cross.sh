#!/usr/bin/env bash
# make test-cross: the C models and the driver built for other CPUs and run there under qemu-user.
#   - arm-linux-gnueabihf, aarch64-linux-gnu, riscv64-linux-gnu (Debian's cross compilers): the
#     portable unit tests (cmake/cross.cmake) under qemu, and model_digest, whose lines must equal
#     the build machine's (the models are integer and soft floating point: the same bits anywhere);
#   - arm-none-eabi (Cortex-M4, no FPU): the driver and the fixed-point models as one archive, and a
#     program linked against it with newlib's stubs and without libm. The archive must not call the
#     soft floating point (__aeabi_d*, __aeabi_f*) or any libm function.
# usage: scripts/test_cross.sh [BUILD_DIR] [JOBS]   (BUILD_DIR default build)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=$(realpath -m "${1:-$top/build}")
jobs=${2:-$(nproc)}
cd "$top"
fails=0
mkdir -p "$build/cross"
pass() { echo "PASS $1"; }
fail() { echo "FAIL $1"; fails=$((fails + 1)); }

# the build machine's digest
native=$build/cross/native
cmake -S . -B "$native" -G Ninja -DCMAKE_BUILD_TYPE=Release -DKH_WITH_RTL=OFF > "$native.log" 2>&1 ||
    { cat "$native.log"; exit 1; }
cmake --build "$native" -j "$jobs" --target model_digest >> "$native.log" 2>&1 || { cat "$native.log"; exit 1; }
"$native/bin/model_digest" > "$build/cross/digest.native"
echo "native ($(uname -m)): $(wc -l < "$build/cross/digest.native") model digests"

for spec in "arm-linux-gnueabihf arm" "aarch64-linux-gnu aarch64" "riscv64-linux-gnu riscv64"; do
    set -- $spec
    t=$1 q=qemu-$2
    d=$build/cross/$t
    echo "== $t: $($t-gcc --version | head -1); tests under $($q --version | head -1)"
    if ! cmake -S . -B "$d" -G Ninja -DCMAKE_BUILD_TYPE=Release -DKH_CROSS=ON \
            -DCMAKE_TOOLCHAIN_FILE="$top/cmake/toolchains/$t.cmake" > "$d.log" 2>&1 ||
        ! cmake --build "$d" -j "$jobs" >> "$d.log" 2>&1; then
        tail -30 "$d.log"
        fail "$t: build"
        continue
    fi
    file "$d/bin/test_driver" | grep -q "$(case $2 in arm) echo ARM,;; aarch64) echo aarch64;; riscv64) echo RISC-V;; esac)" &&
        pass "$t: the test programs are $t executables" || fail "$t: not a $t executable"
    if (cd "$d" && ctest --output-on-failure -j "$jobs" > "$d.ctest.log" 2>&1); then
        pass "$t: $(grep -o '[0-9]*% tests passed.*' "$d.ctest.log" | head -1) under $q"
    else
        tail -40 "$d.ctest.log"
        fail "$t: unit tests under $q"
    fi
    if $q -L "/usr/$t" "$d/bin/model_digest" > "$build/cross/digest.$t" &&
        diff -u "$build/cross/digest.native" "$build/cross/digest.$t"; then
        pass "$t: model_digest under $q equals the build machine's ($(wc -l < "$build/cross/digest.$t") cores)"
    else
        fail "$t: model_digest differs from the build machine's"
    fi
done

t=arm-none-eabi
d=$build/cross/$t
echo "== $t (Cortex-M4, soft float): $($t-gcc --version | head -1)"
if cmake -S . -B "$d" -G Ninja -DCMAKE_BUILD_TYPE=MinSizeRel -DKH_CROSS=ON \
        -DCMAKE_TOOLCHAIN_FILE="$top/cmake/toolchains/$t.cmake" > "$d.log" 2>&1 &&
    cmake --build "$d" -j "$jobs" --target model_digest_m4 >> "$d.log" 2>&1; then
    lib=$(find "$d" -name libkh_baremetal.a | head -1)
    elf=$d/bin/model_digest_m4
    pass "$t: $(basename "$lib") ($(stat -c %s "$lib") bytes) built; model_digest_m4 linked with nosys.specs and without -lm"
    grep -q -- '-lm\b' "$d/build.ninja" && fail "$t: -lm on a link line" || true
    floats=$($t-nm -u "$lib" | grep -E '__aeabi_[df]|__(add|sub|mul|div)[sd]f3|\b(sin|cos|tan|atan2?|sqrt|floor|ceil|round|ldexp|frexp|pow|exp|log)f?$' || true)
    [ -z "$floats" ] && pass "$t: the archive calls no floating point and no libm function" ||
        fail "$t: floating point in the fixed-point archive: $floats"
    file "$elf" | grep -q 'ARM' && pass "$t: $(file -b "$elf" | cut -d, -f1-3)" || fail "$t: not an ARM executable"
else
    tail -30 "$d.log"
    fail "$t: build"
fi

[ $fails -eq 0 ] && echo "test-cross: all passed" || { echo "test-cross: $fails failed"; exit 1; }
