"""Algorithm.run(progress=...): the task binaries' progress line (experiment/metrics/progress.hpp),
drawn on Python's sys.stderr, so that a notebook shows it too."""
import numbers
import sys
from typing import Any, Optional, Union

from serene import _core

# Off a terminal, seconds between lines for progress=True.
DEFAULT_EVERY_SECONDS = 10.0


class ProgressLine:
    """The task binaries' progress line (experiment/metrics/progress.hpp) on Python's stderr."""

    def __init__(self, label: str, every_seconds: float):
        self._stderr = sys.stderr
        self._line = _core.ProgressLine(label, every_seconds, self._stderr.isatty(), self._write)

    def _write(self, text: str) -> None:
        self._stderr.write(text)
        self._stderr.flush()

    def update(self, run: Any) -> None:
        self._line.update(run)

    def finish(self) -> None:
        self._line.finish()


def progress_line(label: str, progress: Union[bool, float]) -> Optional[ProgressLine]:
    """The line run(progress=...) asks for: none (False), every 10 s off a terminal (True) or every S s."""
    if progress is False or progress is None:
        return None
    if progress is True:
        return ProgressLine(label, DEFAULT_EVERY_SECONDS)
    if not isinstance(progress, numbers.Real) or not progress > 0:
        raise ValueError("progress must be True, False or a number of seconds > 0 (got %r)" % (progress,))
    return ProgressLine(label, float(progress))
