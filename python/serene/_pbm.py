"""The maze bitmaps of the HardMaze: binary PBM (P4) files, 1 bit per pixel, 1 = wall."""
from typing import List


def read_pbm(path: str) -> List[List[int]]:
    """A P4 bitmap as a list of rows of 0/1 (1 = wall)."""
    with open(path, "rb") as f:
        data = f.read()
    tokens, pos = [], 2
    while len(tokens) < 2:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos)
            continue
        end = pos
        while data[end:end + 1].isdigit():
            end += 1
        tokens.append(int(data[pos:end]))
        pos = end
    width, height = tokens
    row_bytes = (width + 7) // 8
    raster = data[pos + 1:]
    return [[(raster[y * row_bytes + x // 8] >> (7 - x % 8)) & 1 for x in range(width)] for y in range(height)]
