"""Tables as the run files hold them: CSV text to NumPy columns or a pandas DataFrame."""
import csv
import io
import re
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


def parse_table(text: str, frames: Optional[bool] = None, name: str = "table",
                skip: Optional["re.Pattern[str]"] = None) -> Any:
    """A CSV table with a header row: {column: array} (whole numbers int64, reals
    float64 read exactly, other text as objects), or a DataFrame with pandas.
    Columns whose name matches `skip` are left out; a row of another length than the
    header is a ValueError naming `name` and the line."""
    rows = list(csv.reader(io.StringIO(text)))
    header, body = (rows[0], rows[1:]) if rows else ([], [])
    for line, row in enumerate(body, start=2):
        if len(row) != len(header):
            raise ValueError("%s, line %d: %d cells where the header has %d" % (name, line, len(row), len(header)))
    table: Dict[str, np.ndarray] = {column: _column([row[c] for row in body]) for c, column in enumerate(header)
                                    if not (skip and skip.match(column))}
    pandas = pandas_or_none(frames)
    return pandas.DataFrame(table) if pandas else table
