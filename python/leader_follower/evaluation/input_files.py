"""The run's input files checked before it starts, with the loaders the simulator and the
leader use: a world file or waypoint file that they cannot use ends the run at once with
outcome error and the loader's own message (file, key or room, field, value), instead of
waiting for the node that read it to be counted dead."""
from leader_follower.waypoints import WaypointError, load_waypoints


def input_file_errors(world_file='', waypoint_file=''):
    """The loaders' messages for the files given ('' = not checked); [] when both load."""
    errors = []
    if world_file:
        from leader_follower import _world
        try:
            _world.World.from_file(world_file, seed=0)
        except ValueError as error:  # _world.ConfigError names file, key and value
            errors.append(str(error))
    if waypoint_file:
        try:
            load_waypoints(waypoint_file)
        except WaypointError as error:
            errors.append(str(error))
    return errors
