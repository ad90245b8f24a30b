"""What the benchmark scripts print about the machine and the code they ran on."""
import platform
import subprocess


def cpu_model():
    """The CPU's model name from /proc/cpuinfo, or the machine type where it is not there."""
    try:
        with open('/proc/cpuinfo') as info:
            for line in info:
                if line.startswith('model name'):
                    return line.split(':', 1)[1].strip()
    except OSError:
        pass
    return platform.machine()


def commit(repo):
    """The short hash of the checkout at `repo`, or 'unknown' outside a git checkout."""
    try:
        return subprocess.run(['git', '-C', repo, 'rev-parse', '--short', 'HEAD'],
                              capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return 'unknown'
