"""tools/install-deps.sh as a fresh machine meets it: stand-in dpkg-query (nothing
installed) and apt-get (records its calls) on PATH, the real apt-cache."""
import os
import stat
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, 'tools', 'install-deps.sh')
LIST = os.path.join(ROOT, 'tools', 'debian-packages.txt')


def _executable(path, text):
    path.write_text(text)
    path.chmod(path.stat().st_mode | stat.S_IXUSR)


@pytest.fixture
def fresh_machine(tmp_path):
    """PATH with a dpkg-query that knows no package, an apt-get that logs its calls and a
    sudo that runs its command as it is."""
    bin_dir = tmp_path / 'bin'
    bin_dir.mkdir()
    calls = tmp_path / 'apt-get.calls'
    _executable(bin_dir / 'dpkg-query', '#!/bin/sh\nexit 1\n')
    _executable(bin_dir / 'apt-get', f'#!/bin/sh\necho "$@" >> {calls}\n')
    # As a user with sudo the script calls 'sudo apt-get', and sudo's own PATH would reach
    # the real apt-get: this sudo keeps PATH.
    _executable(bin_dir / 'sudo', '#!/bin/sh\nexec "$@"\n')
    env = {**os.environ, 'PATH': f'{bin_dir}:{os.environ["PATH"]}', 'TMPDIR': str(tmp_path)}
    return env, calls


def _wanted(path):
    with open(path) as stream:
        return [line.strip() for line in stream if line.strip() and not line.startswith('#')]


def _run(env):
    return subprocess.run(['bash', SCRIPT], env=env, capture_output=True, text=True,
                          timeout=300)


def test_apt_knows_the_packages():
    policy = subprocess.run(['apt-cache', 'policy', 'cmake'], capture_output=True, text=True)
    assert 'Candidate:' in policy.stdout, 'no apt lists on this machine: run apt-get update'


def test_every_missing_package_is_installed_in_one_apt_get_call(fresh_machine):
    env, calls = fresh_machine
    done = _run(env)
    assert done.returncode == 0, done.stdout + done.stderr
    lines = calls.read_text().splitlines()
    assert lines[0].split()[0] == 'update', lines
    install = [line.split() for line in lines if line.split()[:1] == ['install']]
    assert len(install) == 1, lines
    assert install[0][-len(_wanted(LIST)):] == _wanted(LIST)
    assert '[deps] installed' in done.stdout


def test_a_package_apt_cannot_find_is_named_alone(fresh_machine, tmp_path):
    env, calls = fresh_machine
    listing = tmp_path / 'packages.txt'
    listing.write_text('# test list\ncmake\nlf-no-such-package-anywhere\npython3-yaml\n')
    done = _run({**env, 'LF_DEBIAN_PACKAGES': str(listing)})
    assert done.returncode == 1
    error = [line for line in done.stderr.splitlines() if 'not available' in line]
    assert error == ["[deps] ERROR: not available from this machine's apt sources: "
                     'lf-no-such-package-anywhere'], done.stderr
    assert not any(line.startswith('install') for line in calls.read_text().splitlines())


def test_nothing_to_do_when_everything_is_installed(tmp_path):
    bin_dir = tmp_path / 'bin'
    bin_dir.mkdir()
    _executable(bin_dir / 'dpkg-query', '#!/bin/sh\nprintf "install ok installed"\n')
    _executable(bin_dir / 'apt-get', '#!/bin/sh\necho "apt-get must not run" >&2; exit 9\n')
    env = {**os.environ, 'PATH': f'{bin_dir}:{os.environ["PATH"]}'}
    done = _run(env)
    assert done.returncode == 0, done.stderr
    assert f'all {len(_wanted(LIST))} Debian packages are installed' in done.stdout
