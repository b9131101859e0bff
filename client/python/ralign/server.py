"""LocalServer: a ralign-server on a free loopback port, for examples, tests and benchmarks."""

import os
import shutil
import signal
import subprocess
import tempfile


def find_server(binary=None):
    """The ralign-server to run: binary, else $RALIGN_SERVER, else ralign-server on PATH."""
    candidate = binary or os.environ.get("RALIGN_SERVER") or shutil.which("ralign-server")
    if not candidate or not os.access(candidate, os.X_OK):
        raise FileNotFoundError(
            f"no ralign-server: {candidate or 'none on PATH'} (give its path, or set RALIGN_SERVER)")
    return os.path.abspath(candidate)


class LocalServer:
    """Starts ralign-server --listen 127.0.0.1:0 and reads the address it prints.

        with ralign.LocalServer() as server:
            client = ralign.Client(server.address)

    args: further flags (e.g. ["--token-file", path]). state_dir: where the
    server keeps its sessions (--state-dir); None, the default, gives it a
    fresh temporary folder, removed by stop(), so that servers started side
    by side never share one; "" keeps nothing. stop() sends SIGTERM and
    returns the exit status (0 for a clean shutdown).
    """

    def __init__(self, binary=None, args=(), listen="127.0.0.1:0", log_level="warn",
                 state_dir=None):
        self.binary = find_server(binary)
        self._tmp = tempfile.TemporaryDirectory(prefix="ralign-state-") if state_dir is None else None
        self.state_dir = self._tmp.name if self._tmp else state_dir
        self.process = subprocess.Popen(
            [self.binary, "--listen", listen, "--log-level", log_level,
             "--state-dir", self.state_dir, *args],
            stdout=subprocess.PIPE, text=True)
        # "metrics on HOST:PORT" (--metrics-listen) comes before the address.
        self.metrics_address = None
        line = self.process.stdout.readline()
        if line.startswith("metrics on "):
            self.metrics_address = line.split()[-1]
            line = self.process.stdout.readline()
        if not line.startswith("listening on "):
            self.process.kill()
            self.process.wait()
            raise RuntimeError(f"{self.binary} did not print its address: {line!r}")
        self.address = line.split()[-1]
        self.port = int(self.address.rsplit(":", 1)[1])

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()
        return False

    def stop(self, timeout=30):
        """SIGTERM, then the exit status (SIGKILL after timeout seconds: -9)."""
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            try:
                self.process.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        self.process.stdout.close()
        if self._tmp:
            self._tmp.cleanup()
            self._tmp = None
        return self.process.returncode
