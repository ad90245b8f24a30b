#!/usr/bin/python3
"""Two runs' metrics side by side with the rules of evaluation/compare.py (the same world,
seed and tour at two real-time factors must agree in lockstep).

Run: /usr/bin/python3 tools/compare_runs.py A/metrics.json B/metrics.json [--labels A B]
Exit status 0 when they agree, 1 when not, 2 when a file cannot be read.
"""
import argparse
import json
import sys

from leader_follower.evaluation.compare import agree, compare, format_comparison


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('a')
    parser.add_argument('b')
    parser.add_argument('--labels', nargs=2, default=('a', 'b'))
    args = parser.parse_args()
    runs = []
    for path in (args.a, args.b):
        try:
            with open(path) as stream:
                runs.append(json.load(stream))
        except (OSError, ValueError) as error:
            print(f'compare_runs: cannot read {path}: {error}', file=sys.stderr)
            return 2
    rows = compare(*runs)
    print(format_comparison(rows, *args.labels))
    return 0 if agree(rows) else 1


if __name__ == '__main__':
    sys.exit(main())
