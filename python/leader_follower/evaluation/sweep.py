"""A sweep: worlds x tours x launch-argument values, each combination run with every seed;
read strictly from YAML and expanded into combinations (ranked in sweep_rank).

    worlds: [quick_test, small_house]   # required: names of config/worlds/NAME.yaml
    tours:                              # optional, default [world]
      - world                           # the world's own waypoints
      - random: {rooms: 3, seed: [1, 2], min_spacing: 1.0, clearance: 0.4}
    seeds: [1, 2, 3]                    # required: one run per seed and combination
    parameters:                         # optional: launch argument: values to sweep
      following_distance: [0.6, 0.8, 1.0]
    launch_args: {record: false}        # optional: fixed launch arguments

A random tour comes from leader_follower.random_tour.generate(world_file, rooms, seed,
min_spacing=..., clearance=...) (only the keys given are passed).
"""
import dataclasses
import importlib
import itertools

import yaml

KEYS = ('worlds', 'tours', 'seeds', 'parameters', 'launch_args')
RANDOM_KEYS = ('rooms', 'seed', 'min_spacing', 'clearance')


class SweepError(ValueError):
    """One line naming the file, the key and the value at fault."""


@dataclasses.dataclass
class Combination:
    name: str                 # folder name
    world: str
    tour: str                 # 'world' or 'random<rooms>-seed<seed>'
    parameters: dict          # swept launch arguments and their values here
    launch_args: list         # name:=value for every run of the combination
    random_tour: dict = None  # rooms, seed and options of a random tour


def _is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _is_int(value):
    return isinstance(value, int) and not isinstance(value, bool)


def _scalar(value):
    return isinstance(value, (str, int, float, bool))


def _arg_text(value):
    if isinstance(value, bool):
        return 'true' if value else 'false'
    return str(value)


class _Reader:
    def __init__(self, path, declared, reserved, world_exists):
        self.path, self.declared, self.reserved = path, declared, reserved
        self.world_exists = world_exists

    def fail(self, key, value, expected):
        raise SweepError(f'{self.path}: {key}: {value!r}: {expected}')

    def worlds(self, value):
        if not isinstance(value, list) or not value:
            self.fail('worlds', value, 'expected a non-empty list of world names')
        for world in value:
            if not isinstance(world, str) or not self.world_exists(world):
                self.fail('worlds', world, 'no such world (config/worlds/NAME.yaml)')
        return value

    def seeds(self, value):
        if (not isinstance(value, list) or not value
                or not all(_is_int(seed) for seed in value)):
            self.fail('seeds', value, 'expected a non-empty list of integers')
        if len(set(value)) != len(value):
            self.fail('seeds', value, 'expected every seed once')
        return value

    def tours(self, value):
        if not isinstance(value, list) or not value:
            self.fail('tours', value, "expected a non-empty list of 'world' or {random: ...}")
        tours = []
        for tour in value:
            if tour == 'world':
                tours.append(None)
            elif isinstance(tour, dict) and list(tour) == ['random']:
                tours.extend(self.random(tour['random']))
            else:
                self.fail('tours', tour, "expected 'world' or {random: {rooms: N, ...}}")
        return tours

    def random(self, value):
        if not isinstance(value, dict):
            self.fail('tours.random', value, 'expected a mapping')
        for key, item in value.items():
            if key not in RANDOM_KEYS:
                self.fail(f'tours.random.{key}', item,
                          f"unknown key (expected {', '.join(RANDOM_KEYS)})")
        for key in ('rooms', 'seed'):
            if key not in value:
                self.fail(f'tours.random.{key}', None, 'missing')
        if not _is_int(value['rooms']) or value['rooms'] < 1:
            self.fail('tours.random.rooms', value['rooms'], 'expected an integer >= 1')
        seeds = value['seed'] if isinstance(value['seed'], list) else [value['seed']]
        if not seeds or not all(_is_int(seed) for seed in seeds):
            self.fail('tours.random.seed', value['seed'],
                      'expected an integer or a list of integers')
        options = {}
        for key in ('min_spacing', 'clearance'):
            if key in value:
                if not _is_number(value[key]) or value[key] < 0:
                    self.fail(f'tours.random.{key}', value[key], 'expected a number >= 0')
                options[key] = float(value[key])
        return [dict(rooms=value['rooms'], seed=seed, **options) for seed in seeds]

    def argument(self, key, name):
        if not isinstance(name, str) or name not in self.declared:
            self.fail(key, name, 'not an argument of the launch file')
        if name in self.reserved:
            self.fail(key, name, 'set by the sweep itself')

    def parameters(self, value):
        if not isinstance(value, dict):
            self.fail('parameters', value, 'expected a mapping of launch argument: [values]')
        for name, values in value.items():
            self.argument(f'parameters.{name}', name)
            if (not isinstance(values, list) or not values
                    or not all(_scalar(v) for v in values)):
                self.fail(f'parameters.{name}', values, 'expected a non-empty list of values')
        return value

    def launch_args(self, value):
        if not isinstance(value, dict):
            self.fail('launch_args', value, 'expected a mapping of launch argument: value')
        for name, item in value.items():
            self.argument(f'launch_args.{name}', name)
            if not _scalar(item):
                self.fail(f'launch_args.{name}', item, 'expected a single value')
        return value


def load(path, declared, reserved, world_exists):
    """Reads and checks sweep file `path`. declared: the launch file's arguments;
    reserved: those the runner sets (seed, output folder, world, waypoints);
    world_exists(name) -> bool. Returns (combinations, seeds); raises SweepError."""
    try:
        with open(path) as stream:
            data = yaml.safe_load(stream)
    except OSError as error:
        raise SweepError(f'{path}: cannot be read: {error.strerror}') from None
    except yaml.YAMLError as error:
        mark = getattr(error, 'problem_mark', None)
        where = f' (line {mark.line + 1})' if mark else ''
        raise SweepError(f'{path}: not valid YAML{where}') from None
    reader = _Reader(path, set(declared), set(reserved), world_exists)
    if not isinstance(data, dict):
        reader.fail('(top level)', data, f"expected a mapping with {', '.join(KEYS)}")
    for key in data:
        if key not in KEYS:
            reader.fail(key, data[key], f"unknown key (expected {', '.join(KEYS)})")
    for key in ('worlds', 'seeds'):
        if key not in data:
            reader.fail(key, None, 'missing')
    worlds = reader.worlds(data['worlds'])
    seeds = reader.seeds(data['seeds'])
    tours = reader.tours(data.get('tours', ['world']))
    parameters = reader.parameters(data.get('parameters') or {})
    fixed = reader.launch_args(data.get('launch_args') or {})
    for name in fixed:
        if name in parameters:
            reader.fail(f'launch_args.{name}', fixed[name], 'also swept in parameters')
    return expand(worlds, tours, parameters, fixed), seeds


def _tour_name(tour):
    return 'world' if tour is None else f"random{tour['rooms']}-seed{tour['seed']}"


def expand(worlds, tours, parameters, fixed):
    """Every world x tour x combination of parameter values, in file order."""
    names = list(parameters)
    combinations = []
    for world, tour, values in itertools.product(
            worlds, tours, itertools.product(*(parameters[n] for n in names))):
        swept = dict(zip(names, values))
        name = '-'.join([world, _tour_name(tour)]
                        + [f'{n}={_arg_text(v)}' for n, v in swept.items()])
        arguments = {'world': world, **fixed, **swept}
        combinations.append(Combination(
            name=name.replace('/', '_').replace(' ', '_'), world=world,
            tour=_tour_name(tour), parameters=swept,
            launch_args=[f'{n}:={_arg_text(v)}' for n, v in arguments.items()],
            random_tour=tour))
    return combinations


def generate_tour(world_file, tour, label):
    """The random tour's waypoints from leader_follower.random_tour, imported here."""
    try:
        module = importlib.import_module('leader_follower.random_tour')
    except ImportError:
        raise SweepError(f'{label}: a random tour needs leader_follower.random_tour '
                         '(the random-tour generator), which this build does not '
                         'have') from None
    options = {key: tour[key] for key in ('min_spacing', 'clearance') if key in tour}
    try:
        return module.generate(world_file, tour['rooms'], tour['seed'], **options)
    except (ValueError, RuntimeError) as error:
        raise SweepError(f'{label}: random tour of {world_file}: {error}') from None
