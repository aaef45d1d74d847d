#!/usr/bin/env bash
# Runs the LED-strip firmware on a Cortex-M4F under QEMU (-M mps2-an386) and checks that its
# 32 pixels match, level for level, what the host checker computes for the same strip from the
# same scene file, that it links no loader, f64 or soft-float code, and that it fits in 16 KiB
# of flash:
#
#   bash examples/firmware-strip/run.sh
#
# Prints the image's .text and flash (vector table + text + rodata + data) in bytes and writes
# them into benches/mcu/firmware.csv, which README.md's figures are checked against. The
# building, running, checking and recording is examples/firmware.sh's.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

readonly TARGET=thumbv7em-none-eabihf
readonly NAME=spotlight-firmware-strip
readonly MACHINE=mps2-an386
readonly ROOT=../..
source ../firmware.sh

firmware_tools
firmware_build
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
firmware_run "$work/firmware.csv"

(cd "$ROOT" && cargo run --quiet --locked --release -p spotlight-cli -- \
    strip examples/scenes/stage.wrl -4,0,0 0.25,0,0 32) >"$work/host.csv"

if ! diff -u --label host "$work/host.csv" --label firmware "$work/firmware.csv"; then
    echo "firmware strip: the firmware differs from the host rig" >&2
    exit 1
fi
firmware_check
firmware_record
pixels=$(($(wc -l <"$work/firmware.csv") - 1))
echo "firmware strip: $pixels pixels match the host rig (.text $TEXT bytes, flash $FLASH bytes)"
