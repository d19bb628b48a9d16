"""Tables as the run files hold them: CSV text to NumPy columns or a pandas DataFrame."""
import csv
import io
from typing import Any, Dict, Optional

import numpy as np


def archive_key(stem: str) -> str:
    """The Python name of an archive file stem: novelty_archive -> novelty, elite_archive -> elites."""
    key = stem[: -len("_archive")] if stem.endswith("_archive") else stem
    return "elites" if key == "elite" else key


def _column(values: list) -> np.ndarray:
    for kind, dtype in ((int, np.int64), (float, np.float64)):  # Python's float() reads %.17g exactly
        try:
            return np.array([kind(value) for value in values], dtype=dtype)
        except ValueError:
            pass
    return np.array(values, dtype=object)


def pandas_or_none(frames: Optional[bool]) -> Any:
    """pandas when frames is True, or None and it is installed; else None."""
    if frames is False:
        return None
    try:
        import pandas
    except ImportError:
        if frames:
            raise
        return None
    return pandas


def parse_table(text: str, frames: Optional[bool] = None, source: str = "the table") -> Any:
    """A CSV table with a header row: {column: array} (whole numbers int64, reals
    float64 read exactly, other text as objects), or a DataFrame with pandas.
    A row with another number of cells than the header is a ValueError naming
    ``source`` (the file) and its line."""
    reader = csv.reader(io.StringIO(text))
    header, body = next(reader, []), []
    for row in reader:
        if len(row) != len(header):
            raise ValueError("%s:%d: %d cells, where the header has %d" % (source, reader.line_num, len(row), len(header)))
        body.append(row)
    table: Dict[str, np.ndarray] = {name: _column([row[c] for row in body]) for c, name in enumerate(header)}
    pandas = pandas_or_none(frames)
    return pandas.DataFrame(table) if pandas else table
