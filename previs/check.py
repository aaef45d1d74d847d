#!/usr/bin/env python3
"""The previsualiser's check (`bash previs/run.sh --check`), standard library only.

Serves the built page on 127.0.0.1, drives headless Chromium through the DevTools protocol and
checks, failing with a message and exit status 1 on any mismatch:

1. the demo stage and its map: every LED's raw levels (tier fast) equal `spotlight map`'s,
   and with the linear output every byte equals `spotlight map --rgb8`'s;
2. a light re-aimed by a pointer drag of its aim point (mouse events Chromium turns into
   pointer events on the canvas): the levels equal `spotlight map --aim` with the direction the
   page reports;
3. a scene with an error, opened through the file picker: its `file:line:column` is shown;
   a light named like markup is shown as text (no element, no script);
4. a 2 000-LED map opened through the picker: its levels equal `spotlight map`'s;

and prints the module's size, the page's load time and the frame times, then writes
target/previs/screenshot.png.
"""

import argparse
import base64
import functools
import http.server
import json
import os
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request

# A light's name that would be markup (and run a script) if the page used innerHTML.
HOSTILE = "<img/src=x/onerror=window.pwned=1>"

TIMEOUT = 90.0  # seconds for any one wait: generous, the machine may be busy


def fail(message):
    print(f"previs check: FAIL: {message}", file=sys.stderr)
    sys.exit(1)


class Socket:
    """A minimal WebSocket client (RFC 6455) for the DevTools protocol: text frames only."""

    def __init__(self, url):
        assert url.startswith("ws://")
        host_port, path = url[5:].split("/", 1)
        host, port = host_port.split(":")
        self.sock = socket.create_connection((host, int(port)), timeout=TIMEOUT)
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall(
            (f"GET /{path} HTTP/1.1\r\nHost: {host_port}\r\nUpgrade: websocket\r\n"
             f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n").encode())
        head = b""
        while b"\r\n\r\n" not in head:
            chunk = self.sock.recv(1)
            if not chunk:
                fail("DevTools closed the WebSocket handshake")
            head += chunk
        if b" 101 " not in head.split(b"\r\n", 1)[0]:
            fail(f"DevTools refused the WebSocket: {head[:200]!r}")
        self.next_id = 0

    def _read(self, n):
        data = b""
        while len(data) < n:
            chunk = self.sock.recv(n - len(data))
            if not chunk:
                fail("DevTools closed the connection")
            data += chunk
        return data

    def send(self, text):
        payload = text.encode()
        header = bytes([0x81])
        n = len(payload)
        if n < 126:
            header += bytes([0x80 | n])
        elif n < 1 << 16:
            header += bytes([0x80 | 126]) + struct.pack(">H", n)
        else:
            header += bytes([0x80 | 127]) + struct.pack(">Q", n)
        mask = os.urandom(4)
        self.sock.sendall(header + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(payload)))

    def receive(self):
        message = b""
        while True:
            b0, b1 = self._read(2)
            n = b1 & 0x7F
            if n == 126:
                n = struct.unpack(">H", self._read(2))[0]
            elif n == 127:
                n = struct.unpack(">Q", self._read(8))[0]
            payload = self._read(n)
            opcode = b0 & 0x0F
            if opcode == 0x8:
                fail("DevTools closed the connection")
            if opcode in (0x9, 0xA):  # ping, pong: not answered, Chromium does not ping
                continue
            message += payload
            if b0 & 0x80:
                return message.decode()

    def call(self, method, **params):
        self.next_id += 1
        me = self.next_id
        self.send(json.dumps({"id": me, "method": method, "params": params}))
        while True:
            reply = json.loads(self.receive())
            if reply.get("id") == me:
                if "error" in reply:
                    fail(f"{method}: {reply['error']}")
                return reply.get("result", {})


class Page:
    def __init__(self, ws):
        self.ws = ws

    def eval(self, expression):
        r = self.ws.call("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in r:
            fail(f"the page threw evaluating {expression[:80]!r}: {r['exceptionDetails'].get('exception', {}).get('description', r['exceptionDetails'])}")
        return r["result"].get("value")

    def wait(self, expression, what):
        deadline = time.monotonic() + TIMEOUT
        while time.monotonic() < deadline:
            if self.eval(expression):
                return
            time.sleep(0.1)
        error = self.eval("document.getElementById('error') && document.getElementById('error').textContent")
        fail(f"timed out after {TIMEOUT:.0f} s waiting for {what} (the page shows: {error!r})")

    def snapshot(self):
        return json.loads(self.eval("JSON.stringify(previs.snapshot())"))

    def open_files(self, *paths):
        """Opens files through the page's file picker (as a user picking them)."""
        opened = self.eval("previs.snapshot().opened")
        doc = self.ws.call("DOM.getDocument")
        node = self.ws.call("DOM.querySelector", nodeId=doc["root"]["nodeId"], selector="#files")
        self.ws.call("DOM.setFileInputFiles", nodeId=node["nodeId"], files=[os.path.abspath(p) for p in paths])
        self.wait(f"previs.snapshot().opened > {opened}", f"the page to open {', '.join(paths)}")

    def select(self, element, value):
        self.eval(f"(() => {{ const e = document.getElementById({json.dumps(element)}); e.value = {json.dumps(value)};"
                  " e.dispatchEvent(new Event('change')); return true; })()")

    def mouse(self, kind, x, y, buttons):
        self.ws.call("Input.dispatchMouseEvent", type=kind, x=x, y=y, button="left",
                     buttons=buttons, clickCount=1 if kind != "mouseMoved" else 0)


def checker(args, scene, map_path, unit, extra=()):
    cmd = [args.spotlight, "map", scene, map_path, "--unit", unit, *extra]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT)
    if r.returncode != 0:
        fail(f"{' '.join(cmd)} failed: {r.stderr.strip()}")
    rows = r.stdout.strip().split("\n")
    if rows[0] != "led,red,green,blue":
        fail(f"{' '.join(cmd)}: unexpected header {rows[0]!r}")
    values = []
    for i, row in enumerate(rows[1:]):
        led, *rgb = row.split(",")
        if int(led) != i:
            fail(f"{' '.join(cmd)}: row {i} is LED {led}")
        values.extend(int(v) for v in rgb)
    return values, " ".join(cmd)


def compare(what, page, reference, command):
    if len(page) != len(reference):
        fail(f"{what}: the page has {len(page) // 3} LEDs, `{command}` {len(reference) // 3}")
    bad = [i for i in range(0, len(page), 3) if page[i:i + 3] != reference[i:i + 3]]
    if bad:
        i = bad[0]
        fail(f"{what}: {len(bad)} LEDs differ from `{command}`; LED {i // 3}: page {page[i:i + 3]}, checker {reference[i:i + 3]}")
    print(f"previs check: ok: {what}: {len(page) // 3} LEDs equal `{command}`")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--site", required=True)
    p.add_argument("--spotlight", required=True)
    p.add_argument("--scene", required=True)
    p.add_argument("--map", required=True)
    p.add_argument("--unit", required=True)
    args = p.parse_args()
    site = os.path.abspath(args.site)
    work = os.path.join(site, "check")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)

    # The files the check opens: a scene with an error, and a 2 000-LED map (50 × 40 on the
    # stage's floor, metres, CSV).
    bad = os.path.join(work, "broken.wrl")
    with open(bad, "w") as f:
        f.write("#VRML V2.0 utf8\nDEF Broken SpotLight {\n  location 0 0 4\n  cutOffAngle 3 2\n}\n")
    hostile = os.path.join(work, "hostile.wrl")
    with open(hostile, "w") as f:
        f.write(f"#VRML V2.0 utf8\nDEF {HOSTILE} SpotLight {{ location 0 0 4 }}\n")
    grid = os.path.join(work, "grid-2000.csv")
    with open(grid, "w") as f:
        f.write("index,x,y,z\n")
        for j in range(40):
            for i in range(50):
                f.write(f"{j * 50 + i},{-4.9 + 0.2 * i:.3f},{-4.875 + 0.25 * j:.3f},0\n")

    # The server, on a free port of 127.0.0.1, quiet.
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *a):
            pass

    handler = functools.partial(Quiet, directory=site)
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    url = f"http://127.0.0.1:{server.server_address[1]}/index.html"

    profile = tempfile.mkdtemp(prefix="previs-chromium-")
    chromium = subprocess.Popen(
        ["chromium", "--headless=new", "--no-sandbox", "--disable-gpu-sandbox", "--use-angle=swiftshader",
         "--enable-unsafe-swiftshader", "--no-first-run", "--no-default-browser-check",
         "--disable-extensions", "--disable-background-networking", "--mute-audio",
         f"--user-data-dir={profile}", "--remote-debugging-port=0", "--window-size=1400,800",
         "about:blank"],
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        run(args, url, site, work, bad, hostile, grid, profile, chromium)
    finally:
        chromium.terminate()
        try:
            chromium.wait(timeout=10)
        except subprocess.TimeoutExpired:
            chromium.kill()
        server.shutdown()
        shutil.rmtree(profile, ignore_errors=True)


def run(args, url, site, work, bad, hostile, grid, profile, chromium):
    port_file = os.path.join(profile, "DevToolsActivePort")
    deadline = time.monotonic() + TIMEOUT
    while not os.path.exists(port_file) or not open(port_file).read().strip():
        if chromium.poll() is not None:
            fail(f"chromium exited ({chromium.returncode}): {chromium.stderr.read().decode()[-2000:]}")
        if time.monotonic() > deadline:
            fail("chromium did not open its DevTools port")
        time.sleep(0.1)
    port = open(port_file).read().split()[0]
    targets = json.load(urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=TIMEOUT))
    target = next(t for t in targets if t["type"] == "page")
    page = Page(Socket(target["webSocketDebuggerUrl"]))
    page.ws.call("Page.enable")
    page.ws.call("Runtime.enable")

    wasm_size = os.path.getsize(os.path.join(site, "previs.wasm"))
    page.ws.call("Page.navigate", url=url)
    page.wait("window.previs && previs.ready === true", "the page to load the module and the demo")
    load_ms = page.eval("previs.loadMs")
    timings = json.loads(page.eval("JSON.stringify(previs.timings)"))
    shown = page.snapshot()
    if shown["error"]:
        fail(f"the demo shows an error: {shown['error']}")

    # 1. The demo, tier fast: raw levels, then the linear bytes.
    reference, command = checker(args, args.scene, args.map, args.unit)
    compare("demo stage, fast levels", shown["raw"], reference, command)
    page.select("gamma", "0")
    reference, command = checker(args, args.scene, args.map, args.unit, ["--rgb8"])
    compare("demo stage, linear RGB8", page.snapshot()["bytes"], reference, command)
    page.select("gamma", "1")
    demo_frame = page.eval("previs.bench(30)")
    build_rs = page.eval("previs.buildRs()")
    for line in ['Bake::new("stage.wrl")', '.map(LedMap::new("leds.json").unit(Unit::Millimetre))', ".tier(Tier::Fast)"]:
        if line not in build_rs:
            fail(f"the build.rs lines lack {line!r}: {build_rs!r}")
    print("previs check: ok: the build.rs lines name the stage, the map and its unit")

    # The map saved as the bake reads it gives the checker the same LEDs, in metres.
    saved = os.path.join(work, "leds.points.json")
    with open(saved, "w") as f:
        f.write(page.eval("previs.savedMap()"))
    reference, command = checker(args, args.scene, saved, "m")
    compare("the saved map (metres), fast levels", shown["raw"], reference, command)

    # 2. Re-aim the light Centre (index 1) by dragging its aim point.
    start = page.eval("previs.handleScreen(1)")
    if not start:
        fail("the aim point of light 1 is not on screen")
    x, y = start
    page.mouse("mouseMoved", x, y, 0)
    page.mouse("mousePressed", x, y, 1)
    for k in range(1, 11):
        page.mouse("mouseMoved", x + 9 * k, y - 4 * k, 1)
    page.mouse("mouseReleased", x + 90, y - 40, 0)
    # Pointer events may be delivered with the next frame: wait for the page to have re-aimed.
    page.wait("previs.snapshot().aims.length > 0", "the drag to re-aim light 1")
    time.sleep(0.5)
    aimed = page.snapshot()
    if not aimed["aims"]:
        fail("the drag re-aimed no light")
    if aimed["raw"] == shown["raw"]:
        fail("the drag re-aimed a light but no LED changed")
    extra = [a for aim in aimed["aims"] for a in ("--aim", aim)]
    reference, command = checker(args, args.scene, args.map, args.unit, extra)
    compare("demo stage re-aimed by a drag, fast levels", aimed["raw"], reference, command)

    # 3. A scene with an error, through the picker: its position is shown.
    page.open_files(bad)
    error = page.snapshot()["error"]
    expected = "broken.wrl:5:1: expected a field value"
    if expected not in error:
        fail(f"the page shows {error!r}, not {expected!r}")
    print(f"previs check: ok: the error is shown: {error}")

    # 3b. A hostile name is shown as text: no element made of it, no script run.
    page.open_files(hostile)
    shown_names = page.eval("[...document.querySelectorAll('#labels .label')].map((e) => e.textContent)")
    if HOSTILE not in (shown_names or []):
        fail(f"the hostile light's name is not shown as text: {shown_names!r}")
    if page.eval("document.querySelectorAll('#labels img, #lights img').length > 0 || window.pwned === 1"):
        fail("a light's name was read as HTML")
    reference, command = checker(args, hostile, args.map, args.unit)
    compare("a hostile name's scene, fast levels", page.snapshot()["raw"], reference, command)

    # 3c. A gzip-compressed scene dropped on the page (a drop event carrying the file).
    import gzip
    packed = base64.b64encode(gzip.compress(open(args.scene, "rb").read())).decode()
    opened = page.eval("previs.snapshot().opened")
    page.eval("(() => { const b = atob('" + packed + "'), a = new Uint8Array(b.length);"
              " for (let i = 0; i < b.length; i++) a[i] = b.charCodeAt(i);"
              " const dt = new DataTransfer(); dt.items.add(new File([a], 'dropped.wrz'));"
              " document.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));"
              " return true; })()")
    page.wait(f"previs.snapshot().opened > {opened}", "the dropped file to open")
    dropped = page.snapshot()
    if dropped["scene"] != "dropped.wrz" or dropped["error"]:
        fail(f"the dropped gzip scene did not load: {dropped['scene']!r}, {dropped['error']!r}")
    compare("a dropped gzip scene, fast levels", dropped["raw"], shown["raw"], "spotlight map (the stage)")

    # 4. 2 000 LEDs, metres, through the picker, under the stage.
    page.select("unit", "m")
    page.open_files(os.path.abspath(args.scene), grid)
    big = page.snapshot()
    if big["error"] or big["leds"] != 2000:
        fail(f"the 2 000-LED map did not load: {big['error']!r}, {big['leds']} LEDs")
    reference, command = checker(args, args.scene, grid, "m")
    compare("2 000-LED map, fast levels", big["raw"], reference, command)
    big_frame = page.eval("previs.bench(30)")
    big_aim = page.eval("previs.benchAim(0, 10)")
    page.select("tier", "1")
    precise_frame = page.eval("previs.bench(10)")
    errors = {}
    for code, name in [("0", "fast"), ("1", "precise"), ("2", "libm"), ("3", "reference")]:
        page.select("tier", code)
        errors[name] = page.snapshot()["maxError"]
    if errors["reference"] != 0:
        fail(f"the reference's error view is not 0: {errors}")
    print("previs check: ok: every tier lights; largest |tier − reference| on the 2 000 LEDs: "
          + ", ".join(f"{k} {v:.2f} q" for k, v in errors.items()))
    page.select("tier", "0")
    # The re-aims of the bench leave light 0 aimed where it pointed: the levels stay the checker's
    # with the page's --aim.
    after = page.snapshot()
    extra = [a for aim in after["aims"] for a in ("--aim", aim)]
    reference, command = checker(args, args.scene, grid, "m", extra)
    compare("2 000-LED map after the re-aim bench, fast levels", after["raw"], reference, command)

    shot = page.ws.call("Page.captureScreenshot", format="png")
    with open(os.path.join(site, "screenshot.png"), "wb") as f:
        f.write(base64.b64decode(shot["data"]))

    print(f"previs check: module {wasm_size} bytes ({wasm_size / 1024:.0f} KiB)")
    t = timings
    print(f"previs check: page load, navigation to the demo lit: {load_ms:.0f} ms (scripts parsed at "
          f"{t['scriptTop']:.0f} ms; WebGL context {t['webgl'] - t['scriptTop']:.0f} ms; module decoded, "
          f"compiled and instantiated {t['instantiated'] - t['scriptStart']:.0f} ms; scene and map loaded and "
          f"compiled {t['loadCall']:.0f} ms; first lighting {t['firstRender']:.1f} ms; first draw and panels "
          f"{t['loaded'] - t['added'] - t['loadCall']:.0f} ms)")
    print(f"previs check: frame, demo stage ({len(shown['raw']) // 3} LEDs, 5 lights, fast): "
          f"{demo_frame['median']:.2f} ms (lighting alone {demo_frame['render']:.2f} ms)")
    print(f"previs check: 2 000-LED map opened and lit in {big['loadMs']:.0f} ms; frame, fast: "
          f"{big_frame['median']:.2f} ms (lighting alone {big_frame['render']:.2f} ms); "
          f"precise: {precise_frame['median']:.2f} ms; a drag's step (re-aim, reference, light, draw): {big_aim:.2f} ms")
    print(f"previs check: wrote {os.path.join(site, 'screenshot.png')}")
    print("previs check: passed")


if __name__ == "__main__":
    main()
