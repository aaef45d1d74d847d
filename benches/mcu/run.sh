#!/usr/bin/env bash
# Cost per evaluation of every tier and backend on a Cortex-M0 (QEMU -M microbit), a Cortex-M4F
# (QEMU -M mps2-an386) and an RV32IMC core (qemu-system-riscv32 -M virt), and the flash each adds
# to a firmware:
#
#   bash benches/mcu/run.sh               # the table (markdown); writes results.csv and README.md
#   bash benches/mcu/run.sh --report-only # only rewrites README.md from the committed results.csv
#   bash benches/mcu/run.sh --profile     # and, per region and core, instructions per eval by function
#   bash benches/mcu/run.sh --quick       # smoke test: both tiers over scenes (b) and (c) per point, fast by rows (every row scene, the rig's too) and precise (f) by rows, on the M0 and RV32IMC
#
# Instruction counts are exact: the firmware runs each region between calls of `bench_begin` and
# `bench_end`, QEMU's single-step trace (-singlestep -d exec,nochain) logs every executed
# instruction's address, and the trace is counted as it streams (never written to disk).
# Cortex-M0 cycles are estimated from the ARMv6-M timing table (map.awk), each instruction's
# mnemonic taken from llvm-objdump of the same ELF; a fixed calibration sequence in the firmware
# checks the model and, on every core, the instruction count on every run. RV32IMC (the
# riscv32imc-unknown-none-elf build, machine mode under -bios none) is counted in instructions
# only, as the M4F. .text (and .rodata) bytes come from minimal firmwares that
# evaluate one backend over scene (b) (`--features only-*`), less an empty one (`--features empty`).
#
# README.md is written from results.csv and the template readme.md.in (readme.awk) after every full
# run; --report-only does only that, without QEMU, rustup or a build.
#
# Needs qemu-system-arm and qemu-system-riscv32 (installed by .ci/install-qemu.sh, here when
# CI=true) and rustup; the targets thumbv6m-none-eabi,
# thumbv7em-none-eabihf and riscv32imc-unknown-none-elf and the llvm-tools component are added
# here.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

profile=false
quick=false
report_only=false
for arg in "$@"; do
    case $arg in
    --profile) profile=true ;;
    --quick) quick=true ;;
    --report-only) report_only=true ;;
    -h | --help)
        sed -n '2,/^set -euo/{/^#/s/^# \{0,1\}//p}' "$0"
        exit 0
        ;;
    *)
        echo "run.sh: unknown argument $arg (--profile, --quick, --report-only)" >&2
        exit 2
        ;;
    esac
done

# write_readme: README.md from results.csv and readme.md.in (replaced only if that succeeds).
write_readme() {
    awk -f number.awk -f readme.awk results.csv kinds.csv readme.md.in >README.md.new || {
        rm -f README.md.new
        exit 1
    }
    mv README.md.new README.md
    echo "run.sh: wrote benches/mcu/README.md from results.csv" >&2
    awk -f number.awk -f tiers.awk results.csv ../../README.md >README.md.new || {
        rm -f README.md.new
        exit 1
    }
    mv README.md.new ../../README.md
    echo "run.sh: wrote the cost columns of README.md's tier table from results.csv" >&2
}
if $report_only; then
    write_readme
    exit 0
fi

readonly M0=thumbv6m-none-eabi M4F=thumbv7em-none-eabihf RV=riscv32imc-unknown-none-elf
readonly NAME=spotlight-mcu-bench
# Backends with a size probe: the table's name and the feature that builds its probe. A backend
# without one gets no .text figure.
readonly PROBES="fast=only-fast;precise=only-precise;libm=only-float-libm;micromath=only-float-micromath;naive f32 + libm=only-libm;naive f32 + micromath=only-micromath"
# `fast` probes per light kind, each light in the tier with only its parts (kinds.csv, the README's kind table).
readonly KINDS="hard cone=kind-hard;soft edge=kind-soft;soft and attenuated=kind-attenuated;soft edge under a non-uniform scale=kind-affine"

# RUSTFLAGS would replace the flags in .cargo/config.toml (the linker script among them).
unset RUSTFLAGS CARGO_ENCODED_RUSTFLAGS CARGO_BUILD_TARGET CARGO_BUILD_RUSTFLAGS
export CARGO_TARGET_DIR="$PWD/target"

# The QEMU each core needs.
for need in qemu-system-arm qemu-system-riscv32; do
    command -v "$need" >/dev/null && continue
    if [[ "${CI:-}" == true ]]; then
        bash ../../.ci/install-qemu.sh qemu-system-arm qemu-system-riscv32
        break
    else
        echo "run.sh: needs $need (bash .ci/install-qemu.sh $need installs it)" >&2
        exit 1
    fi
done
# One instruction per translation block, so that the exec trace has a line per instruction:
# `-singlestep` up to QEMU 8.0, `-accel tcg,one-insn-per-tb=on` from 8.1 (10 has only the latter).
qemu_version=$(qemu-system-arm --version | sed -n '1s/.*version \([0-9]*\)\.\([0-9]*\).*/\1 \2/p')
read -r qemu_major qemu_minor <<<"$qemu_version"
if ((qemu_major > 8 || (qemu_major == 8 && qemu_minor >= 1))); then
    single_step=(-accel tcg,one-insn-per-tb=on)
else
    single_step=(-singlestep)
fi
targets=("$M0" "$RV")
$quick || targets+=("$M4F")
for target in "${targets[@]}"; do
    rustup target list --installed | grep -qx "$target" || rustup target add "$target" >&2
done
host=$(rustc -vV | sed -n 's/^host: //p')
tools="$(rustc --print sysroot)/lib/rustlib/$host/bin"
[[ -x "$tools/llvm-objdump" ]] || rustup component add llvm-tools >&2

work=$(mktemp -d)
qemu_pid=""
cleanup() {
    [[ -z "$qemu_pid" ]] || kill "$qemu_pid" 2>/dev/null || true
    rm -rf "$work"
}
trap cleanup EXIT

# build TARGET FEATURES OUT: the firmware with those features, copied to OUT.
build() {
    cargo build --quiet --locked --release --target "$1" ${2:+--features "$2"}
    cp "$CARGO_TARGET_DIR/$1/release/$NAME" "$3"
}

# measure CORE ELF: runs ELF under QEMU (CORE m0: -M microbit; m4f: -M mps2-an386; rv:
# qemu-system-riscv32 -M virt -bios none, the hart starting in machine mode at the ELF's
# 0x80000000), writes $work/CORE.map (per instruction: pc, M0 cycles, kind, fall-through,
# function), $work/CORE.counts (per region and pc: executions and taken branches) and
# $work/CORE.regions (the firmware's region announcements).
measure() {
    local core=$1 elf=$2 isa=thumb
    local qemu=(qemu-system-arm)
    case $core in
    m0) qemu+=(-M microbit) ;;
    m4f) qemu+=(-M mps2-an386) ;;
    rv)
        qemu=(qemu-system-riscv32 -M virt -bios none)
        isa=riscv
        ;;
    esac
    "$tools/llvm-objdump" -d --demangle "$elf" | awk -v isa="$isa" -f map.awk >"$work/$core.map"
    awk -F'\t' '$3 == "c" { print $1 "\t" $4 }' "$work/$core.map" >"$work/$core.branches"
    local begin end
    begin=$(awk -F'\t' '$5 ~ /::bench_begin$/ { print $1; exit }' "$work/$core.map")
    end=$(awk -F'\t' '$5 ~ /::bench_end$/ { print $1; exit }' "$work/$core.map")
    [[ -n "$begin" && -n "$end" && "$begin" != "$end" ]] || {
        echo "run.sh: no bench_begin/bench_end in $elf" >&2
        exit 1
    }
    mkfifo "$work/$core.trace"
    awk -v begin="$begin" -v end="$end" -v branches="$work/$core.branches" -f count.awk \
        <"$work/$core.trace" >"$work/$core.counts" &
    local counter=$!
    local status=0
    timeout 1800 "${qemu[@]}" -nographic \
        -semihosting-config enable=on,target=native -kernel "$elf" \
        "${single_step[@]}" -d exec,nochain -D "$work/$core.trace" </dev/null >"$work/$core.out" &
    qemu_pid=$!
    wait "$qemu_pid" || status=$?
    qemu_pid=""
    wait "$counter"
    tr -d '\r' <"$work/$core.out" | grep '^REGION|' >"$work/$core.regions" || true
    if [[ $status -ne 0 ]]; then
        cat "$work/$core.out" >&2
        echo "run.sh: the $core firmware failed under QEMU (exit $status$([[ $status -eq 124 ]] && echo ', timed out'))" >&2
        exit 1
    fi
}

# sections ELF: the sizes of its .text and .rodata sections, tab-separated.
sections() {
    "$tools/llvm-size" -A "$1" | awk '$1 == ".text" { t = $2 } $1 == ".rodata" { r = $2 } END { print t "\t" r }'
}

# core TARGET: the core's name in the work files and report.awk.
core() {
    case $1 in
    "$M0") echo m0 ;;
    "$M4F") echo m4f ;;
    "$RV") echo rv ;;
    esac
}

if $quick; then
    cores="m0 rv"
    build "$M0" quick "$work/m0.elf"
    build "$RV" quick "$work/rv.elf"
    measure m0 "$work/m0.elf"
    measure rv "$work/rv.elf"
    : >"$work/m4f.map"
    : >"$work/m4f.counts"
    : >"$work/m4f.regions"
    : >"$work/sizes"
else
    cores="m0 m4f rv"
    build "$M0" "" "$work/m0.elf"
    build "$M4F" "" "$work/m4f.elf"
    build "$RV" "" "$work/rv.elf"
    # Size probes first (quick builds), so the long runs come last.
    : >"$work/sizes"
    : >"$work/kinds"
    for target in "$M0" "$M4F" "$RV"; do
        core=$(core "$target")
        build "$target" empty "$work/probe.elf"
        printf '%s\t-\t%s\n' "$core" "$(sections "$work/probe.elf")" >>"$work/sizes"
        IFS=';' read -ra probes <<<"$PROBES"
        for probe in "${probes[@]}"; do
            build "$target" "${probe#*=}" "$work/probe.elf"
            printf '%s\t%s\t%s\n' "$core" "${probe%%=*}" "$(sections "$work/probe.elf")" >>"$work/sizes"
        done
        IFS=';' read -ra kinds <<<"$KINDS"
        for kind in "${kinds[@]}"; do
            build "$target" "${kind#*=}" "$work/probe.elf"
            printf '%s\tkind:%s\t%s\n' "$core" "${kind%%=*}" "$(sections "$work/probe.elf")" >>"$work/kinds"
        done
    done
    measure m0 "$work/m0.elf"
    measure m4f "$work/m4f.elf"
    measure rv "$work/rv.elf"
fi

# The full table is also kept as CSV (results.csv), which `cargo run --example accuracy` reads
# for its error-against-cost plot.
csv=""
$quick || csv="$PWD/results.csv"
awk -v profile="$profile" -v cores="$cores" -v csv="$csv" -f report.awk \
    "$work/sizes" "$work/m0.map" "$work/m0.counts" "$work/m0.regions" \
    "$work/m4f.map" "$work/m4f.counts" "$work/m4f.regions" \
    "$work/rv.map" "$work/rv.counts" "$work/rv.regions"
# kinds.csv: the .text each kind's probe adds to the empty firmware, per core.
if ! $quick; then
    awk -F '\t' '
        NR == FNR { if ($2 == "-") empty[$1] = $3; next }
        { sub(/^kind:/, "", $2); if (!($2 in seen)) { seen[$2] = 1; order[++n] = $2 } text[$1, $2] = $3 - empty[$1] }
        END {
            print "kind,text_m0,text_m4f,text_rv32imc"
            for (i = 1; i <= n; i++) printf "%s,%d,%d,%d\n", order[i], text["m0", order[i]], text["m4f", order[i]], text["rv", order[i]]
        }' "$work/sizes" "$work/kinds" >kinds.csv
fi
$quick || write_readme
