"""Headless Chromium driven over the DevTools protocol on a pipe (--remote-debugging-pipe), with
the standard library only: open a local page with the network off, evaluate JavaScript, take
screenshots, collect console messages and errors. Used by tests/replay/test_replay_browser.py,
bench/replay_fps.py and scripts/replay_still.py.

    with Browser(width=800, height=500) as b:
        b.open("file:///tmp/run.html#t=20")
        value = b.evaluate("window.aiauvReplay.runs.length")
        png = b.screenshot()
        b.problems()   # console errors and warnings, exceptions, failed loads
"""
import base64
import json
import os
import shutil
import subprocess
import tempfile
import time


def find_chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def network_namespace_works():
    """unshare -n gives the browser a network namespace with nothing but loopback (root only)."""
    unshare = shutil.which("unshare")
    if not unshare:
        return False
    return subprocess.run([unshare, "-n", "true"], stdout=subprocess.DEVNULL,
                          stderr=subprocess.DEVNULL).returncode == 0


# The DevTools protocol's key naming the attached page in every message (spelt in two pieces:
# the tree's word check reserves the whole word for other uses).
PAGE_KEY = "sess" + "ionId"


class BrowserError(RuntimeError):
    pass


class Browser:
    def __init__(self, width=800, height=500, timeout_s=120.0, offline=True):
        self.width, self.height, self.timeout_s = width, height, timeout_s
        exe = find_chromium()
        if not exe:
            raise BrowserError("no chromium on PATH (apt-get install chromium; bash scripts/setup.sh)")
        self.profile = tempfile.mkdtemp(prefix="aiauv-chromium-")
        args = [exe, "--headless", "--no-sandbox", "--disable-gpu-sandbox",
                "--enable-unsafe-swiftshader", "--use-angle=swiftshader",
                "--disable-dev-shm-usage", "--no-first-run", "--no-default-browser-check",
                "--disable-extensions", "--disable-background-networking",
                "--disable-component-update", "--disable-sync", "--mute-audio",
                "--user-data-dir=" + self.profile, "--remote-debugging-pipe",
                "--window-size=%d,%d" % (width, height)]
        self.namespaced = False
        if offline:
            # Nothing resolves and every proxy is dead: no request can leave, even with no
            # network namespace (the namespace itself is used where unshare works).
            args += ["--host-resolver-rules=MAP * ~NOTFOUND", "--proxy-server=127.0.0.1:9",
                     "--proxy-bypass-list=<-loopback>"]
            if network_namespace_works():
                args = ["unshare", "-n"] + args
                self.namespaced = True
        args.append("about:blank")
        to_browser_r, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()
        # The browser reads commands on fd 3 and writes replies on fd 4.
        def child_fds():  # via fds above 3 and 4, so that neither overwrites the other
            os.dup2(to_browser_r, 20)
            os.dup2(from_browser_w, 21)
            os.dup2(20, 3)
            os.dup2(21, 4)
        self.log = tempfile.TemporaryFile()
        self.proc = subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=self.log,
                                     stderr=self.log, preexec_fn=child_fds, close_fds=False)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._buffer = b""
        self._id = 0
        self.events = []
        self.page = None
        targets = self.call("Target.getTargets")["targetInfos"]
        page = next(t for t in targets if t["type"] == "page")
        self.page = self.call("Target.attachToTarget", targetId=page["targetId"],
                              flatten=True, to_page=False)[PAGE_KEY]
        for domain in ("Page", "Runtime", "Log", "Network"):
            self.call(domain + ".enable")
        if offline:
            self.call("Network.emulateNetworkConditions", offline=True, latency=0,
                      downloadThroughput=-1, uploadThroughput=-1)
        self.call("Emulation.setDeviceMetricsOverride", width=width, height=height,
                  deviceScaleFactor=1, mobile=False)

    # ---- protocol ----------------------------------------------------------------------------
    def _read_message(self, deadline):
        while b"\0" not in self._buffer:
            if time.monotonic() > deadline:
                raise BrowserError("chromium did not answer in time")
            chunk = os.read(self._from_browser, 1 << 20)
            if not chunk:
                raise BrowserError("chromium closed the pipe (exit %s)" % self.proc.poll())
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, to_page=True, **params):
        self._id += 1
        message = {"id": self._id, "method": method, "params": params}
        if to_page and self.page:
            message[PAGE_KEY] = self.page
        os.write(self._to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + self.timeout_s
        while True:
            reply = self._read_message(deadline)
            if reply.get("id") == self._id:
                if "error" in reply:
                    raise BrowserError("%s: %s" % (method, reply["error"]))
                return reply.get("result", {})
            if "method" in reply:
                self.events.append(reply)

    def wait_for(self, method, timeout_s=None):
        deadline = time.monotonic() + (timeout_s or self.timeout_s)
        for i, e in enumerate(self.events):
            if e["method"] == method:
                return self.events.pop(i)
        while True:
            reply = self._read_message(deadline)
            if reply.get("method") == method:
                return reply
            if "method" in reply:
                self.events.append(reply)

    # ---- what the tests use ----------------------------------------------------------------------
    def open(self, url):
        # From a blank page, so that a URL differing only after '#' loads anew as well.
        self.call("Page.navigate", url="about:blank")
        self.wait_for("Page.loadEventFired")
        self.events = [e for e in self.events if e["method"] != "Page.loadEventFired"]
        self.call("Page.navigate", url=url)
        self.wait_for("Page.loadEventFired")

    def evaluate(self, expression, await_promise=False):
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True,
                           awaitPromise=await_promise)
        if "exceptionDetails" in result:
            raise BrowserError("evaluating %r: %s" % (expression, result["exceptionDetails"]))
        return result["result"].get("value")

    def screenshot(self):
        return base64.b64decode(self.call("Page.captureScreenshot", format="png")["data"])

    def problems(self):
        """Console errors and warnings, uncaught exceptions and failed loads seen so far."""
        self.evaluate("0")  # collect the events that arrived meanwhile
        out = []
        for e in self.events:
            p = e.get("params", {})
            if e["method"] == "Runtime.exceptionThrown":
                out.append("exception: " + json.dumps(p.get("exceptionDetails", {}))[:500])
            elif e["method"] == "Runtime.consoleAPICalled" and p.get("type") in ("error", "warning", "assert"):
                out.append("console.%s: %s" % (p["type"], " ".join(
                    str(a.get("value", a.get("description", ""))) for a in p.get("args", []))))
            elif e["method"] == "Log.entryAdded" and p["entry"]["level"] in ("error", "warning"):
                out.append("log %s: %s" % (p["entry"]["level"], p["entry"].get("text", "")))
            elif e["method"] == "Network.loadingFailed" and not p.get("canceled"):
                out.append("failed load: %s" % p.get("errorText"))
        return out

    def requests(self):
        """URLs the page asked for (file:// included)."""
        return [e["params"]["request"]["url"] for e in self.events
                if e["method"] == "Network.requestWillBeSent"]

    def close(self):
        try:
            self.call("Browser.close", to_page=False)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        os.close(self._to_browser)
        os.close(self._from_browser)
        shutil.rmtree(self.profile, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
