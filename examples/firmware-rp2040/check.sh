#!/usr/bin/env bash
# The README's "In firmware" section on a real board: checks that this folder's Cargo.toml
# dependencies, build.rs and src/main.rs are the README's blocks line for line (each block
# follows a `<!-- examples/firmware-rp2040/FILE -->` line), builds the RP2040 firmware
# (rp2040-hal, ws2812-pio) from its lock file, and fails if the image takes more than
# FLASH_LIMIT bytes of flash or links soft-float, f64, panic-formatting or loader code. QEMU has
# no RP2040, so nothing runs:
#
#   bash examples/firmware-rp2040/check.sh
#
# Needs rustup (the target thumbv6m-none-eabi and llvm-tools are added here).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

readonly TARGET=thumbv6m-none-eabi
readonly NAME=spotlight-firmware-rp2040
readonly README=../../README.md
# The flash the image may take (boot2, vector table, text, rodata, data): 24 KiB, of the
# board's 2 MiB: lit by rows (`Rig::pixels_runs`), it links the row path beside the per-point
# kernel and precise's rows; the limit catches a float or formatting library creeping in.
FLASH_LIMIT=24576
export CARGO_TERM_COLOR=never
# The build, the symbol and size checks and the record in benches/mcu/firmware.csv.
source ../firmware.sh
# Nor does it keep core::fmt (a panic that formats, a Debug or Display impl).
readonly FORBIDDEN_RE="$FMT_RE"

failed=0

# block FILE: the README's fenced block after the line `<!-- examples/firmware-rp2040/FILE -->`.
block() {
    awk -v mark="<!-- examples/firmware-rp2040/$1 -->" '
        $0 == mark { found = 1; next }
        found == 1 && /^```/ { found = 2; next }
        found == 2 && /^```/ { exit }
        found == 2 { print }' "$README"
}
# compare FILE TEXT: fails the check unless TEXT (the README's) is FILE's text.
compare() {
    local file=$1 readme=$2
    if [[ -z "$readme" ]]; then
        echo "$NAME: README.md has no block marked <!-- examples/firmware-rp2040/$file -->" >&2
        failed=1
    elif ! diff -u --label "README.md ($file)" <(printf '%s\n' "$readme") --label "$file" "$3"; then
        echo "$NAME: README.md's $file differs from examples/firmware-rp2040/$file" >&2
        failed=1
    fi
}
# The Cargo.toml block is the manifest's [dependencies] and [build-dependencies] tables.
compare Cargo.toml "$(block Cargo.toml)" \
    <(awk '/^\[dependencies\]$/ { on = 1 } /^\[/ && !/^\[(build-)?dependencies\]$/ { on = 0 }
        on { line[++n] = $0; if ($0 != "") last = n }
        END { for (i = 1; i <= last; i++) print line[i] }' Cargo.toml)
compare build.rs "$(block build.rs)" build.rs
compare src/main.rs "$(block src/main.rs)" src/main.rs
((failed == 0)) || exit 1
echo "$NAME: README.md's Cargo.toml dependencies, build.rs and src/main.rs are this folder's"

firmware_tools
firmware_build
firmware_check
firmware_record
echo "$NAME: no soft-float, f64, panic-formatting or loader symbol; .text $TEXT bytes, flash $FLASH bytes (limit $FLASH_LIMIT)"
