#!/usr/bin/python3
"""ruda explore in a real browser: headless Chromium driven over the DevTools protocol.

  explorer_browser_test.py RUDA SWEEP OUT [--elites 15000]

SWEEP is a finished `ruda sweep` folder (the fixture, a real small sweep). The test
  1. writes the explorer of one of its runs (with videos) and of the whole sweep;
  2. opens each page from disk (file://) and fails on any console error, uncaught exception or
     error log entry;
  3. checks the run page's scatter draws one mark per elite (the count the page's draw loop
     keeps, against archive/archive.csv read here), hovers and clicks a mark with
     Input.dispatchMouseEvent at its screen position, and checks the elite's video element is
     shown with a source that exists and that the browser can play (readyState >= 1, no error);
     an elite without a video shows the `ruda render --select index:N` command instead;
  4. makes a 15 000-elite run folder from the fixture run (archive/*.npy rows tiled with
     seeded jitter on the descriptors and poses, written with numpy in the same format;
     index.json, archive.csv and summary.json's archive_size updated) and checks its page opens
     in under 2 s (performance.now() once the scatter is drawn and painted, from navigation
     start);
  5. writes a screenshot of each page (Page.captureScreenshot) into OUT.
Exits 77 (skipped) when chromium is not installed; 1 on any failure.
"""
import base64
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.parse
import urllib.request

SKIP = 77


def fail(message):
    print("FAIL: " + message, flush=True)
    sys.exit(1)


class Browser:
    """headless Chromium and one page, spoken to over the DevTools protocol"""

    def __init__(self, profile):
        import websocket  # Debian's python3-websocket

        self.process = subprocess.Popen(
            ["chromium", "--headless=new", "--no-sandbox", "--remote-debugging-port=0",
             "--user-data-dir=" + profile, "--window-size=1300,1000", "--hide-scrollbars",
             "--mute-audio", "--no-first-run", "--disable-gpu", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        port_file = os.path.join(profile, "DevToolsActivePort")
        for _ in range(300):
            if os.path.exists(port_file) and len(open(port_file).read().split("\n")) >= 2:
                break
            time.sleep(0.1)
        else:
            self.close()
            fail("chromium wrote no DevToolsActivePort")
        port = open(port_file).read().split("\n")[0].strip()
        pages = []
        for _ in range(100):
            targets = json.load(urllib.request.urlopen("http://127.0.0.1:%s/json/list" % port))
            pages = [t for t in targets if t.get("type") == "page"]
            if pages:
                break
            time.sleep(0.1)
        if not pages:
            fail("chromium has no page target")
        self.ws = websocket.create_connection(pages[0]["webSocketDebuggerUrl"], timeout=60,
                                              suppress_origin=True)
        self.next_id = 0
        self.events = []
        for domain in ("Page", "Runtime", "Log"):
            self.send(domain + ".enable")
        self.send("Emulation.setDeviceMetricsOverride",
                  {"width": 1280, "height": 900, "deviceScaleFactor": 1, "mobile": False})

    def send(self, method, params=None):
        self.next_id += 1
        mine = self.next_id
        self.ws.send(json.dumps({"id": mine, "method": method, "params": params or {}}))
        while True:
            message = json.loads(self.ws.recv())
            if message.get("id") == mine:
                if "error" in message:
                    fail("%s: %s" % (method, message["error"]))
                return message.get("result", {})
            if "method" in message:
                self.events.append(message)

    def pump(self, seconds):
        """collects the events that arrive within `seconds`"""
        import websocket

        end = time.time() + seconds
        while time.time() < end:
            self.ws.settimeout(max(0.01, end - time.time()))
            try:
                message = json.loads(self.ws.recv())
            except websocket.WebSocketTimeoutException:
                break
            if "method" in message:
                self.events.append(message)
        self.ws.settimeout(60)

    def evaluate(self, expression):
        r = self.send("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                           "awaitPromise": True})
        if "exceptionDetails" in r:
            fail("evaluating %s: %s" % (expression, r["exceptionDetails"]))
        return r["result"].get("value")

    def open(self, path):
        """navigates to the file and waits until the page says it is ready"""
        self.events = []
        self.send("Page.navigate", {"url": "file://" + urllib.parse.quote(os.path.abspath(path))})
        for _ in range(300):
            if self.evaluate("document.body && document.body.dataset.ready") == "1":
                break
            time.sleep(0.05)
        else:
            self.check_errors(path)
            fail(path + " never became ready")
        self.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        self.pump(0.5)

    def click(self, x, y):
        for kind in ("mouseMoved", "mousePressed", "mouseReleased"):
            self.send("Input.dispatchMouseEvent", {"type": kind, "x": x, "y": y, "button": "left",
                                                   "clickCount": 1})

    def check_errors(self, what):
        errors = []
        for e in self.events:
            m, p = e["method"], e.get("params", {})
            if m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                errors.append("console.%s: %s" % (p["type"], [a.get("value", a.get("description")) for a in p.get("args", [])]))
            elif m == "Runtime.exceptionThrown":
                d = p.get("exceptionDetails", {})
                errors.append("exception: %s" % d.get("exception", {}).get("description", d.get("text")))
            elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
                errors.append("log: %s (%s)" % (p["entry"].get("text"), p["entry"].get("url", "")))
        if errors:
            fail(what + ": " + "; ".join(errors))

    def screenshot(self, path):
        data = self.send("Page.captureScreenshot", {"format": "png", "captureBeyondViewport": False})["data"]
        with open(path, "wb") as f:
            f.write(base64.b64decode(data))

    def close(self):
        try:
            self.process.terminate()
            self.process.wait(timeout=10)
        except Exception:
            self.process.kill()


def explore(ruda, source, out, videos):
    r = subprocess.run([ruda, "explore", source, "--out", out, "--videos", str(videos)],
                       capture_output=True, text=True)
    print(r.stdout, end="", flush=True)
    if r.returncode != 0:
        fail("ruda explore %s: %s" % (source, r.stderr.strip()))
    return r.stdout


def archive_rows(run):
    with open(os.path.join(run, "archive", "archive.csv")) as f:
        return sum(1 for _ in csv.reader(f)) - 1


def make_large_run(source, dest, elites):
    """a run folder of `elites` elites in the real format, from source's archive tiled with
    seeded jitter (load-time test only)"""
    import numpy as np

    shutil.rmtree(dest, ignore_errors=True)
    os.makedirs(os.path.join(dest, "archive"))
    for name in ("config.json", "progress.csv"):
        shutil.copy(os.path.join(source, name), dest)
    index = json.load(open(os.path.join(source, "archive", "index.json")))
    n = index["elites"]
    rows = np.arange(elites) % n
    rng = np.random.RandomState(0)
    arrays = {}
    for key, spec in index["files"].items():
        a = np.load(os.path.join(source, "archive", spec["file"]))
        if key == "buffer_descriptors":
            arrays[key] = a
            continue
        b = a[rows].copy()
        if key in ("descriptors", "final_pose", "final_pose_initial"):
            b = b + rng.normal(0, 0.05, b.shape)
        if key == "ids":
            b = np.arange(elites, dtype=np.int64)
        if key == "in_buffer":
            b = (rows == np.arange(elites)) * a[rows]  # only the original members
            b = b.astype(np.uint8)
        arrays[key] = b
        spec["shape"] = list(b.shape)
        np.save(os.path.join(dest, "archive", spec["file"]), b)
    index["elites"] = elites
    json.dump(index, open(os.path.join(dest, "archive", "index.json"), "w"), indent=2)
    with open(os.path.join(source, "archive", "archive.csv")) as f:
        header = f.readline().strip().split(",")
    with open(os.path.join(dest, "archive", "archive.csv"), "w") as f:
        f.write(",".join(header) + "\n")
        # the scalar columns as the run writes them (pandas reads them back)
        cols = {"id": arrays["ids"], "fitness": arrays["fitness"], "in_buffer": arrays["in_buffer"]}
        pose, pose0 = arrays["final_pose"], arrays["final_pose_initial"]
        for k, name in enumerate(("x", "y", "z", "roll", "pitch", "yaw")):
            cols[name] = pose[:, k]
        cols["up_z"] = arrays["up_z"]
        for k, name in ((0, "x_initial"), (1, "y_initial"), (5, "yaw_initial")):
            cols[name] = pose0[:, k]
        for k in range(6):
            cols["duty_factor_%d" % k] = arrays["duty_factor"][:, k]
        for k, name in enumerate(("roll_above", "roll_below", "pitch_above", "pitch_below", "yaw_above", "yaw_below")):
            cols[name] = arrays["body_orientation"][:, k]
        cols["max_joint_speed"] = arrays["servo_extremes"][:, 0]
        cols["max_joint_torque"] = arrays["servo_extremes"][:, 1]
        for k in range(arrays["descriptors"].shape[1]):
            cols["descriptor_%d" % k] = arrays["descriptors"][:, k]
        for i in range(elites):
            f.write(",".join("" if (isinstance(cols[h][i], float) and np.isnan(cols[h][i])) else
                             repr(cols[h][i].item()) for h in header) + "\n")
    summary = json.load(open(os.path.join(source, "summary.json")))
    summary["archive_size"] = elites
    json.dump(summary, open(os.path.join(dest, "summary.json"), "w"), indent=2, sort_keys=True)


def main():
    args = sys.argv[1:]
    elites = 15000
    if "--elites" in args:
        k = args.index("--elites")
        elites = int(args[k + 1])
        del args[k:k + 2]
    if len(args) != 3:
        print(__doc__)
        return 2
    ruda, sweep, out = args
    if shutil.which("chromium") is None:
        print("SKIP: chromium is not installed (apt-get install chromium python3-websocket)")
        return SKIP
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    runs = sorted(d for d in os.listdir(os.path.join(sweep, "runs"))
                  if os.path.exists(os.path.join(sweep, "runs", d, "summary.json")))
    if not runs:
        fail(sweep + " has no finished run")
    # the run with a relevance buffer when there is one, for its marks
    run = os.path.join(sweep, "runs", next((r for r in runs if "-ruda-" in r), runs[0]))

    # the pages
    explore(ruda, run, os.path.join(out, "run"), 2)
    explore(ruda, sweep, os.path.join(out, "sweep"), 0)
    large = os.path.join(out, "large-run")
    make_large_run(run, large, elites)
    explore(ruda, large, os.path.join(out, "large"), 0)

    profile = tempfile.mkdtemp(prefix="ruda-chromium-")
    browser = Browser(profile)
    try:
        # the run page: marks, hover, click
        page = os.path.join(out, "run", "index.html")
        browser.open(page)
        browser.check_errors(page)
        marks, expected = browser.evaluate("RUDA_EXPLORER.marks()"), archive_rows(run)
        if marks != expected:
            fail("run page: %s marks drawn, archive.csv has %d elites" % (marks, expected))
        print("run page: %d marks for %d elites" % (marks, expected))
        rendered = browser.evaluate("!/without rendering/.test(RUDA_DATA.video_note)")
        target = browser.evaluate(
            "Object.keys(RUDA_DATA.videos).map(Number).find(r => { const p = RUDA_EXPLORER.markPosition(r);"
            " return RUDA_EXPLORER.hitTest(p.x, p.y) === r; })")
        if rendered:
            if target is None:
                fail("run page: no elite with a video can be clicked (videos: %s)" %
                     browser.evaluate("JSON.stringify(RUDA_DATA.videos)"))
            pos = browser.evaluate("RUDA_EXPLORER.markPosition(%d)" % target)
            browser.send("Input.dispatchMouseEvent", {"type": "mouseMoved", "x": pos["x"], "y": pos["y"]})
            if browser.evaluate("document.getElementById('tooltip').hidden"):
                fail("run page: hovering elite %d shows no numbers" % target)
            browser.click(pos["x"], pos["y"])
            if browser.evaluate("document.getElementById('elite').dataset.row") != str(target):
                fail("run page: clicking elite %d's mark did not select it" % target)
            src = browser.evaluate("document.getElementById('elite-video') && document.getElementById('elite-video').src")
            if not src:
                fail("run page: elite %d shows no video element" % target)
            video_path = urllib.parse.unquote(urllib.parse.urlparse(src).path)
            if not os.path.isfile(video_path):
                fail("run page: the video %s does not exist" % video_path)
            can = browser.evaluate("document.getElementById('elite-video').canPlayType('video/mp4; codecs=\"avc1.64001e\"')")
            state = None
            for _ in range(100):
                state = browser.evaluate("(v => [v.readyState, v.error && v.error.message])(document.getElementById('elite-video'))")
                if state[0] >= 1 or state[1]:
                    break
                time.sleep(0.1)
            if state[1] or state[0] < 1:
                fail("run page: video %s not playable (readyState %s, error %s, canPlayType %r)" %
                     (video_path, state[0], state[1], can))
            print("run page: clicked elite %d, video %s readyState %d, canPlayType %r" %
                  (target, os.path.basename(video_path), state[0], can))
        else:
            print("run page: this ruda renders no videos; checking the render command instead")
        # an elite without a video names the command that renders it
        plain = browser.evaluate("[...Array(RUDA_EXPLORER.marks()).keys()].find(r => !(r in RUDA_DATA.videos) &&"
                                 " (p => RUDA_EXPLORER.hitTest(p.x, p.y) === r)(RUDA_EXPLORER.markPosition(r)))")
        if plain is not None:
            pos = browser.evaluate("RUDA_EXPLORER.markPosition(%d)" % plain)
            browser.click(pos["x"], pos["y"])
            text = browser.evaluate("document.getElementById('elite').textContent")
            if "--select index:%d" % plain not in text or browser.evaluate("!!document.getElementById('elite-video')"):
                fail("run page: elite %d without a video does not name its render command: %s" % (plain, text))
        if target is not None and rendered:
            pos = browser.evaluate("RUDA_EXPLORER.markPosition(%d)" % target)
            browser.click(pos["x"], pos["y"])
            browser.pump(1.0)
        browser.send("Input.dispatchMouseEvent", {"type": "mouseMoved", "x": 2, "y": 2})
        browser.check_errors(page)
        browser.screenshot(os.path.join(out, "run-page.png"))

        # the sweep page: runs linked, curves and report drawn
        page = os.path.join(out, "sweep", "index.html")
        browser.open(page)
        browser.check_errors(page)
        links = browser.evaluate("[...document.querySelectorAll('#runs a')].map(a => a.getAttribute('href'))")
        if len(links) != len(runs):
            fail("sweep page: %d run links for %d runs" % (len(links), len(runs)))
        for link in links:
            if not os.path.isfile(os.path.join(out, "sweep", link)):
                fail("sweep page: link %s names no page" % link)
        charts = browser.evaluate("document.querySelectorAll('#curves canvas').length")
        if charts < 1:
            fail("sweep page: no per-group curves")
        tables = browser.evaluate("document.querySelectorAll('#report table').length")
        print("sweep page: %d run links, %d curve charts, %d report tables" % (len(links), charts, tables))
        browser.screenshot(os.path.join(out, "sweep-page.png"))
        # a run page under the sweep
        browser.open(os.path.join(out, "sweep", links[0]))
        browser.check_errors(links[0])

        # names and reports are data, never code: a sweep folder named with a line break,
        # U+2028 and script text, its report holding a javascript: link, a way up and a remote
        # image; its pages load with no error and run nothing
        hostile = os.path.join(out, "odd\nwindow.RUDA_PWNED=1;//\u2028window.RUDA_PWNED=2;//<!--'\"`")
        shutil.copytree(sweep, hostile, ignore=shutil.ignore_patterns("explorer", "videos"))
        with open(os.path.join(hostile, "analysis", "report.md"), "a") as f:
            f.write("\n[click](javascript:window.RUDA_PWNED=3) [up](../up.html) [spaced]( JavaScript:x)\n\n"
                    "![remote](http://127.0.0.1:9/remote.png)\n")
        explore(ruda, hostile, os.path.join(hostile, "page"), 0)
        page = os.path.join(hostile, "page", "index.html")
        pages = [page, os.path.join(hostile, "page", links[0])]
        for p in pages:
            browser.open(p)
            browser.check_errors(p)
            if browser.evaluate("typeof window.RUDA_PWNED") != "undefined":
                fail("a folder's name ran as script on %r" % p)
        browser.open(page)
        hrefs = browser.evaluate("[...document.querySelectorAll('#report a')].map(a => a.getAttribute('href'))")
        srcs = browser.evaluate("[...document.querySelectorAll('#report img')].map(i => i.getAttribute('src'))")
        if any(":" in h or ".." in h for h in hrefs) or any(":" in v for v in srcs):
            fail("sweep page: the report links outside its folder: %s %s" % (hrefs, srcs))
        if browser.evaluate("typeof window.RUDA_PWNED") != "undefined":
            fail("the report's link ran")
        print("hostile names: %d pages loaded, no script ran; report links %d, images %d, all local" %
              (len(pages), len(hrefs), len(srcs)))
        shutil.rmtree(hostile, ignore_errors=True)

        # the large run: load time
        page = os.path.join(out, "large", "index.html")
        times, readies = [], []
        for _ in range(3):
            browser.open(page)
            browser.check_errors(page)
            times.append(browser.evaluate("RUDA_EXPLORER.paintedMs"))
            readies.append(browser.evaluate("RUDA_EXPLORER.readyMs"))
            marks = browser.evaluate("RUDA_EXPLORER.marks()")
            if marks != elites:
                fail("large run page: %s marks for %d elites" % (marks, elites))
        print("large run page: %d marks; scatter painted at %s ms, elite details loaded at %s ms "
              "from navigation start (3 loads)" % (elites, ", ".join("%.0f" % t for t in times),
                                                    ", ".join("%.0f" % t for t in readies)))
        if max(times) >= 2000:
            fail("large run page: %d elites took %.0f ms to open (limit 2000)" % (elites, max(times)))
        browser.screenshot(os.path.join(out, "large-run-page.png"))
    finally:
        browser.close()
        shutil.rmtree(profile, ignore_errors=True)
        shutil.rmtree(large, ignore_errors=True)  # 110 MB of generated .npy; its page stays
    print("PASS: explorer pages in chromium; screenshots in " + out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
