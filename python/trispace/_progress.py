"""The text progress bar of progress=True (one line on stderr, like the CLI's)."""
import sys
import time


class TextBar:
    """A callable progress(done, total, info=None) that draws a bar; close() ends its line."""

    def __init__(self, label, stream=None, width=30):
        self.label = label
        self.stream = stream or sys.stderr
        self.width = width
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.start = time.monotonic()
        self.last = -1

    def __call__(self, done, total, info=None):
        if total <= 0:
            return
        percent = int(100 * done / total)
        # Off a terminal, a line every 10 %; on one, redraw at every percent.
        if percent == self.last or (not self.tty and self.last >= 0 and percent // 10 == self.last // 10):
            return
        self.last = percent
        elapsed = time.monotonic() - self.start
        left = elapsed * (total - done) / done if done > 0 else 0.0
        filled = min(self.width, percent * self.width // 100)
        bar = "#" * filled + "." * (self.width - filled)
        extra = ""
        if info:
            extra = "  iteration {}/{}, best P {:.4g}".format(info["iteration"], info["iterations"], info["best_P"])
        end = "   " if self.tty else "\n"
        self.stream.write("{}{} [{}] {:3d}%  {:.0f} s left{}{}".format("\r" if self.tty else "", self.label, bar,
                                                                      percent, left, extra, end))
        self.stream.flush()

    def close(self):
        if self.tty and self.last >= 0:
            self.stream.write("\n")
            self.stream.flush()
