"""Writing a file so that a reader never sees it half-written, nor an earlier good file lost."""
import os


def write_atomically(path, content):
    """Writes `content` (text or bytes) to a temporary name, then renames it over `path`."""
    temporary = "%s.tmp-%d" % (path, os.getpid())
    with open(temporary, "wb" if isinstance(content, bytes) else "w") as f:
        f.write(content)
    os.replace(temporary, path)
