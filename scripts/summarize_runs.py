#!/usr/bin/env python3
"""Mean +- standard deviation of the final metrics of run folders, one
Markdown table row per (task, algorithm). Reads each folder's summary.json.
For a campaign folder, plot_campaign.py writes the same table to summary.md.
Usage: summarize_runs.py RUN_DIR [RUN_DIR ...]
"""
import os
import sys

import serene_checkout  # noqa: F401 (before serene: the checkout's package)
from serene.results import read_json
from summary_tables import summary_markdown, summary_rows


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    summaries = []
    for path in sys.argv[1:]:
        try:
            summaries.append(read_json(os.path.join(path, "summary.json")))
        except (OSError, ValueError) as error:
            sys.exit("summarize_runs.py: error: %s: %s" % (path, error))
    sys.stdout.write(summary_markdown(summary_rows(summaries)))


if __name__ == "__main__":
    main()
