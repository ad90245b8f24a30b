"""The criteria a finished mission is judged on: succeeded only when every one is met."""
from leader_follower.evaluation.end_condition import FAILED, SUCCEEDED


def failed_criteria(metrics, final_distance_limit):
    """A list of {'criterion', 'value', 'required', 'text'} for each criterion not met."""
    failures = []
    rooms = metrics['rooms']
    if not rooms['all_reached']:
        missed = ', '.join(rooms['names_missed']) or 'none recorded'
        failures.append({'criterion': 'rooms', 'value': rooms['reached'],
                         'required': rooms['total'],
                         'text': f"rooms reached {rooms['reached']} of {rooms['total']}; "
                                 f"not reached: {missed}"})
    final = metrics['final_distance']
    if final is None or final > final_distance_limit:
        shown = 'unknown' if final is None else f'{final:.2f} m'
        failures.append({'criterion': 'final_distance', 'value': final,
                         'required': final_distance_limit,
                         'text': f'final distance {shown} > {final_distance_limit:g} m'})
    hits = metrics['collisions']
    if hits['total'] > 0:
        failures.append({'criterion': 'collisions', 'value': hits['total'], 'required': 0,
                         'text': f"{hits['total']} collisions (robot-robot "
                                 f"{hits['robot_robot']}, robot-wall {hits['robot_wall']})"})
    return failures


def judge(metrics, final_distance_limit):
    """(SUCCEEDED or FAILED, the failed criteria) of a mission that ended."""
    failures = failed_criteria(metrics, final_distance_limit)
    return (FAILED if failures else SUCCEEDED), failures
