#!/usr/bin/env bash
# Runs the LED-strip firmware on a Cortex-M4F under QEMU (-M mps2-an386) and checks that its
# 32 pixels match, level for level, what the host checker computes for the same strip:
#
#   bash examples/firmware-strip/run.sh
#
# The firmware logs with defmt over semihosting; defmt-print decodes the log to CSV. Needs
# rustup (the target thumbv7em-none-eabihf is added here), qemu-system-arm (installed here when
# CI=true; otherwise apt-get install qemu-system-arm) and defmt-print (installed here with
# `cargo install` when missing).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

readonly TARGET=thumbv7em-none-eabihf
readonly NAME=spotlight-firmware-strip
readonly ROOT=../..
# RUSTFLAGS would replace the flags in .cargo/config.toml (the linker scripts among them).
unset RUSTFLAGS CARGO_ENCODED_RUSTFLAGS CARGO_BUILD_TARGET CARGO_BUILD_RUSTFLAGS
# The firmware's own target folder, whatever the caller's CARGO_TARGET_DIR says; the caller's
# is kept for the host checker.
readonly FIRMWARE_TARGET_DIR="$PWD/target"

if ! rustup target list --installed | grep -qx "$TARGET"; then
    rustup target add "$TARGET"
fi

if ! command -v qemu-system-arm >/dev/null; then
    if [[ "${CI:-}" == true ]]; then
        sudo=()
        [[ $(id -u) -eq 0 ]] || sudo=(sudo)
        "${sudo[@]}" apt-get update
        "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y qemu-system-arm
    else
        echo "needs qemu-system-arm (apt-get install qemu-system-arm)" >&2
        exit 1
    fi
fi

if ! command -v defmt-print >/dev/null; then
    cargo install defmt-print --locked
    # cargo installs into $CARGO_HOME/bin, which may not be on PATH.
    command -v defmt-print >/dev/null || export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
fi

CARGO_TARGET_DIR="$FIRMWARE_TARGET_DIR" cargo build --quiet --locked --release
elf="$FIRMWARE_TARGET_DIR/$TARGET/release/$NAME"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# QEMU's stdout is the firmware's semihosting stdout: the binary defmt stream.
status=0
timeout 120 qemu-system-arm -M mps2-an386 -nographic -semihosting-config enable=on,target=native \
    -kernel "$elf" </dev/null | defmt-print -e "$elf" --log-format "{s}" >"$work/firmware.csv" \
    || status=$?
if [[ $status -ne 0 ]]; then
    cat "$work/firmware.csv" >&2
    echo "firmware strip: the firmware run failed (exit $status)" >&2
    exit 1
fi

(cd "$ROOT" && cargo run --quiet --locked --release --example scene -- \
    examples/scenes/stage.wrl --strip -4,0,0 0.25,0,0 32) >"$work/host.csv"

if ! diff -u --label host "$work/host.csv" --label firmware "$work/firmware.csv"; then
    echo "firmware strip: the firmware differs from the host rig" >&2
    exit 1
fi

pixels=$(($(wc -l <"$work/firmware.csv") - 1))
host=$(rustc -vV | sed -n 's/^host: //p')
size="$(rustc --print sysroot)/lib/rustlib/$host/bin/llvm-size"
command -v "$size" >/dev/null || size=$(command -v llvm-size || command -v rust-size || true)
text=""
if [[ -n "$size" ]]; then
    text=$("$size" "$elf" | awk 'NR == 2 { print $1 }')
fi
echo "firmware strip: $pixels pixels match the host rig${text:+ (.text $text bytes)}"
