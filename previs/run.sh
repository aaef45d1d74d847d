#!/usr/bin/env bash
# The previsualiser: builds the page into target/previs/ (the library compiled to
# wasm32-unknown-unknown, the page, the demo stage and its map), and with --check drives it in
# headless Chromium against the checker (`spotlight map`), bit for bit.
#
#   bash previs/run.sh           # build, and print how to open it
#   bash previs/run.sh --check   # build, check in headless Chromium, write target/previs/screenshot.png
#
# With CI=true the script installs what it needs: the wasm32-unknown-unknown target, and for
# --check Debian's chromium and python3 when missing.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

check=false
case "${1:-}" in
  "") ;;
  --check) check=true ;;
  *) echo "usage: bash previs/run.sh [--check]" >&2; exit 2 ;;
esac

need_apt=()
if [[ "${CI:-}" == true ]]; then
  rustup target add wasm32-unknown-unknown
  command -v python3 >/dev/null || need_apt+=(python3)
  if $check && ! command -v chromium >/dev/null; then need_apt+=(chromium); fi
  if ((${#need_apt[@]})); then
    apt-get update -q
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${need_apt[@]}"
  fi
fi
command -v python3 >/dev/null || { echo "previs: python3 is needed (CI=true installs it)" >&2; exit 1; }

out="$root/target/previs"
mkdir -p "$out"
echo "previs: building the module (wasm32-unknown-unknown, release)" >&2
# The release profile (overflow checks on, as the workspace's), with LTO, one codegen unit and
# symbols stripped for a smaller module, in a target folder of its own so that these settings
# rebuild nothing of the workspace's.
CARGO_PROFILE_RELEASE_LTO=true CARGO_PROFILE_RELEASE_CODEGEN_UNITS=1 CARGO_PROFILE_RELEASE_STRIP=true \
  cargo build --release --locked -p spotlight-previs --target wasm32-unknown-unknown \
  --target-dir target/previs-build
cp "target/previs-build/wasm32-unknown-unknown/release/spotlight_previs.wasm" "$out/previs.wasm"
cp previs/web/index.html previs/web/previs.js "$out/"
# The module and the demo as scripts, so the page opens offline, from a file: url as well.
python3 - "$out" <<'PY'
import base64, json, sys
out = sys.argv[1]
wasm = open(f"{out}/previs.wasm", "rb").read()
with open(f"{out}/previs-wasm.js", "w") as f:
    f.write("// spotlight-previs, built by previs/run.sh\nconst PREVIS_WASM = '%s';\n"
            % base64.b64encode(wasm).decode())
demo = {
    "scene": "stage.wrl",
    "map": "leds.json",
    "unit": "mm",
    "files": {
        "stage.wrl": open("examples/scenes/stage.wrl", encoding="utf-8").read(),
        "leds.json": open("examples/firmware-rp2040/leds.json", encoding="utf-8").read(),
    },
}
with open(f"{out}/demo.js", "w") as f:
    f.write("// The demo stage and the rp2040 example's map, built by previs/run.sh\n"
            "const PREVIS_DEMO = %s;\n" % json.dumps(demo).replace("</", "<\\/"))
PY
echo "previs: module $(stat -c %s "$out/previs.wasm") bytes" >&2

if ! $check; then
  echo "previs: built; open $out/index.html in a browser, or serve it:"
  echo "  python3 -m http.server -b 127.0.0.1 -d $out 8000   # then http://127.0.0.1:8000/"
  exit 0
fi

command -v chromium >/dev/null || { echo "previs: --check needs chromium (CI=true installs it)" >&2; exit 1; }
echo "previs: building the checker (spotlight map)" >&2
cargo build --locked -p spotlight-cli
exec python3 previs/check.py --site "$out" --spotlight "$root/target/debug/spotlight" \
  --scene examples/scenes/stage.wrl --map examples/firmware-rp2040/leds.json --unit mm
