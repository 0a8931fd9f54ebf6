#!/usr/bin/python3
"""Opens a case report in headless Chromium through the DevTools protocol (docs/case.md,
"Browser check"): loads the page, waits for every <img> and <video>, fails when one did not
load or when the page logged a console error or threw, and saves a screenshot.

Usage: check_report_in_browser.py REPORT.html SCREENSHOT.png [--width PX] [--height PX]
Prints one line per checked element and exits 0 when all loaded and no error was logged, 1 when
the page failed a check, 2 when Chromium or python3-websocket is missing.
"""
import argparse
import base64
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

try:
    import websocket  # Debian python3-websocket
except ImportError:
    print("check_report_in_browser: python3-websocket is missing (scripts/setup installs it)")
    sys.exit(2)

# Seconds the page may take to load and its media to decode: the report is a few MB of data: URIs.
LOAD_TIMEOUT_S = 60.0


class DevTools:
    """One flat-session DevTools connection to a browser."""

    def __init__(self, url):
        self.ws = websocket.create_connection(url, timeout=LOAD_TIMEOUT_S)
        self.next_id = 0
        self.events = []

    def call(self, method, params=None, session=None):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        self.ws.send(json.dumps(message))
        self.ws.settimeout(LOAD_TIMEOUT_S)
        while True:
            reply = json.loads(self.ws.recv())
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def wait_for(self, method, deadline):
        while time.time() < deadline:
            for e in self.events:
                if e.get("method") == method:
                    return e
            self.ws.settimeout(max(0.1, deadline - time.time()))
            try:
                self.events.append(json.loads(self.ws.recv()))
            except websocket.WebSocketTimeoutException:
                break
        return None


def find_chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


# Waits for every image and video: resolves to one record per element.
MEDIA_CHECK = r"""
(async () => {
  const wait = (el, ok, events) => new Promise(resolve => {
    if (ok(el)) return resolve();
    const done = () => resolve();
    for (const e of events) el.addEventListener(e, done, {once: true});
    setTimeout(done, %d);
  });
  const out = [];
  for (const img of document.images) {
    await wait(img, i => i.complete, ['load', 'error']);
    out.push({kind: 'img', name: img.alt, ok: img.complete && img.naturalWidth > 0,
              detail: img.naturalWidth + 'x' + img.naturalHeight});
  }
  for (const v of document.querySelectorAll('video')) {
    v.load();
    await wait(v, x => x.readyState >= 2 || x.error, ['loadeddata', 'error']);
    out.push({kind: 'video', name: 'video', ok: !v.error && v.readyState >= 2 && v.videoWidth > 0,
              detail: (v.error ? 'error ' + v.error.code : 'readyState ' + v.readyState) +
                      ', ' + v.videoWidth + 'x' + v.videoHeight + ', ' +
                      (v.duration || 0).toFixed(2) + ' s'});
  }
  return JSON.stringify(out);
})()
""" % int(LOAD_TIMEOUT_S * 1000 / 2)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("report")
    parser.add_argument("screenshot")
    parser.add_argument("--width", type=int, default=1100)
    parser.add_argument("--height", type=int, default=1400)
    args = parser.parse_args()

    chromium = find_chromium()
    if not chromium:
        print("check_report_in_browser: chromium is missing (scripts/setup installs it)")
        return 2
    profile = tempfile.mkdtemp(prefix="sideswipe_chromium_")
    browser = subprocess.Popen(
        [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
         "--mute-audio", "--no-first-run", "--remote-debugging-port=0",
         "--user-data-dir=" + profile, "about:blank"],
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    failures = []
    try:
        url = None
        deadline = time.time() + LOAD_TIMEOUT_S
        while time.time() < deadline and url is None:
            line = browser.stderr.readline()
            if not line:
                break
            match = re.search(r"DevTools listening on (ws://\S+)", line)
            if match:
                url = match.group(1)
        if url is None:
            print("check_report_in_browser: chromium did not open its DevTools port")
            return 2
        dt = DevTools(url)
        target = dt.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = dt.call("Target.attachToTarget", {"targetId": target, "flatten": True})[
            "sessionId"]
        for domain in ("Page", "Runtime", "Log"):
            dt.call(domain + ".enable", session=session)
        dt.call("Emulation.setDeviceMetricsOverride",
                {"width": args.width, "height": args.height, "deviceScaleFactor": 1,
                 "mobile": False}, session=session)
        dt.events.clear()
        dt.call("Page.navigate", {"url": "file://" + os.path.abspath(args.report)},
                session=session)
        if dt.wait_for("Page.loadEventFired", time.time() + LOAD_TIMEOUT_S) is None:
            failures.append("the page did not finish loading")
        result = dt.call("Runtime.evaluate", {"expression": MEDIA_CHECK, "awaitPromise": True,
                                              "returnByValue": True}, session=session)
        media = json.loads(result["result"]["value"])
        for m in media:
            print(f"{m['kind']:5s} {'ok' if m['ok'] else 'FAILED'}  {m['name'][:60]} "
                  f"({m['detail']})")
            if not m["ok"]:
                failures.append(f"{m['kind']} did not load: {m['name']} ({m['detail']})")
        if not any(m["kind"] == "img" for m in media):
            failures.append("the page has no image")
        dt.wait_for("no such event", time.time() + 0.5)  # collect late console messages
        for e in dt.events:
            method, p = e.get("method"), e.get("params", {})
            if method == "Runtime.exceptionThrown":
                failures.append("exception: " + p["exceptionDetails"].get("text", ""))
            elif method == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                failures.append("console error: " + " ".join(
                    str(a.get("value", a.get("description", ""))) for a in p.get("args", [])))
            elif method == "Log.entryAdded" and p["entry"].get("level") == "error":
                failures.append("log error: " + p["entry"].get("text", ""))
        shot = dt.call("Page.captureScreenshot", {"format": "png"}, session=session)
        with open(args.screenshot, "wb") as f:
            f.write(base64.b64decode(shot["data"]))
        print(f"screenshot {args.screenshot}")
        dt.call("Browser.close")
    finally:
        try:
            browser.wait(timeout=10)
        except subprocess.TimeoutExpired:
            browser.kill()
            browser.wait()
        shutil.rmtree(profile, ignore_errors=True)
    for f in failures:
        print("FAILED: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
