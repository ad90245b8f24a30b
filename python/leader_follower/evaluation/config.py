"""The evaluator's parameters, checked strictly (unknown keys and bad values are errors)."""
import dataclasses
import math

from leader_follower._core import course_marker


class ConfigError(ValueError):
    """A parameter has a bad value; the text names the source, the key and the value."""


@dataclasses.dataclass
class EvaluatorConfig:
    leader: str = 'leader'
    follower: str = 'follower'
    fiducial_id: int = course_marker.marker_id
    target_band: tuple = (0.5, 1.5)
    loss_timeout: float = 1.0
    room_tolerance: float = 0.4
    moving_speed: float = 0.05
    sample_period: float = 0.1
    contact_merge: float = 0.5
    time_limit: float = 900.0
    settle_time: float = 1.0
    output_dir: str = '.'
    exit_when_done: bool = True
    publish_markers: bool = True
    final_distance_limit: float = 1.0
    watch_nodes: tuple = ()
    startup_timeout: float = 60.0
    respawn_grace: float = 15.0
    stall_timeout: float = 90.0
    teleport_distance: float = 0.5
    world_file: str = ''
    waypoint_file: str = ''


_POSITIVE = ('loss_timeout', 'room_tolerance', 'sample_period', 'time_limit',
             'final_distance_limit', 'startup_timeout', 'respawn_grace', 'stall_timeout',
             'teleport_distance')
_NON_NEGATIVE = ('moving_speed', 'contact_merge', 'settle_time')
_MAY_BE_EMPTY = ('output_dir', 'world_file', 'waypoint_file')


def _number(source, key, value):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ConfigError(f'{source}: {key} = {value!r}: expected a finite number')
    return float(value)


def _check(source, key, value, default):
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise ConfigError(f'{source}: {key} = {value!r}: expected true or false')
        return value
    if isinstance(default, int):
        if isinstance(value, bool) or not isinstance(value, int) or value < 0:
            raise ConfigError(f'{source}: {key} = {value!r}: expected an integer >= 0')
        return value
    if isinstance(default, str):
        if not isinstance(value, str) or (key not in _MAY_BE_EMPTY and not value):
            raise ConfigError(f'{source}: {key} = {value!r}: expected a non-empty string')
        return value
    if key == 'watch_nodes':
        if not isinstance(value, (list, tuple)) or not all(
                isinstance(name, str) and name.startswith('/') for name in value):
            raise ConfigError(f'{source}: {key} = {value!r}: expected a list of node names '
                              "starting with '/'")
        return tuple(value)
    if isinstance(default, tuple):
        if not isinstance(value, (list, tuple)) or len(value) != 2:
            raise ConfigError(f'{source}: {key} = {value!r}: expected [low, high] in m')
        low, high = (_number(source, key, v) for v in value)
        if not 0.0 <= low < high:
            raise ConfigError(f'{source}: {key} = {value!r}: expected 0 <= low < high')
        return (low, high)
    number = _number(source, key, value)
    if key in _POSITIVE and number <= 0.0:
        raise ConfigError(f'{source}: {key} = {value!r}: expected a number > 0')
    if key in _NON_NEGATIVE and number < 0.0:
        raise ConfigError(f'{source}: {key} = {value!r}: expected a number >= 0')
    return number


def load_config(values, source='evaluator'):
    """Returns an EvaluatorConfig from a mapping of parameter names to values."""
    if not isinstance(values, dict):
        raise ConfigError(f'{source}: expected a mapping of parameters, got {values!r}')
    defaults = EvaluatorConfig()
    known = {field.name for field in dataclasses.fields(EvaluatorConfig)}
    checked = {}
    for key, value in values.items():
        if key not in known:
            raise ConfigError(f'{source}: unknown parameter {key!r} (known: '
                              f'{", ".join(sorted(known))})')
        checked[key] = _check(source, key, value, getattr(defaults, key))
    config = dataclasses.replace(defaults, **checked)
    if config.leader == config.follower:
        raise ConfigError(f'{source}: follower = {config.follower!r}: must differ from leader')
    return config
