#!/usr/bin/env python3
"""Run records: what docs/results keeps of a campaign's complete runs, so that its tables can
be rebuilt from the repository (paper_claims.py --from) and its runs put back where
serene_campaign skips them.

    run_records.py collect CAMPAIGN [--variants FOLDER] --into RESULTS
    run_records.py restore RESULTS --into FOLDER

A run record is a folder named as the run's (TASK/ALGORITHM/seed_S) holding its config.json
and summary.json as the run wrote them, its metrics.csv gzip-compressed (metrics.csv.gz), and
reward_records.csv: the archived policies that raised their area's max reward, in the order
they were evaluated, all that the released analysis's reading of the reward over time needs
of the archives. RESULTS/inputs/ holds a folder of records per campaign, with its
campaign.json, laid out as the campaign folders are (the grid's nested campaigns inside the
grid's), and inputs.json, which names the grid's folder and the variants' folder.

collect replaces RESULTS/inputs/ as a whole; it refuses to drop a run the records hold that the
campaigns no longer hold complete (restore the records into the campaign folders first).
restore writes FOLDER/<grid>/... and FOLDER/<variants>/... as run folders (metrics.csv, no
archives, no checkpoint), which serene_campaign takes as complete (they hold summary.json)
and skips. It leaves alone every run folder that already holds files, and refuses to write
into a campaign folder whose campaign.json differs from the record's.
"""
import argparse
import gzip
import json
import os
import shutil
import sys

import serene_checkout  # noqa: F401 (before serene: the checkout's package)
from atomic_write import write_atomically
from serene.results import campaign_folders_in, load_campaign, read_json, records_csv

INPUTS = "inputs"
MANIFEST = "inputs.json"


class RecordsError(Exception):
    """A folder that is not what collect or restore needs; the message names the problem."""


def inputs_of(results):
    """The grid's campaign folder of records in RESULTS and its variants' folder (None if none)."""
    manifest = os.path.join(results, INPUTS, MANIFEST)
    try:
        names = read_json(manifest)
        folders = [names["campaign"], names["variants"]]
    except (OSError, ValueError, KeyError, TypeError) as error:
        raise RecordsError("%s holds no run records (%s: %s); collect them with run_records.py collect"
                           % (results, manifest, error))
    for name in folders:
        if name is not None and (not isinstance(name, str) or not name or os.sep in name or name.startswith(".")):
            raise RecordsError("%s: not a folder name: %r" % (manifest, name))
    return tuple(None if name is None else os.path.join(results, INPUTS, name) for name in folders)


def campaigns_under(grid, variants):
    """(path relative to the inputs, campaign folder) of the grid, its nested campaigns and the
    variants."""
    grid_name = os.path.basename(os.path.normpath(grid))
    found = [(grid_name, grid)]
    found += [(os.path.join(grid_name, name), os.path.join(grid, name)) for name in campaign_folders_in(grid)]
    if variants:
        variants_name = os.path.basename(os.path.normpath(variants))
        found += [(os.path.join(variants_name, name), os.path.join(variants, name))
                  for name in campaign_folders_in(variants)]
    return found


def run_folders(campaign):
    """The run folders campaign.json names, relative to the campaign folder."""
    grid = read_json(os.path.join(campaign, "campaign.json"))
    return [os.path.join(task, algorithm, "seed_%d" % seed)
            for task in grid["tasks"] for algorithm in grid["algorithms"] for seed in grid["seeds"]]


def complete_runs(inputs):
    """The relative paths of every complete run record under an inputs folder."""
    grid, variants = inputs_of(os.path.dirname(inputs))
    return {os.path.join(relative, run) for relative, campaign in campaigns_under(grid, variants)
            for run in run_folders(campaign) if os.path.exists(os.path.join(campaign, run, "summary.json"))}


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def write_record(run, folder):
    """The run record of a complete run (read by load_campaign) into `folder`."""
    os.makedirs(folder)
    for name in ("config.json", "summary.json"):
        shutil.copyfile(os.path.join(run.folder, name), os.path.join(folder, name))
    metrics = os.path.join(run.folder, "metrics.csv")
    if os.path.exists(metrics):
        # mtime 0 and no file name: the same metrics give the same bytes.
        write_atomically(os.path.join(folder, "metrics.csv.gz"), gzip.compress(read_bytes(metrics), 9, mtime=0))
    else:
        shutil.copyfile(metrics + ".gz", os.path.join(folder, "metrics.csv.gz"))
    write_atomically(os.path.join(folder, "reward_records.csv"), records_csv(run.records))


def collect(grid, variants, results):
    inputs = os.path.join(results, INPUTS)
    building = "%s.tmp-%d" % (inputs, os.getpid())
    shutil.rmtree(building, ignore_errors=True)
    os.makedirs(building)
    try:
        collected = set()
        for relative, campaign in campaigns_under(grid, variants):
            _, runs, missing = load_campaign(campaign, frames=False, genes=False)
            os.makedirs(os.path.join(building, relative), exist_ok=True)
            shutil.copyfile(os.path.join(campaign, "campaign.json"), os.path.join(building, relative, "campaign.json"))
            for group in runs.values():
                for run in group:
                    name = os.path.relpath(run.folder, campaign)
                    write_record(run, os.path.join(building, relative, name))
                    collected.add(os.path.join(relative, name))
            for path in missing:
                print("run_records.py: not complete, not collected: %s" % path, file=sys.stderr)
        manifest = {"campaign": os.path.basename(os.path.normpath(grid)),
                    "variants": os.path.basename(os.path.normpath(variants)) if variants else None}
        write_atomically(os.path.join(building, MANIFEST), json.dumps(manifest, indent=2) + "\n")
        if os.path.exists(inputs):
            dropped = sorted(complete_runs(inputs) - collected)
            if dropped:
                raise RecordsError("collect would drop %d run records that the campaigns do not hold complete, "
                                   "%s first; restore them into the campaign folders (run_records.py restore)"
                                   % (len(dropped), dropped[0]))
    except BaseException:
        shutil.rmtree(building, ignore_errors=True)
        raise
    # The old records go only once the new ones are whole.
    old = "%s.old-%d" % (inputs, os.getpid())
    if os.path.exists(inputs):
        os.replace(inputs, old)
    os.replace(building, inputs)
    shutil.rmtree(old, ignore_errors=True)
    print("%s: %d run records" % (inputs, len(collected)))


def restore(results, folder):
    grid, variants = inputs_of(results)
    campaigns = campaigns_under(grid, variants)
    for relative, campaign in campaigns:
        target = os.path.join(folder, relative, "campaign.json")
        if os.path.exists(target) and read_json(target) != read_json(os.path.join(campaign, "campaign.json")):
            raise RecordsError("%s differs from the record's %s; restore into another folder"
                               % (target, os.path.join(campaign, "campaign.json")))
    restored, kept = 0, 0
    for relative, campaign in campaigns:
        os.makedirs(os.path.join(folder, relative), exist_ok=True)
        target = os.path.join(folder, relative, "campaign.json")
        if not os.path.exists(target):
            shutil.copyfile(os.path.join(campaign, "campaign.json"), target)
        for run in run_folders(campaign):
            record, into = os.path.join(campaign, run), os.path.join(folder, relative, run)
            if not os.path.exists(os.path.join(record, "summary.json")):
                continue
            if os.path.isdir(into) and os.listdir(into):
                kept += 1
                continue
            os.makedirs(into, exist_ok=True)
            shutil.copyfile(os.path.join(record, "config.json"), os.path.join(into, "config.json"))
            with gzip.open(os.path.join(record, "metrics.csv.gz"), "rb") as f:
                write_atomically(os.path.join(into, "metrics.csv"), f.read())
            shutil.copyfile(os.path.join(record, "reward_records.csv"), os.path.join(into, "reward_records.csv"))
            # Last: a run folder with summary.json is complete.
            write_atomically(os.path.join(into, "summary.json"), read_bytes(os.path.join(record, "summary.json")))
            restored += 1
    print("%s: %d runs restored, %d run folders already there left alone" % (folder, restored, kept))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    commands = parser.add_subparsers(dest="command", required=True)
    collecting = commands.add_parser("collect", help="a campaign's complete runs into RESULTS/inputs")
    collecting.add_argument("campaign", help="campaign folder of the paper's grid")
    collecting.add_argument("--variants", help="folder of campaigns: default/ and one per variant")
    collecting.add_argument("--into", required=True, help="results folder (docs/results/paper_budget)")
    restoring = commands.add_parser("restore", help="the records of RESULTS back into run folders")
    restoring.add_argument("results", help="results folder holding inputs/")
    restoring.add_argument("--into", required=True, help="folder to hold the campaign folders")
    args = parser.parse_args()
    try:
        if args.command == "collect":
            for folder in [args.campaign] + ([args.variants] if args.variants else []):
                if not os.path.isdir(folder):
                    raise RecordsError("%s is not a folder" % folder)
            collect(args.campaign, args.variants, args.into)
        else:
            restore(args.results, args.into)
    except RecordsError as error:
        sys.exit("run_records.py: error: %s" % error)
    except (OSError, ValueError, KeyError) as error:
        sys.exit("run_records.py: error: %s" % error)


if __name__ == "__main__":
    main()
