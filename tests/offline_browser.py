"""Headless Chromium driven over its DevTools pipe, for ``tests/offline_check.py``.

:class:`Chromium` starts the browser with networking shut and speaks the DevTools protocol
(NUL-separated JSON on file descriptors 3 and 4); :class:`PageRun` is one tab that loads a
page, records every request it makes, and runs a script in it. The scripts run in the pages
are ``offline_page.js`` and ``offline_search.js`` beside this file.
"""

from __future__ import annotations

import base64
import fcntl
import json
import os
import queue
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

__all__ = [
    "CDPError",
    "Chromium",
    "PageRun",
    "PAGE_JS",
    "SEARCH_JS",
    "WIDTH",
    "HEIGHT",
    "PAGE_TIMEOUT",
]

#: Window size for the width check and the screenshots (px).
WIDTH, HEIGHT = 1400, 1000
#: Seconds a page may take to load, and its checks to run (a page takes 1-7 s on 2 busy cores).
PAGE_TIMEOUT = 60.0

_HERE = Path(__file__).resolve().parent
#: What runs in each page, and on the search page (JavaScript, evaluated by DevTools).
PAGE_JS = (_HERE / "offline_page.js").read_text(encoding="utf-8")
SEARCH_JS = (_HERE / "offline_search.js").read_text(encoding="utf-8")


class CDPError(RuntimeError):
    """A DevTools protocol error, or Chromium went away."""


class Chromium:
    """Headless Chromium with networking shut, driven over ``--remote-debugging-pipe``.

    Parameters
    ----------
    binary : str
        Chromium's path.

    Attributes
    ----------
    process : subprocess.Popen
        The browser.
    """

    FLAGS = [
        "--headless",
        "--remote-debugging-pipe",
        "--no-first-run",
        "--no-default-browser-check",
        "--disable-gpu",
        "--disable-dev-shm-usage",
        "--disable-extensions",
        "--disable-sync",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-default-apps",
        "--disable-domain-reliability",
        "--disable-client-side-phishing-detection",
        "--disable-features=Translate,MediaRouter,OptimizationHints",
        "--metrics-recording-only",
        "--mute-audio",
        # With --jobs > 1 tabs work at once: none may be throttled as a background tab.
        "--disable-background-timer-throttling",
        "--disable-renderer-backgrounding",
        "--disable-backgrounding-occluded-windows",
        # No network: every connection goes to a proxy that refuses it (loopback included,
        # "<-loopback>" removes the implicit bypass), and no host name resolves.
        "--proxy-server=http://127.0.0.1:9",
        "--proxy-bypass-list=<-loopback>",
        "--host-resolver-rules=MAP * ~NOTFOUND",
    ]

    def __init__(self, binary: str) -> None:
        self._profile = tempfile.mkdtemp(prefix="offline-check-")
        flags = [*self.FLAGS, f"--user-data-dir={self._profile}"]
        if os.geteuid() == 0:
            flags.append("--no-sandbox")  # Chromium refuses to run as root with its sandbox
        # Chromium reads commands from fd 3 and writes replies to fd 4. The child ends are
        # first moved above 9, then a tiny Python trampoline puts them on 3 and 4 and execs.
        to_browser_r, self._write = os.pipe()
        self._read, from_browser_w = os.pipe()
        ends = [
            fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, 10) for fd in (to_browser_r, from_browser_w)
        ]
        os.close(to_browser_r)
        os.close(from_browser_w)
        trampoline = (
            "import os, sys; r, w = int(sys.argv[1]), int(sys.argv[2]); "
            "os.dup2(r, 3); os.dup2(w, 4); os.close(r); os.close(w); "
            "os.execv(sys.argv[3], sys.argv[3:])"
        )
        self._log = Path(self._profile) / "chromium.log"
        with self._log.open("wb") as log:
            self.process = subprocess.Popen(
                [sys.executable, "-I", "-S", "-c", trampoline, *map(str, ends), binary, *flags],
                pass_fds=ends,
                stdin=subprocess.DEVNULL,
                stdout=log,
                stderr=log,
            )
        for fd in ends:
            os.close(fd)
        self._next_id = 0
        self._replies: dict[int, queue.Queue] = {}
        self._events: dict[str, queue.Queue] = {}
        self._lock = threading.Lock()
        self._gone = False
        threading.Thread(target=self._read_loop, daemon=True).start()

    def _queue(self, session: str) -> queue.Queue:
        with self._lock:
            return self._events.setdefault(session, queue.Queue())

    def _read_loop(self) -> None:
        buffer = b""
        while True:
            try:
                chunk = os.read(self._read, 1 << 20)
            except OSError:
                chunk = b""
            if not chunk:
                with self._lock:
                    self._gone = True
                    boxes = [*self._replies.values(), *self._events.values()]
                for box in boxes:
                    box.put(None)
                return
            *messages, buffer = (buffer + chunk).split(b"\0")
            for raw in messages:
                message = json.loads(raw)
                if "id" in message:
                    with self._lock:
                        box = self._replies.get(message["id"])
                    if box is not None:
                        box.put(message)
                else:
                    self._queue(message.get("sessionId", "")).put(message)

    def call(self, method: str, session: str = "", timeout: float = 30.0, **params) -> dict:
        """Send one command and return its result.

        Parameters
        ----------
        method : str
            DevTools method, e.g. ``"Page.navigate"``.
        session : str, default ""
            Target session id (flat mode); "" for the browser itself.
        timeout : float, default 30.0
            Seconds to wait for the reply.
        **params
            The method's parameters.

        Returns
        -------
        dict
            The reply's ``result``.
        """
        box: queue.Queue = queue.Queue()
        with self._lock:
            if self._gone:
                raise CDPError(f"{method}: chromium went away")
            self._next_id += 1
            number = self._next_id
            self._replies[number] = box
        message = {"id": number, "method": method, "params": params}
        if session:
            message["sessionId"] = session
        try:
            os.write(self._write, json.dumps(message).encode() + b"\0")
            reply = box.get(timeout=timeout)
        except queue.Empty:
            raise CDPError(f"{method}: no reply in {timeout:g} s") from None
        except OSError as error:
            raise CDPError(f"{method}: chromium went away ({error})") from None
        finally:
            with self._lock:
                self._replies.pop(number, None)
        if reply is None:
            raise CDPError(f"{method}: chromium went away")
        if "error" in reply:
            raise CDPError(f"{method}: {reply['error'].get('message')}")
        return reply.get("result", {})

    def next_event(self, session: str, timeout: float) -> dict | None:
        """The next event of a session, or None if none comes within ``timeout`` s."""
        try:
            box = self._queue(session)
            event = box.get(timeout=timeout) if timeout > 0 else box.get_nowait()
        except queue.Empty:
            return None
        if event is None:
            raise CDPError("chromium went away")
        return event

    def log_tail(self) -> str:
        """The last line Chromium wrote that is not a D-Bus complaint (for error messages)."""
        try:
            lines = self._log.read_text(errors="replace").splitlines()
        except OSError:
            return ""
        lines = [line for line in lines if line.strip() and "dbus" not in line.lower()]
        return lines[-1].strip() if lines else ""

    def close(self) -> None:
        """Stop the browser and remove its profile."""
        try:
            self.call("Browser.close", timeout=5)
        except CDPError:
            pass
        try:
            self.process.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        for fd in (self._write, self._read):
            try:
                os.close(fd)
            except OSError:
                pass
        shutil.rmtree(self._profile, ignore_errors=True)


class PageRun:
    """One tab with networking shut: loads pages, records what they asked for.

    Parameters
    ----------
    browser : Chromium
        The browser.
    width, height : int
        Window size (px).
    """

    def __init__(self, browser: Chromium, width: int = WIDTH, height: int = HEIGHT) -> None:
        self.browser = browser
        self.width, self.height = width, height
        target = browser.call("Target.createTarget", url="about:blank")["targetId"]
        reply = browser.call("Target.attachToTarget", targetId=target, flatten=True)
        self.session = reply["sessionId"]
        for method in ("Page.enable", "Network.enable", "Runtime.enable"):
            self.call(method)
        self.resize(height)
        self.call(
            "Network.emulateNetworkConditions",
            offline=True,
            latency=0,
            downloadThroughput=-1,
            uploadThroughput=-1,
        )
        self._urls: dict[str, str] = {}

    def call(self, method: str, timeout: float = 30.0, **params) -> dict:
        """A command on this tab (see :meth:`Chromium.call`)."""
        return self.browser.call(method, session=self.session, timeout=timeout, **params)

    def resize(self, height: int) -> None:
        """Set the window to ``self.width`` by ``height`` css px."""
        self.call(
            "Emulation.setDeviceMetricsOverride",
            width=self.width,
            height=height,
            deviceScaleFactor=1,
            mobile=False,
        )

    def load(self, url: str, timeout: float = PAGE_TIMEOUT) -> dict:
        """Navigate to ``url`` and wait for its load event.

        Parameters
        ----------
        url : str
            A ``file://`` URL.
        timeout : float
            Seconds to wait for the load event.

        Returns
        -------
        dict
            ``requests`` (every URL asked for), ``failed`` ((URL, error) pairs), ``errors``
            (uncaught JavaScript exceptions) and ``loaded`` (bool); :meth:`drain` adds
            what comes later.
        """
        log = {"requests": [], "failed": [], "errors": [], "loaded": False}
        self.drain(log)  # events of the previous page
        log["requests"].clear(), log["failed"].clear(), log["errors"].clear()
        reply = self.call("Page.navigate", url=url)
        if reply.get("errorText"):
            log["failed"].append((url, reply["errorText"]))
            return log
        deadline = time.monotonic() + timeout
        while not log["loaded"]:
            event = self.browser.next_event(self.session, deadline - time.monotonic())
            if event is None:
                break
            self._record(event, log)
        return log

    def drain(self, log: dict) -> None:
        """Record the events that have arrived since."""
        while (event := self.browser.next_event(self.session, 0)) is not None:
            self._record(event, log)

    def _record(self, event: dict, log: dict) -> None:
        method, params = event.get("method"), event.get("params", {})
        if method == "Page.loadEventFired":
            log["loaded"] = True
        elif method == "Network.requestWillBeSent":
            self._urls[params["requestId"]] = params["request"]["url"]
            log["requests"].append(params["request"]["url"])
        elif method == "Network.webSocketCreated":
            log["requests"].append(params["url"])
        elif method == "Network.loadingFailed" and not params.get("canceled"):
            url = self._urls.get(params["requestId"], "?")
            log["failed"].append((url, params.get("errorText", "?")))
        elif method == "Runtime.exceptionThrown":
            details = params.get("exceptionDetails", {})
            text = details.get("exception", {}).get("description") or details.get("text", "?")
            log["errors"].append(text.splitlines()[0])

    def evaluate(self, script: str, timeout: float = PAGE_TIMEOUT):
        """Run an async function's source in the page and return its (JSON) value."""
        result = self.call(
            "Runtime.evaluate",
            timeout=timeout,
            expression=f"({script})()",
            awaitPromise=True,
            returnByValue=True,
        )
        if "exceptionDetails" in result:
            details = result["exceptionDetails"]
            text = details.get("exception", {}).get("description") or details.get("text")
            raise CDPError(f"check script failed: {text}")
        return result["result"].get("value")

    def screenshot(self, path: Path, height: int) -> None:
        """Save a PNG of the whole page (``height`` css px, at most 60000) to ``path``.

        The window is made as tall as the page for the shot (so nothing is stitched or
        clipped), then set back.
        """
        height = max(self.height, min(int(height or 0), 60000))
        self.resize(height)
        try:
            shot = self.call("Page.captureScreenshot", format="png", optimizeForSpeed=True)
        finally:
            self.resize(self.height)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(base64.b64decode(shot["data"]))
