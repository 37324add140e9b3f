"""A headless Chromium driven over its DevTools protocol, for the viewer's browser test.

Chromium is started with --remote-debugging-pipe: it reads protocol commands from its file
descriptor 3 and writes replies and events to descriptor 4, each message a JSON text ended by a
NUL byte. No port, no WebSocket library: only the standard library and Debian's chromium. The
page is attached in flat mode (one pipe, messages tagged with the page's session id).
"""
import fcntl
import json
import os
import select
import shutil
import subprocess
import tempfile
import time

# The flags the project runs Chromium with: headless as root, no GPU (WebGL on SwiftShader, the
# software renderer), and nothing that reaches for the network on its own.
FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--enable-unsafe-swiftshader", "--use-angle=swiftshader", "--mute-audio",
    "--disable-extensions", "--disable-default-apps", "--no-default-browser-check",
]


class ChromiumError(Exception):
    """Chromium could not be started, or a protocol command failed or timed out."""


class Chromium:
    def __init__(self, executable="/usr/bin/chromium", width=1280, height=800, timeout=30.0):
        if not (os.path.isfile(executable) and os.access(executable, os.X_OK)):
            raise ChromiumError(f"{executable} is not an executable file (scripts/install-dependencies.sh "
                                "installs Debian's chromium)")
        self.timeout = timeout
        self.size = (width, height)
        self.profile = tempfile.mkdtemp(prefix="foresight-chromium-")
        to_chrome_read, self._write = self._pipe_above(10)
        self._read, from_chrome_write = self._pipe_above(10)

        def attach_pipes():  # in the child: the pipe ends become its descriptors 3 and 4
            os.dup2(to_chrome_read, 3)  # dup2 leaves the copies open across exec
            os.dup2(from_chrome_write, 4)

        args = [executable, *FLAGS, f"--user-data-dir={self.profile}",
                f"--window-size={width},{height}", "--remote-debugging-pipe", "about:blank"]
        self.log = tempfile.TemporaryFile()
        self.process = subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=self.log,
                                        stderr=self.log, preexec_fn=attach_pipes, close_fds=False)
        os.close(to_chrome_read)
        os.close(from_chrome_write)
        self._buffer = b""
        self._next_id = 0
        self.events = []  # every event received, in order: (session id, method, params)
        self.session = None

    @staticmethod
    def _pipe_above(lowest):
        """A pipe whose two descriptors are >= lowest (and close on exec), so that placing them
        at 3 and 4 in the child cannot overwrite one with the other."""
        ends = []
        for fd in os.pipe():
            ends.append(fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, lowest))
            os.close(fd)
        return tuple(ends)

    def _send(self, method, params=None, session=None):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self._write, json.dumps(message).encode() + b"\0")
        return self._next_id

    def _receive(self, deadline):
        """The next message, or ChromiumError when the deadline passes or Chromium exits."""
        while b"\0" not in self._buffer:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise ChromiumError("Chromium did not answer in time" + self._log_tail())
            ready, _, _ = select.select([self._read], [], [], remaining)
            if ready:
                chunk = os.read(self._read, 1 << 20)
                if not chunk:
                    raise ChromiumError("Chromium closed its pipe" + self._log_tail())
                self._buffer += chunk
        text, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(text)

    def _log_tail(self):
        self.log.seek(0)
        tail = self.log.read().decode(errors="replace").strip().splitlines()[-15:]
        return (":\n  " + "\n  ".join(tail)) if tail else ""

    def command(self, method, params=None, page=True, timeout=None):
        """Sends one command (to the attached page unless page=False) and returns its result."""
        ident = self._send(method, params, self.session if page else None)
        deadline = time.monotonic() + (timeout or self.timeout)
        while True:
            message = self._receive(deadline)
            if message.get("id") == ident:
                if "error" in message:
                    raise ChromiumError(f"{method}: {message['error'].get('message')}")
                return message.get("result", {})
            if "method" in message:
                self.events.append((message.get("sessionId"), message["method"],
                                    message.get("params", {})))

    def wait_for_event(self, method, timeout=None):
        """Waits until an event `method` of the page has arrived (returns its params)."""
        deadline = time.monotonic() + (timeout or self.timeout)
        seen = 0
        while True:
            for session, name, params in self.events[seen:]:
                if name == method and session == self.session:
                    return params
            seen = len(self.events)
            message = self._receive(deadline)
            if "method" in message:
                self.events.append((message.get("sessionId"), message["method"],
                                    message.get("params", {})))

    def open_page(self):
        """Attaches to the first page target and enables the domains the test watches."""
        targets = self.command("Target.getTargets", page=False)["targetInfos"]
        pages = [t for t in targets if t["type"] == "page"]
        if not pages:
            pages = [{"targetId": self.command("Target.createTarget", {"url": "about:blank"},
                                               page=False)["targetId"]}]
        self.session = self.command("Target.attachToTarget",
                                    {"targetId": pages[0]["targetId"], "flatten": True},
                                    page=False)["sessionId"]
        for domain in ("Page", "Runtime", "Log", "Network"):
            self.command(f"{domain}.enable")
        self.command("Emulation.setDeviceMetricsOverride", {"width": self.size[0], "height": self.size[1],
                                                           "deviceScaleFactor": 1, "mobile": False})

    def evaluate(self, expression, timeout=None):
        """The value of a JavaScript expression in the page (awaited when it is a promise)."""
        result = self.command("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                                   "awaitPromise": True}, timeout=timeout)
        if "exceptionDetails" in result:
            details = result["exceptionDetails"]
            text = details.get("exception", {}).get("description") or details.get("text")
            raise ChromiumError(f"evaluating {expression[:60]!r}: {text}")
        return result["result"].get("value")

    def close(self):
        try:
            if self.process.poll() is None:
                try:
                    self._send("Browser.close")
                    self.process.wait(timeout=5)
                except (OSError, subprocess.TimeoutExpired):
                    self.process.kill()
                    self.process.wait()
        finally:
            for fd in (self._read, self._write):
                try:
                    os.close(fd)
                except OSError:
                    pass
            self.log.close()
            shutil.rmtree(self.profile, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
