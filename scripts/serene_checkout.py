"""Makes the scripts import the serene package of their own checkout (python/serene), without
an install: they read run folders with serene.results and draw with serene.plots, neither of
which needs the compiled extension. Import it before serene."""
import os
import sys

os.environ.setdefault("MPLBACKEND", "Agg")  # the scripts write files, on machines without a display
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
