#!/usr/bin/env bash
# Builds the Cortex-M0 firmware in this folder and fails unless the linked ELF is free of
# floating point, of panics and of integer division: the proof that the tiers' per-point paths
# (light, color, spot, attenuation, evaluate, light_line) and the fixed-point re-aim and move
# (aim, move_to) need no FPU, cannot panic and never divide.
#
#   bash firmware-check/check.sh
#
# Gated profiles (FIRMWARE_PROFILES, default "release release-lto"):
#   release      opt-level 3, the `--release` build;
#   release-lto  opt-level "z" with fat LTO, the usual size-optimised flash image.
# Informational: release-checked (overflow checks and debug assertions on) lists the panic paths
# those would add; it never fails the check.
#
# Before anything else the detector tests itself on a `canary` build that links f64 arithmetic,
# a bounds check and a division on purpose: a check that cannot fail proves nothing.
#
# Needs rustup (the target thumbv6m-none-eabi and the component llvm-tools are added here);
# falls back to llvm-nm/llvm-objdump/llvm-size on PATH, then to GNU nm.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")"

readonly TARGET=thumbv6m-none-eabi
readonly NAME=firmware-check
readonly PROFILES=${FIRMWARE_PROFILES:-release release-lto}
# RUSTFLAGS would replace the flags in .cargo/config.toml (the linker script among them).
unset RUSTFLAGS CARGO_ENCODED_RUSTFLAGS CARGO_BUILD_TARGET CARGO_BUILD_RUSTFLAGS
# Our own target folder, whatever the caller's CARGO_TARGET_DIR says.
export CARGO_TARGET_DIR="$PWD/target"
export CARGO_TERM_COLOR=never

if command -v rustup >/dev/null 2>&1; then
    rustup target add "$TARGET" >/dev/null 2>&1 || echo "warning: rustup target add $TARGET failed" >&2
    rustup component add llvm-tools >/dev/null 2>&1 || echo "warning: rustup component add llvm-tools failed" >&2
fi

host=$(rustc -vV | sed -n 's/^host: //p')
tools="$(rustc --print sysroot)/lib/rustlib/$host/bin"
pick() { # pick NAME...: the first tool found, in the sysroot's llvm-tools, then on PATH
    local t
    for t in "$@"; do
        if [[ -x "$tools/$t" ]]; then echo "$tools/$t"; return; fi
    done
    for t in "$@"; do
        if command -v "$t" >/dev/null 2>&1; then command -v "$t"; return; fi
    done
    return 1
}
# NM, OBJDUMP and SIZE may be set to override the choice.
[[ -n "${NM:-}" ]] || NM=$(pick llvm-nm nm) || { echo "FAIL: no llvm-nm or nm found (rustup component add llvm-tools)" >&2; exit 1; }
[[ -n "${OBJDUMP:-}" ]] || OBJDUMP=$(pick llvm-objdump) || OBJDUMP=
[[ -n "${SIZE:-}" ]] || SIZE=$(pick llvm-size) || SIZE=
echo "tools: $NM${OBJDUMP:+, $OBJDUMP}${SIZE:+, $SIZE}"

# FLOAT_RE: soft-float routines, Rust's float code and the crate's f64 helpers.
source patterns.sh
# Integer division routines: the M0 has no divide instruction, and the per-point paths use a
# table-seeded reciprocal instead.
readonly DIVIDE_RE='^__aeabi_u?l?div|^__aeabi_u?idiv|^__u?divmod[sd]i4$|^__u?div[sd]i3$|^__u?mod[sd]i3$|::(u|i)(32|64|128)_div_rem'
# Every way to reach the panic handler, and the handler itself (rust_begin_unwind).
readonly PANIC_RE='panic|rust_begin_unwind|unwrap_failed|expect_failed|assert_failed|slice_(start_|end_)?index|slice_index_fail|index_out_of_bounds|len_mismatch_fail|str_index_overflow'

symbols() { # symbols ELF: "ADDR SIZE TYPE NAME" for every defined symbol, demangled
    "$NM" --demangle --defined-only -S --radix=d "$1" | awk '
        $2 ~ /^[0-9a-fA-F]+$/ && length($3) == 1 { print; next }   # sized: addr size type name
        { name = $0; sub(/^[^ ]+ [^ ]+ /, "", name); print $1, "0", $2, name }'
}
names() { symbols "$1" | cut -d' ' -f4-; }

callers() { # callers ELF SYMBOL...: the functions that branch to each symbol (direct calls)
    local elf=$1; shift
    [[ -n "$OBJDUMP" ]] || { echo "    (no llvm-objdump: callers not shown)"; return; }
    local dis
    dis=$("$OBJDUMP" -d --demangle --no-show-raw-insn "$elf" 2>/dev/null) ||
        { echo "    ($OBJDUMP cannot disassemble this ELF: callers not shown)"; return; }
    awk -v want="$(printf '%s\n' "$@")" '
        BEGIN { n = split(want, w, "\n"); for (i = 1; i <= n; i++) if (w[i] != "") wanted[w[i]] = 1 }
        /^[0-9a-f]+ <.*>:$/ { fn = $0; sub(/^[0-9a-f]+ </, "", fn); sub(/>:$/, "", fn); next }
        /\t(bl|blx|b|b\.w|b[a-z][a-z]|b[a-z][a-z]\.w)\t/ && /</ {
            t = $0; sub(/^[^<]*</, "", t); sub(/>[^>]*$/, "", t)
            if ((t in wanted) && fn != t) calls[t " <- " fn] = 1
        }
        END { for (c in calls) print "    " c }' <<<"$dis" | sort
}

sizes() { # sizes ELF: section sizes and the flash total
    if [[ -n "$SIZE" ]]; then
        "$SIZE" -A "$1" | awk '
            $1 ~ /^\.(vector_table|text|rodata|data|bss)$/ { printf "  %-14s %7d bytes\n", $1, $2; s[$1] = $2 }
            END { printf "  %-14s %7d bytes (vector_table + text + rodata + data)\n", "flash", s[".vector_table"] + s[".text"] + s[".rodata"] + s[".data"] }'
    else
        echo "  (no llvm-size)"
    fi
}

build() { # build PROFILE [cargo args...]: prints the ELF path
    local profile=$1; shift
    cargo build --quiet --locked --profile "$profile" "$@" >&2
    echo "$CARGO_TARGET_DIR/$TARGET/$profile/$NAME"
}

report=$(mktemp)
trap 'rm -f "$report"' EXIT

# listing ELF LABEL SYMBOLS: the offending symbols found, and the functions that call them
listing() {
    local elf=$1 label=$2 found=$3 list
    [[ -n "$found" ]] || return 0
    echo "  $label ($(grep -c . <<<"$found") symbols):"
    sed 's/^/    /' <<<"$found"
    echo "  called from:"
    mapfile -t list <<<"$found"
    callers "$elf" "${list[@]}"
}

# scan ELF: prints offending symbols with their callers (panic paths last: the release-checked
# summary reads from there to the end); sets FLOATS, PANICS and DIVISIONS (counts)
scan() {
    local elf=$1 all floats panics divisions
    all=$(names "$elf")
    floats=$(grep -E "$FLOAT_RE" <<<"$all" | sort -u || true)
    panics=$(grep -Ei "$PANIC_RE" <<<"$all" | sort -u || true)
    divisions=$(grep -E "$DIVIDE_RE" <<<"$all" | { grep -Ev "$FLOAT_RE" || true; } | sort -u || true)
    FLOATS=$(grep -c . <<<"$floats" || true)
    PANICS=$(grep -c . <<<"$panics" || true)
    DIVISIONS=$(grep -c . <<<"$divisions" || true)
    listing "$elf" "integer division" "$divisions"
    listing "$elf" "floating point" "$floats"
    listing "$elf" "panic paths" "$panics"
}

echo "== self-test: a canary build that links f64 code, a bounds check and a 64-bit division"
elf=$(build release --features canary)
scan "$elf" >"$report"
if (( FLOATS == 0 || PANICS == 0 || DIVISIONS == 0 )); then
    cat "$report"
    echo "FAIL: the detector missed the canary's float ($FLOATS), panic ($PANICS) or division ($DIVISIONS) symbols: the check itself is broken"
    exit 1
fi
echo "  detected $FLOATS float, $PANICS panic and $DIVISIONS division symbols, as it must"

failed=()
for profile in $PROFILES; do
    echo
    echo "== $profile: $TARGET (nRF51, Cortex-M0, no FPU)"
    elf=$(build "$profile")
    echo "  $elf"
    sizes "$elf"
    echo "  spotlight functions linked (size in bytes, name):"
    symbols "$elf" | awk '$3 ~ /^[tTwW]$/ {
            name = $0; sub(/^[^ ]+ [^ ]+ [^ ]+ /, "", name)
            if (name ~ /^<?spotlight::/) printf "    %5d  %s\n", $2, name
        }' | sort -k2 | awk '{ print; total += $1 } END { printf "    %5d  in all\n", total }'
    echo "  runtime helpers linked (integer; the M0 has no 64-bit multiply or shift):"
    names "$elf" | { grep -E '^__(aeabi_|[a-z]+di[0-9]|clz)' || true; } | { grep -Ev "$FLOAT_RE" || true; } | sort -u | tr '\n' ' ' | fold -s -w 92 | sed 's/^/    /'
    echo
    scan "$elf"
    if (( FLOATS > 0 || PANICS > 0 || DIVISIONS > 0 )); then
        failed+=("$profile ($FLOATS float, $PANICS panic, $DIVISIONS division symbols)")
    else
        echo "  no soft-float routine, no panic path, no division"
    fi
done

echo
echo "== release-checked (information only): what overflow checks and debug assertions add"
elf=$(build release-checked)
sizes "$elf" | grep -E '\.text'
scan "$elf" >"$report"
if (( PANICS > 0 )); then
    echo "  overflow checks link $PANICS panic symbols:"
    sed -n '/^  panic paths/,/^  called from/p' "$report" | grep -v ':$'
    echo "  functions that call them:"
    sed -n '/^  panic paths/,$p' "$report" | grep -E ' <- ' | sed 's/.* <- /    /' |
        grep -v 'core::panicking::' | sort -u
else
    echo "  no panic path even with overflow checks"
fi

echo
if (( ${#failed[@]} > 0 )); then
    echo "firmware-check: FAIL: floating point, panic paths or division linked in: ${failed[*]}"
    exit 1
fi
echo "firmware-check: PASS: no soft-float routine, no panic path and no division in the $TARGET firmware ($PROFILES)"
