#!/usr/bin/env bash
# Installs the QEMU system emulators named on the command line (qemu-system-arm,
# qemu-system-riscv32) from Debian's packages, when they are not on PATH already.
#
# Usage: .ci/install-qemu.sh qemu-system-arm [qemu-system-riscv32]
#
# A machine may carry qemu-utils from bookworm-backports (10.x), which Breaks the distribution's
# qemu-system-common 7.2: there the emulators come from bookworm-backports too, in the same version,
# through a private apt source list (the machine's own lists are left as they are). Elsewhere they
# come from the distribution. Runs apt-get as root, or through sudo.
set -euo pipefail

declare -A package=([qemu-system-arm]=qemu-system-arm [qemu-system-riscv32]=qemu-system-misc)

wanted=()
for program in "$@"; do
    [[ -n "${package[$program]:-}" ]] ||
        { echo "install-qemu.sh: unknown emulator '$program' (knows qemu-system-arm, qemu-system-riscv32)" >&2; exit 2; }
    command -v "$program" >/dev/null || wanted+=("${package[$program]}")
done
((${#wanted[@]})) || exit 0

sudo=()
[[ $(id -u) -eq 0 ]] || sudo=(sudo)
apt_get=("${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get -y -qq -o Dpkg::Use-Pty=0)

utils=$(dpkg-query -W -f='${Version}' qemu-utils 2>/dev/null || true)
if [[ "$utils" == *bpo* ]]; then
    # The emulators in qemu-utils' own version, from backports, beside the machine's sources.
    . /etc/os-release
    lists=$(mktemp -d)
    trap '"${sudo[@]}" rm -rf "$lists"' EXIT
    cp -p /etc/apt/sources.list.d/* "$lists/" 2>/dev/null || true
    echo "deb http://deb.debian.org/debian ${VERSION_CODENAME}-backports main" >"$lists/zz-qemu-backports.list"
    apt_get+=(-o "Dir::Etc::sourceparts=$lists")
    echo "install-qemu.sh: qemu-utils $utils is from backports: ${wanted[*]} from ${VERSION_CODENAME}-backports" >&2
    "${apt_get[@]}" update >&2
    "${apt_get[@]}" install --no-install-recommends -t "${VERSION_CODENAME}-backports" "${wanted[@]}" >&2
else
    echo "install-qemu.sh: ${wanted[*]} from the distribution" >&2
    "${apt_get[@]}" update >&2
    "${apt_get[@]}" install --no-install-recommends "${wanted[@]}" >&2
fi

for program in "$@"; do
    command -v "$program" >/dev/null ||
        { echo "install-qemu.sh: $program is still missing after the install" >&2; exit 1; }
done
