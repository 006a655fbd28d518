#!/usr/bin/env python3
"""eomc view in a real browser: Debian's headless Chromium opens each page that `eomc view` wrote,
the page must say data-status="ready" with no console error, no uncaught exception and no failed
load, the mouse over a body must show its name, and a screenshot at a fixed frame (URL hash) must match the stored image within a tolerance.

Usage: browser_test.py EOMC SOURCE_DIR SCRATCH_DIR [--update]  (--update rewrites the stored images)

Deterministic by construction: a fixed window (1200 x 800, device scale 1), software WebGL
(SwiftShader), animation paused at a fixed time given in the hash, the screenshot taken after the
viewer's first render; the comparison allows for SwiftShader's rounding at edges only:
a pixel differs when a channel differs by more than 40 of 255, and at most 1 % of the pixels may.

Chromium is driven over the DevTools protocol on a pipe (--remote-debugging-pipe): no port, no
network; one browser for every page.
"""
import base64
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

WIDTH, HEIGHT = 1200, 800
CHANNEL_TOLERANCE = 40     # of 255
PIXEL_FRACTION = 0.01      # of the pixels may differ by more

# (name, eomc view arguments relative to the source dir, hash)
CASES = [
    ("tractor_mode1", ["models/tractor.toml"], "#mode=1&t=0.25&paused&ex=2"),
    ("shuttle_slosh", ["models/shuttle.toml", "--set", "level1=0.983", "--set", "level3=0.983",
                       "--set", "level5=0.983", "--set", "level7=0.983"], "#mode=SLOSH&t=0.25&paused&ex=1"),
    ("tractor_bump", ["models/tractor.toml", "models/tractor/bump.toml"], "#case=soft&t=0.34&paused&ex=3&plot=x10"),
]


# The mouse over the tractor's chassis (in the stored screenshot) names it.
HOVER = {"tractor_mode1": (800, 320, "M5: main chassis")}


def hover(browser, session, x, y):
    browser.send("Input.dispatchMouseEvent", {"type": "mouseMoved", "x": x, "y": y}, session=session)
    return browser.send("Runtime.evaluate", {
        "expression": "(() => { const t = document.querySelector('.eomc-tip'); return t.style.display === 'block' ? t.textContent : ''; })()",
        "returnByValue": True}, session=session)["result"].get("value", "")


def find_chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


class Browser:
    """Chromium with the DevTools protocol on fds 3 (commands in) and 4 (replies out)."""

    def __init__(self, exe, profile):
        to_child_r, self.to_child = os.pipe()
        self.from_child, from_child_w = os.pipe()
        args = [exe, "--headless", "--no-sandbox", "--remote-debugging-pipe", f"--user-data-dir={profile}",
                "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--disable-gpu-rasterization",
                "--force-device-scale-factor=1", "--hide-scrollbars", "--no-first-run", "--no-default-browser-check",
                "--disable-extensions", "--disable-background-networking", "--disable-component-update",
                "--disable-sync", "--metrics-recording-only", "--mute-audio", "--font-render-hinting=none",
                f"--window-size={WIDTH},{HEIGHT}", "about:blank"]

        def fds():
            os.dup2(to_child_r, 3)
            os.dup2(from_child_w, 4)

        self.proc = subprocess.Popen(args, pass_fds=(3, 4), preexec_fn=fds, stdout=subprocess.DEVNULL,
                                     stderr=subprocess.DEVNULL)
        os.close(to_child_r)
        os.close(from_child_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []

    def send(self, method, params=None, session=None, timeout=60):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self.to_child, json.dumps(msg).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            reply = self.read(deadline)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def read(self, deadline):
        while b"\0" not in self.buffer:
            if time.monotonic() > deadline:
                raise TimeoutError("no answer from chromium")
            import select
            ready, _, _ = select.select([self.from_child], [], [], 1.0)
            if ready:
                chunk = os.read(self.from_child, 1 << 20)
                if not chunk:
                    raise RuntimeError("chromium closed the pipe")
                self.buffer += chunk
        msg, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(msg)

    def close(self):
        try:
            self.send("Browser.close", timeout=10)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


def open_page(browser, url):
    """Opens url in a new tab; returns (session, target, problems) once the viewer reports."""
    target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
    session = browser.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
    for domain in ("Page.enable", "Runtime.enable", "Log.enable"):
        browser.send(domain, session=session)
    browser.send("Emulation.setDeviceMetricsOverride",
                 {"width": WIDTH, "height": HEIGHT, "deviceScaleFactor": 1, "mobile": False}, session=session)
    browser.events.clear()
    browser.send("Page.navigate", {"url": url}, session=session)
    status = "loading"
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        status = browser.send("Runtime.evaluate", {
            "expression": "document.querySelector('.eomc-view') ? document.querySelector('.eomc-view').dataset.status : 'no page'",
            "returnByValue": True}, session=session)["result"].get("value", "")
        if status not in ("loading", "no page"):  # "no page": the navigation has not committed yet
            break
        time.sleep(0.2)
    problems = []
    if status != "ready":
        problems.append(f"status {status!r}")
    for e in browser.events:
        if e.get("sessionId") != session:
            continue
        method, params = e.get("method"), e.get("params", {})
        if method == "Runtime.exceptionThrown":
            problems.append("exception: " + json.dumps(params.get("exceptionDetails", {}))[:400])
        elif method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            problems.append("console.error: " + json.dumps(params.get("args", []))[:400])
        elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
            problems.append("log error: " + params["entry"].get("text", "")[:400])
    return session, target, problems


COMPARE = """
(async () => {
  const load = (b64) => new Promise((ok, fail) => { const i = new Image(); i.onload = () => ok(i); i.onerror = fail; i.src = 'data:image/png;base64,' + b64; });
  const [a, b] = await Promise.all([load(__A__), load(__B__)]);
  if (a.width !== b.width || a.height !== b.height) return 1;
  const pixels = (img) => { const c = document.createElement('canvas'); c.width = img.width; c.height = img.height;
    const g = c.getContext('2d'); g.drawImage(img, 0, 0); return g.getImageData(0, 0, img.width, img.height).data; };
  const pa = pixels(a), pb = pixels(b);
  let bad = 0;
  for (let i = 0; i < pa.length; i += 4)
    if (Math.abs(pa[i] - pb[i]) > __TOL__ || Math.abs(pa[i + 1] - pb[i + 1]) > __TOL__ || Math.abs(pa[i + 2] - pb[i + 2]) > __TOL__) ++bad;
  return bad / (a.width * a.height);
})()
"""


def differing_fraction(browser, png_a, png_b):
    """The fraction of pixels of which a channel differs by more than CHANNEL_TOLERANCE, decoded by
    the browser itself (a blank tab, no network)."""
    target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
    session = browser.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
    expression = (COMPARE.replace("__A__", json.dumps(base64.b64encode(png_a).decode()))
                  .replace("__B__", json.dumps(base64.b64encode(png_b).decode()))
                  .replace("__TOL__", str(CHANNEL_TOLERANCE)))
    result = browser.send("Runtime.evaluate", {"expression": expression, "awaitPromise": True, "returnByValue": True},
                          session=session)
    browser.send("Target.closeTarget", {"targetId": target})
    if "exceptionDetails" in result:
        raise RuntimeError("image comparison failed: " + json.dumps(result["exceptionDetails"])[:400])
    return float(result["result"]["value"])


def main():
    if len(sys.argv) < 4:
        print(__doc__)
        return 2
    eomc, source, scratch = sys.argv[1:4]
    update = "--update" in sys.argv[4:]
    stored = os.path.join(source, "tests", "data", "view")
    exe = find_chromium()
    if not exe:
        print("browser_test: chromium not found (scripts/setup.sh installs Debian's chromium)")
        return 1
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    failures, passed = [], 0
    profile = tempfile.mkdtemp(prefix="eomc-view-chromium-")
    browser = Browser(exe, profile)
    try:
        browser.send("Target.setDiscoverTargets", {"discover": False})
        for name, args, fragment in CASES:
            out = os.path.join(scratch, name)
            run = subprocess.run([eomc, "view", *args, "-o", out], cwd=source, capture_output=True, text=True)
            if run.returncode != 0:
                failures.append(f"{name}: eomc view exited {run.returncode}: {run.stderr.strip()[:600]}")
                continue
            page = [f for f in os.listdir(out) if f.endswith(".html")][0]
            if "SLOSH" in fragment:
                fragment = fragment.replace("SLOSH", str(slosh_mode(os.path.join(out, page))))
            url = "file://" + os.path.join(out, page) + fragment
            session, target, problems = open_page(browser, url)
            shot = base64.b64decode(browser.send("Page.captureScreenshot", {"format": "png"}, session=session)["data"])
            if name in HOVER and not problems:  # after the screenshot: the name box would be in it
                x, y, expected = HOVER[name]
                label = hover(browser, session, x, y)
                if expected not in label:
                    problems.append(f"hover at ({x}, {y}) shows {label!r}, not a name with {expected!r}")
                else:
                    print(f"{name}: hover at ({x}, {y}) names {label!r}")
            browser.send("Target.closeTarget", {"targetId": target})
            with open(os.path.join(scratch, name + ".png"), "wb") as f:
                f.write(shot)
            reference = os.path.join(stored, name + ".png")
            if update:
                os.makedirs(stored, exist_ok=True)
                with open(reference, "wb") as f:
                    f.write(shot)
            if problems:
                failures.append(f"{name}: " + "; ".join(problems))
                continue
            if not os.path.exists(reference):
                failures.append(f"{name}: no stored image {reference} (run with --update and look at it)")
                continue
            with open(reference, "rb") as f:
                fraction = differing_fraction(browser, shot, f.read())
            if fraction > PIXEL_FRACTION:
                failures.append(f"{name}: {100 * fraction:.2f} % of the pixels differ from {reference} "
                                f"(at most {100 * PIXEL_FRACTION:g} %); the screenshot is {os.path.join(scratch, name + '.png')}")
                continue
            print(f"{name}: ready, no console error, {100 * fraction:.3f} % of the pixels differ")
            passed += 1
    finally:
        browser.close()
        shutil.rmtree(profile, ignore_errors=True)
    for f in failures:
        print("FAIL " + f)
    print(f"{passed} passed, {len(failures)} failed")
    return 0 if not failures else 1


def slosh_mode(page):
    """The first mode whose largest component is a slosh coordinate (1-based), from the page's scene."""
    text = open(page, encoding="utf-8").read()
    start = text.index('data-eomc="scene">') + len('data-eomc="scene">')
    scene = json.loads(text[start:text.index("</script>", start)])
    for i, m in enumerate(scene["cases"][0]["modes"]):
        if not m["zero_mode"] and m["dominant"][0][0].startswith(("eta", "zeta", "xi")):
            return i + 1
    raise RuntimeError("no slosh mode in the shuttle's scene")


if __name__ == "__main__":
    sys.exit(main())
