"""The README and docs/ speak of the repository alone: every file they name exists in it,
and no path leads outside it."""
import glob
import os
import re

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PAGES = [os.path.join(ROOT, 'README.md')] + sorted(glob.glob(os.path.join(ROOT, 'docs', '*.md')))
TOP = ('cpp/', 'python/', 'launch/', 'maps/', 'config/', 'test/', 'tools/', 'docs/', 'msg/',
       'srv/')
# A repository path in backticks or a link: starts at a top-level folder, no placeholder.
PATH = re.compile(r'(?:`|\]\()((?:%s)[\w./-]*)(?:`|\))' % '|'.join(re.escape(t) for t in TOP))
OUTSIDE = re.compile(r'\.\./shared|/work/|\.\./\.\.')


def _rel(page):
    return os.path.relpath(page, ROOT)


@pytest.mark.parametrize('page', PAGES, ids=_rel)
def test_every_named_file_exists(page):
    with open(page, encoding='utf-8') as stream:
        text = stream.read()
    missing = sorted({path for path in PATH.findall(text)
                      if not os.path.exists(os.path.join(ROOT, path.rstrip('.')))})
    assert not missing, f'{_rel(page)} names files that do not exist: {missing}'


@pytest.mark.parametrize('page', PAGES, ids=_rel)
def test_no_path_leaves_the_repository(page):
    with open(page, encoding='utf-8') as stream:
        lines = stream.read().splitlines()
    outside = [f'{_rel(page)}:{n}: {line.strip()}' for n, line in enumerate(lines, 1)
               if OUTSIDE.search(line)]
    assert not outside, '\n'.join(outside)


@pytest.mark.parametrize('page', PAGES, ids=_rel)
def test_relative_links_resolve_inside(page):
    with open(page, encoding='utf-8') as stream:
        text = stream.read()
    folder = os.path.dirname(page)
    bad = []
    for target in re.findall(r'\]\(([^)#\s]+)', text):
        if re.match(r'[a-z]+://', target):
            continue
        resolved = os.path.normpath(os.path.join(folder, target))
        if not resolved.startswith(ROOT + os.sep) or not os.path.exists(resolved):
            bad.append(target)
    assert not bad, f'{_rel(page)}: links that do not resolve inside the repository: {bad}'
