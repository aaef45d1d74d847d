# Shared by the firmware examples' scripts (examples/firmware-*/run.sh, check.sh), sourced from
# the firmware's folder after setting TARGET (the Rust target), NAME (the binary), MACHINE (QEMU's
# -M, for firmware_run) and optionally FLASH_LIMIT and FORBIDDEN_RE: builds the firmware, runs it
# under QEMU, decodes its defmt log, checks what it links and how much flash it takes, and
# records that in benches/mcu/firmware.csv (firmware_record).
#
# benches/mcu/firmware.csv (`firmware,target,text,flash`, bytes) holds each firmware's .text and
# flash as its run script last measured them. tests/readme.rs checks that every byte count
# README.md quotes is one of them; .ci/run runs both firmwares, then fails if the file differs
# from the committed one (`git diff --exit-code`). After a change that moves a firmware's size:
# run its script, commit the CSV, and correct the README where the test says.
#
# Needs rustup (the target and llvm-tools are added here) and, to run, qemu-system-arm (installed
# by .ci/install-qemu.sh when CI=true) and defmt-print (installed with `cargo install` when
# missing).

# The flash a firmware with the baked five-light stage may take: 16 KiB unless the script says.
FLASH_LIMIT=${FLASH_LIMIT:-16384}

# RUSTFLAGS would replace the flags in .cargo/config.toml (the linker scripts among them).
unset RUSTFLAGS CARGO_ENCODED_RUSTFLAGS CARGO_BUILD_TARGET CARGO_BUILD_RUSTFLAGS
# The firmware's own target folder, whatever the caller's CARGO_TARGET_DIR says; the caller's is
# kept for the host checker.
readonly FIRMWARE_TARGET_DIR="$PWD/target"

readonly FIRMWARE_CSV="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/benches/mcu/firmware.csv"

# FLOAT_RE
source "$(dirname "${BASH_SOURCE[0]}")/../firmware-check/patterns.sh"

# firmware_tools: the target and llvm-tools; sets SIZE and NM.
firmware_tools() {
    if ! rustup target list --installed | grep -qx "$TARGET"; then
        rustup target add "$TARGET"
    fi
    rustup component add llvm-tools >/dev/null 2>&1 || echo "warning: rustup component add llvm-tools failed" >&2
    local host
    host=$(rustc -vV | sed -n 's/^host: //p')
    local tools
    tools="$(rustc --print sysroot)/lib/rustlib/$host/bin"
    SIZE="$tools/llvm-size"
    NM="$tools/llvm-nm"
    [[ -x "$SIZE" ]] || SIZE=$(command -v llvm-size) || { echo "needs llvm-size (rustup component add llvm-tools)" >&2; exit 1; }
    [[ -x "$NM" ]] || NM=$(command -v llvm-nm) || { echo "needs llvm-nm (rustup component add llvm-tools)" >&2; exit 1; }
}

# firmware_run_tools: QEMU and defmt-print, for firmware_run.
firmware_run_tools() {
    if ! command -v qemu-system-arm >/dev/null; then
        if [[ "${CI:-}" == true ]]; then
            bash "$(dirname "${BASH_SOURCE[0]}")/../.ci/install-qemu.sh" qemu-system-arm
        else
            echo "needs qemu-system-arm (bash .ci/install-qemu.sh qemu-system-arm installs it)" >&2
            exit 1
        fi
    fi
    if ! command -v defmt-print >/dev/null; then
        cargo install defmt-print --locked
        # cargo installs into $CARGO_HOME/bin, which may not be on PATH.
        command -v defmt-print >/dev/null || export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
    fi
}

# firmware_build: builds the release firmware; sets ELF.
firmware_build() {
    CARGO_TARGET_DIR="$FIRMWARE_TARGET_DIR" cargo build --quiet --locked --release
    ELF="$FIRMWARE_TARGET_DIR/$TARGET/release/$NAME"
}

# firmware_run OUT: runs ELF under QEMU and writes its decoded defmt log (one line a message).
firmware_run() {
    local out=$1 status=0
    firmware_run_tools
    # QEMU's stdout is the firmware's semihosting stdout: the binary defmt stream.
    timeout 120 qemu-system-arm -M "$MACHINE" -nographic \
        -semihosting-config enable=on,target=native -kernel "$ELF" </dev/null |
        defmt-print -e "$ELF" --log-format "{s}" >"$out" || status=$?
    if [[ $status -ne 0 ]]; then
        cat "$out" >&2
        echo "$NAME: the firmware run failed (exit $status)" >&2
        exit 1
    fi
}

# firmware_check: fails if ELF links the scene loader, f64 or soft-float code (or what
# FORBIDDEN_RE names), or takes more than FLASH_LIMIT bytes of flash; sets TEXT and FLASH (bytes).
firmware_check() {
    local found forbidden="$FLOAT_RE|$LOADER_RE${FORBIDDEN_RE:+|$FORBIDDEN_RE}"
    # The patterns find what they are for: a check that cannot fail proves nothing.
    local symbol
    for symbol in __aeabi_dmul 'spotlight_scene::Scene::load'; do
        grep -qE "$forbidden" <<<"$symbol" ||
            { echo "$NAME: the symbol patterns miss $symbol: the check itself is broken" >&2; exit 1; }
    done
    found=$("$NM" --demangle --defined-only "$ELF" | cut -d' ' -f3- |
        grep -E "$forbidden" | sort -u || true)
    if [[ -n "$found" ]]; then
        echo "$NAME: links the loader, f64 or soft-float code:" >&2
        sed 's/^/    /' <<<"$found" >&2
        exit 1
    fi
    read -r TEXT FLASH < <("$SIZE" -A "$ELF" | awk '
        $1 ~ /^\.(boot2|vector_table|text|rodata|data)$/ { flash += $2 }
        $1 == ".text" { text = $2 }
        END { print text, flash }')
    if ((FLASH > FLASH_LIMIT)); then
        "$SIZE" -A "$ELF" >&2
        echo "$NAME: $FLASH bytes of flash (boot2, vector table, text, rodata, data), more than $FLASH_LIMIT" >&2
        exit 1
    fi
}

# firmware_record: writes TEXT and FLASH into FIRMWARE_CSV as this firmware's row (named by its
# folder), keeping the other firmwares' rows, sorted by name.
firmware_record() {
    local name=${PWD##*/}
    {
        echo "firmware,target,text,flash"
        {
            [[ ! -f "$FIRMWARE_CSV" ]] || awk -F, -v name="$name" 'NR > 1 && $1 != name' "$FIRMWARE_CSV"
            echo "$name,$TARGET,$TEXT,$FLASH"
        } | LC_ALL=C sort -t, -k1,1
    } >"$FIRMWARE_CSV.new"
    mv "$FIRMWARE_CSV.new" "$FIRMWARE_CSV"
}
