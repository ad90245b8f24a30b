"""What the benchmark scripts print about the machine they ran on."""
import platform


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
