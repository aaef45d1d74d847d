#!/usr/bin/env bash
# Runs the micro:bit firmware on a Cortex-M0 under QEMU (-M microbit) and checks that the bytes
# its 25 LEDs get through smart-leds match what the host checker computes (`--rgb8`) for the
# same map from the same scene
# file, that it links no loader, f64 or soft-float code, and that it fits in 16 KiB of flash:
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
source ../firmware.sh

firmware_tools
firmware_build
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
firmware_run "$work/firmware.csv"

# The unit and scale build.rs bakes the map with.
(cd "$ROOT" && cargo run --quiet --locked --release -p spotlight-cli -- map examples/scenes/stage.wrl \
    examples/firmware-microbit/leds.json --unit mm --scale 400 --rgb8) >"$work/host.csv"

if ! diff -u --label host "$work/host.csv" --label firmware "$work/firmware.csv"; then
    echo "firmware micro:bit: the firmware differs from the host rig" >&2
    exit 1
fi
firmware_check
firmware_record
leds=$(($(wc -l <"$work/firmware.csv") - 1))
echo "firmware micro:bit: $leds LEDs match the host rig (.text $TEXT bytes, flash $FLASH bytes)"
