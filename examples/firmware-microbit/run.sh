#!/usr/bin/env bash
# Runs the micro:bit firmware on a Cortex-M0 under QEMU (-M microbit) and checks that the bytes
# its 25 LEDs get through smart-leds match what the host checker computes (`--rgb8`) for the
# same map from the same scene file, in every frame of its sweep (one light re-aimed in fixed
# point each frame; the host re-aims its rig with `--aim` as the firmware logs it), that it links
# no loader, f64 or soft-float code, and that it fits in 20 KiB of flash:
#
#   bash examples/firmware-microbit/run.sh
#
# Prints the image's .text and flash (vector table + text + rodata + data) in bytes and writes
# them into benches/mcu/firmware.csv, which README.md's figures are checked against. The
# building, running, checking and recording is examples/firmware.sh's.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

readonly TARGET=thumbv6m-none-eabi
readonly NAME=spotlight-firmware-microbit
readonly MACHINE=microbit
readonly ROOT=../..
# 20 KiB, not firmware.sh's 16: lit by rows (`Rig::pixels_runs`), the firmware links the row
# path (the span planner and the row offsets) beside the per-point kernel, about 5 KB of .text
# on the M0; the stage's lights use every part of the model, so `Only` leaves nothing out.
FLASH_LIMIT=20480
source ../firmware.sh

firmware_tools
firmware_build
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
firmware_run "$work/firmware.csv"

# The host checker over the same map, with the unit and scale build.rs bakes it with.
host() {
    (cd "$ROOT" && cargo run --quiet --locked --release -p spotlight-cli -- map examples/scenes/stage.wrl \
        examples/firmware-microbit/leds.json --unit mm --scale 400 --rgb8 "$@")
}
# I16F16 bits as the exact decimal (bits / 2^16 has at most 16 fraction digits; awk's doubles
# hold it exactly).
decimal() { awk -v b="$1" 'BEGIN { printf "%.16f", b / 65536 }'; }
# Frame 0, the rig as baked; then each frame of the sweep: the firmware logs each re-aim as
# `aim,LIGHT,X,Y,Z` (I16F16 bits) before the frame's LEDs, and the host re-aims its rig the same
# way (`--aim`, the same `Light::aim`) and lights the map again.
host >"$work/host.csv"
frames=0
while IFS=, read -r _ light x y z; do
    echo "aim,$light,$x,$y,$z"
    host --aim "$light,$(decimal "$x"),$(decimal "$y"),$(decimal "$z")"
    frames=$((frames + 1))
done < <(grep '^aim,' "$work/firmware.csv") >>"$work/host.csv"
if ((frames == 0)); then
    echo "firmware micro:bit: the firmware logged no re-aimed frame" >&2
    exit 1
fi

if ! diff -u --label host "$work/host.csv" --label firmware "$work/firmware.csv"; then
    echo "firmware micro:bit: the firmware differs from the host rig" >&2
    exit 1
fi
firmware_check
firmware_record
leds=$(($(grep -c '^[0-9]' "$work/firmware.csv") / (frames + 1)))
echo "firmware micro:bit: $leds LEDs in $((frames + 1)) frames ($frames re-aimed in fixed point) match the host rig (.text $TEXT bytes, flash $FLASH bytes)"
