"""Command-line options the bench and demo scripts share."""
import argparse
import pathlib


def results_parser(doc, prog=None):
    """A script's parser: its docstring as the description, as written, and --results first."""
    parser = argparse.ArgumentParser(prog=prog, description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--results", default="results")
    return parser


def seeds_arg(text):
    """The seeds of '1-20', '1,4,7' or '3' (an argparse type: its name shows in argparse's errors)."""
    seeds = []
    for part in text.split(","):
        lo, _, hi = part.partition("-")
        seeds.extend(range(int(lo), int(hi or lo) + 1))
    return seeds


def json_output(args, name):
    """Where a script writes its JSON: --json, or <--results>/name."""
    return pathlib.Path(args.json) if args.json else pathlib.Path(args.results) / name
