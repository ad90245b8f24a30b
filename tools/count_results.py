#!/usr/bin/python3
"""Counts JUnit test cases under a folder and prints 'N passed, N failed'.

Exits 1 when any case failed or errored, or when no case ran at all.
"""
import os
import sys
import xml.etree.ElementTree as ElementTree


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
                if case.find('failure') is not None or case.find('error') is not None:
                    failed += 1
                    failures.append(label)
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
