"""What the studies' plot scripts read: CSV rows, and the finished runs of a study's output
directory (the result.csv of each <case>-seed<K>/; runs made by separate processes each write
their own, while <out>/results.csv holds only the last process's), grouped by case."""
import csv
from collections import defaultdict


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def results(out):
    """Every finished run's row."""
    return [r for path in sorted(out.glob("*-seed*/result.csv")) for r in rows(path)]


def by_case(out, cases):
    """The finished runs per case, and those of `cases` that have any, in that order."""
    grouped = defaultdict(list)
    for r in results(out):
        grouped[r["case"]].append(r)
    return grouped, [c for c in cases if c in grouped]
