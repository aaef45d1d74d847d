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
# The flash the image may take (boot2, vector table, text, rodata, data): 20 KiB.
readonly FLASH_LIMIT=20480
# core::fmt's machinery: a panic that formats its message, or a Debug/Display impl kept.
readonly FMT_RE='core::fmt::|as core::fmt::(Debug|Display)>::fmt'

# RUSTFLAGS would replace the flags in .cargo/config.toml (the linker script among them).
unset RUSTFLAGS CARGO_ENCODED_RUSTFLAGS CARGO_BUILD_TARGET CARGO_BUILD_RUSTFLAGS
export CARGO_TARGET_DIR="$PWD/target"
export CARGO_TERM_COLOR=never

# FLOAT_RE
source ../../firmware-check/patterns.sh

# The patterns find what they are for: a check that cannot fail proves nothing.
for symbol in __aeabi_fadd __aeabi_dmul 'core::fmt::write' '<u32 as core::fmt::Display>::fmt' \
    'spotlight::scene::Scene::load'; do
    grep -qE "$FLOAT_RE|$FMT_RE|spotlight::scene::" <<<"$symbol" ||
        { echo "$NAME: the symbol patterns miss $symbol: the check itself is broken" >&2; exit 1; }
done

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

if command -v rustup >/dev/null 2>&1; then
    rustup target list --installed | grep -qx "$TARGET" || rustup target add "$TARGET"
    rustup component add llvm-tools >/dev/null 2>&1 || echo "warning: rustup component add llvm-tools failed" >&2
fi
host=$(rustc -vV | sed -n 's/^host: //p')
tools="$(rustc --print sysroot)/lib/rustlib/$host/bin"
SIZE="$tools/llvm-size"
NM="$tools/llvm-nm"
[[ -x "$SIZE" ]] || SIZE=$(command -v llvm-size) || { echo "needs llvm-size (rustup component add llvm-tools)" >&2; exit 1; }
[[ -x "$NM" ]] || NM=$(command -v llvm-nm) || { echo "needs llvm-nm (rustup component add llvm-tools)" >&2; exit 1; }

cargo build --quiet --locked --release
elf="$CARGO_TARGET_DIR/$TARGET/release/$NAME"

found=$("$NM" --demangle --defined-only "$elf" | cut -d' ' -f3- |
    grep -E "$FLOAT_RE|$FMT_RE|spotlight::scene::" | sort -u || true)
if [[ -n "$found" ]]; then
    echo "$NAME: links soft-float, f64, panic-formatting or loader code:" >&2
    sed 's/^/    /' <<<"$found" >&2
    exit 1
fi
read -r text flash < <("$SIZE" -A "$elf" | awk '
    $1 ~ /^\.(boot2|vector_table|text|rodata|data)$/ { flash += $2 }
    $1 == ".text" { text = $2 }
    END { print text, flash }')
if ((flash > FLASH_LIMIT)); then
    "$SIZE" -A "$elf" >&2
    echo "$NAME: $flash bytes of flash (boot2, vector table, text, rodata, data), more than $FLASH_LIMIT" >&2
    exit 1
fi
echo "$NAME: no soft-float, f64, panic-formatting or loader symbol; .text $text bytes, flash $flash bytes (limit $FLASH_LIMIT)"
