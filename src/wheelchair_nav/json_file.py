"""The JSON files of figures the tools and scripts write and read."""
import json
import pathlib


def read_json(path):
    with open(path) as f:
        return json.load(f)


def write_json(path, data):
    """data as indented JSON with a final newline (the folder must exist)."""
    pathlib.Path(path).write_text(json.dumps(data, indent=2) + "\n")
