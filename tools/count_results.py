#!/usr/bin/python3
"""Counts JUnit test cases under a folder and prints 'N passed, N failed', after each failed
case with the start of its message (what CI's log keeps of a failure).

Exits 1 when any case failed or errored, or when no case ran at all.
"""
import os
import sys
import xml.etree.ElementTree as ElementTree

MESSAGE_CHARS = 400  # of a failure's message shown under its FAILED line


def message(problem):
    """The failure's message on one line, cut at MESSAGE_CHARS: its message attribute, or
    the exception that ends the traceback in its text."""
    text = problem.get('message') or ''
    if not text.strip():
        lines = (problem.text or '').strip().splitlines()
        starts = [i for i, line in enumerate(lines)
                  if line and not line[0].isspace() and not line.startswith('Traceback')]
        text = '\n'.join(lines[starts[-1]:] if starts else lines)
    text = ' '.join(text.split())
    return text[:MESSAGE_CHARS] + (' ...' if len(text) > MESSAGE_CHARS else '')


def count(folder):
    passed, failed, skipped, failures = 0, 0, 0, []
    for dirpath, _, files in os.walk(folder):
        for name in sorted(files):
            if not name.endswith('.xml'):
                continue
            path = os.path.join(dirpath, name)
            try:
                root = ElementTree.parse(path).getroot()
            except ElementTree.ParseError as error:
                failed += 1
                failures.append(f'{path}: unreadable result file ({error})')
                continue
            for case in root.iter('testcase'):
                label = f"{name}: {case.get('classname', '')}.{case.get('name', '')}"
                problem = case.find('failure')
                if problem is None:
                    problem = case.find('error')
                if problem is not None:
                    failed += 1
                    failures.append(f'{label}\n    {message(problem)}')
                elif case.find('skipped') is not None:
                    skipped += 1
                else:
                    passed += 1
    return passed, failed, skipped, failures


def main():
    folder = sys.argv[1]
    passed, failed, skipped, failures = count(folder)
    for label in failures:
        print(f'FAILED {label}')
    line = f'{passed} passed, {failed} failed'
    if skipped:
        line += f', {skipped} skipped'
    print(line)
    return 1 if failed or passed == 0 else 0


if __name__ == '__main__':
    sys.exit(main())
