"""A progress bar on the terminal (stderr).

Work is counted in planned frames weighted by an estimate of their cost; the
bar shows the fraction done, the scene and method at work, the elapsed time
and an estimate of the time left (from the pace so far). On a terminal it
redraws one line; otherwise (a log file, CTest) it prints a line whenever
another 10 % is done and at every scene.
"""
import sys
import time


def format_seconds(seconds):
    seconds = max(0, int(seconds))
    if seconds >= 3600:
        return "%d:%02d:%02d" % (seconds // 3600, seconds % 3600 // 60, seconds % 60)
    return "%d:%02d" % (seconds // 60, seconds % 60)


class Progress(object):
    def __init__(self, total, stream=None, enabled=True, width=28):
        self.total = max(float(total), 1e-9)
        self.done = 0.0
        self.stream = stream or sys.stderr
        self.enabled = enabled
        self.tty = enabled and hasattr(self.stream, "isatty") and self.stream.isatty()
        self.width = width
        self.start = time.time()
        self.scene = ""
        self.task = ""
        self._last_decile = -1
        self._last_draw = 0.0

    def set_scene(self, name):
        self.scene = name
        if self.enabled and not self.tty:
            self._line()

    def advance(self, amount=1.0, task=None):
        self.done = min(self.total, self.done + amount)
        if task is not None:
            self.task = task
        self.draw()

    def set_task(self, task):
        self.task = task
        self.draw()

    def draw(self, force=False):
        if not self.enabled:
            return
        if self.tty:
            now = time.time()
            if force or now - self._last_draw > 0.2:
                self._last_draw = now
                self.stream.write("\r\033[K" + self._text())
                self.stream.flush()
        else:
            decile = int(10 * self.done / self.total)
            if decile > self._last_decile:
                self._last_decile = decile
                self._line()

    def _text(self):
        fraction = self.done / self.total
        filled = int(round(self.width * fraction))
        elapsed = time.time() - self.start
        left = elapsed * (1 - fraction) / fraction if fraction > 0.01 else None
        return "[%s%s] %3d%%  %s  %s elapsed%s  %s %s" % (
            "#" * filled, "." * (self.width - filled), int(100 * fraction), "bench",
            format_seconds(elapsed), ", ~%s left" % format_seconds(left) if left is not None else "",
            self.scene, ("· " + self.task) if self.task else "")

    def _line(self):
        self.stream.write(self._text().rstrip() + "\n")
        self.stream.flush()

    def message(self, text):
        """A line of its own above the bar."""
        if self.tty:
            self.stream.write("\r\033[K")
        self.stream.write(text + "\n")
        if self.tty:
            self.stream.write(self._text())
        self.stream.flush()

    def finish(self):
        if self.enabled:
            self.done = self.total
            if self.tty:
                self.stream.write("\r\033[K" + self._text() + "\n")
                self.stream.flush()
            else:
                self._line()
