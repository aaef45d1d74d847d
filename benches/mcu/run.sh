#!/usr/bin/env bash
# Instructions per evaluation on a Cortex-M0 (QEMU -M microbit), exact: the firmware separates
# its regions with calls of `bench_marker`; QEMU's single-step execution trace logs every
# executed instruction, and this script counts them between marker hits.
#
#   bash benches/mcu/run.sh             # the table
#   bash benches/mcu/run.sh --profile   # and, per region, instructions per eval by function
#
# Needs qemu-system-arm (Debian: apt-get install qemu-system-arm) and the rustup target
# thumbv6m-none-eabi (added here). Prints a markdown table.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

readonly TARGET=thumbv6m-none-eabi
unset RUSTFLAGS CARGO_ENCODED_RUSTFLAGS CARGO_BUILD_TARGET
export CARGO_TARGET_DIR="$PWD/target"
rustup target add "$TARGET" >/dev/null 2>&1 || true
command -v qemu-system-arm >/dev/null || { echo "needs qemu-system-arm (apt-get install qemu-system-arm)" >&2; exit 1; }

cargo build --quiet --release
elf="$CARGO_TARGET_DIR/$TARGET/release/spotlight-mcu-bench"
host=$(rustc -vV | sed -n 's/^host: //p')
nm="$(rustc --print sysroot)/lib/rustlib/$host/bin/llvm-nm"
[[ -x "$nm" ]] || { rustup component add llvm-tools >/dev/null; }
marker=$("$nm" --demangle "$elf" | awk '/bench_marker/ { print $1; exit }')
[[ -n "$marker" ]] || { echo "no bench_marker in $elf" >&2; exit 1; }

trace=$(mktemp)
trap 'rm -f "$trace"' EXIT
timeout 600 qemu-system-arm -M microbit -nographic -semihosting-config enable=on,target=native \
    -kernel "$elf" -singlestep -d exec,nochain -D "$trace"

# Regions, in the firmware's order: the loop alone, then each tier over each scene.
echo "| tier | scene | M0 instructions/eval (loop excluded) |"
echo "|---|---|---|"
awk -v m="$marker" '
    { split($4, f, "/"); if (f[2] == m) region++; n[region]++ }
    END {
        split("fast,a fast,b precise,a precise,b", names, " ")
        base = n[1] / 256
        for (r = 2; r <= 5; r++) {
            split(names[r - 1], t, ",")
            printf "| %s | (%s) | %.0f |\n", t[1], t[2], n[r] / 256 - base
        }
    }' "$trace"

if [[ "${1:-}" == --profile ]]; then
    awk -v m="$marker" '
        { split($4, f, "/"); if (f[2] == m) region++; if (region >= 2 && region <= 5) c[region, $5]++ }
        END {
            split("fast,a fast,b precise,a precise,b", names, " ")
            for (k in c) { split(k, rk, SUBSEP); printf "%s (%s)\t%.0f\t%s\n", names[rk[1] - 1], rk[1], c[k] / 256, rk[2] }
        }' "$trace" | sort -t$'\t' -k2,2nr | awk -F'\t' '{ print $1 "  " $2 "  " $3 }' | sed 's/,/ scene /' | sort -s -k1,1
fi
