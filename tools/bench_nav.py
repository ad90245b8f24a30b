#!/usr/bin/python3
"""Benchmark of the navigation core: the OMPL planner against the grid A* baseline on the same
costmap, and the controller's tracking error on a simulated unicycle. --stress: the stress
cases (test/fixtures/nav_stress) on the world simulator's Python bindings, time to each goal
against a straight drive at max_vel_x along the plan, and contacts. --service: the whole
mission runs (roslaunch) while a client calls make_plan of both robots; its latencies.

Prints the figures, the machine and the command. Run after a build:
    source build/ws/devel/setup.bash && /usr/bin/python3 tools/bench_nav.py
"""
import argparse
import math
import os
import platform
import random
import statistics
import subprocess
import sys
import time

import yaml

from leader_follower import _nav
from leader_follower.machine_info import commit, cpu_model

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STRESS = os.path.join(REPO, 'test', 'fixtures', 'nav_stress')
CONTROL_DT = 0.1  # s, controller_frequency 10 Hz


def path_length(path):
    return sum(math.dist(a, b) for a, b in zip(path, path[1:]))


def percentile(values, q):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(math.ceil(q / 100.0 * len(ordered))) - 1)]


def reachable_cells(costmap, grid):
    labels = grid.component_labels()
    counts = {}
    for label in labels:
        if label >= 0:
            counts[label] = counts.get(label, 0) + 1
    house = max(counts, key=counts.get)
    w = costmap.width
    return [(i % w, i // w) for i, label in enumerate(labels) if label == house]


def random_pairs(costmap, cells, count, seed):
    rng = random.Random(seed)
    pairs = []
    while len(pairs) < count:
        a, b = rng.sample(cells, 2)
        start, goal = costmap.cell_to_world(*a), costmap.cell_to_world(*b)
        if math.dist(start, goal) >= 1.0:
            pairs.append((start, goal))
    return pairs


def bench_planners(costmap, planner, grid, pairs):
    ompl_times, grid_times, ratios, failures = [], [], [], []
    for start, goal in pairs:
        t0 = time.perf_counter()
        optimum = grid.plan(start, goal)
        grid_times.append(time.perf_counter() - t0)
        result = planner.plan(start, goal)
        ompl_times.append(result["time"])
        if not result["ok"] or not optimum:
            failures.append((start, goal, result["error"]))
            continue
        ratios.append(result["length"] / path_length(optimum))
    return ompl_times, grid_times, ratios, failures


def robot_outline(centre, half=0.15, step=0.05):
    """Laser hits on the outline of a robot-sized square standing at centre."""
    n = round(2 * half / step)
    cx, cy = centre
    points = []
    for i in range(n + 1):
        t = -half + i * step
        points += [(cx + t, cy - half), (cx + t, cy + half)]
        points += [(cx - half, cy + t), (cx + half, cy + t)]
    return points


def bench_blocked(costmap, planner, grid, pairs):
    """Another robot stands on the middle of each roadmap plan: RRT-Connect plans around it."""
    times, ratios, failures, fallbacks = [], [], 0, 0
    for start, goal in pairs:
        free = planner.plan(start, goal)
        centre = free['path'][len(free['path']) // 2]
        if min(math.dist(centre, p) for p in (start, goal)) < 1.0:
            continue
        hits = robot_outline(centre)
        costmap.update_laser(centre, hits, [True] * len(hits))
        result = planner.plan(start, goal)
        optimum = grid.plan(start, goal)
        costmap.clear_laser_obstacles()
        if not optimum:
            continue  # the obstacle closed the only way: not a reachable pair any more
        times.append(result['time'])
        fallbacks += not result['from_roadmap']
        if result['ok']:
            ratios.append(result['length'] / path_length(optimum))
        else:
            failures += 1
    return times, ratios, failures, fallbacks


def rrt_planning_attempts():
    return 4  # PlannerParams::planning_attempts, as in config/navigation.yaml


def bench_controller(costmap, pairs, limit_s, controller):
    errors, finished, durations = [], 0, []
    for start, goal in pairs:
        navigator = _nav.Navigator(costmap, {}, controller)
        heading = math.atan2(goal[1] - start[1], goal[0] - start[0])
        pose = (start[0], start[1], heading)
        if navigator.start(pose, (goal[0], goal[1], 0.0), 0.0):
            continue
        now, dt = 0.0, 0.1
        while now < limit_s:
            step = navigator.update(pose, now, dt)
            if step["state"] not in ("planning", "controlling", "clearing"):
                break
            errors.append(step["tracking_error"])
            pose = _nav.integrate_unicycle(pose, step["v"], step["w"], dt)
            now += dt
        if step["state"] == "succeeded":
            finished += 1
            durations.append(now)
    return errors, finished, durations


def robot_params(robot):
    """The controller limits of config/navigation.yaml and navigation_<robot>.yaml."""
    params = {}
    for name in ('navigation.yaml', f'navigation_{robot}.yaml'):
        with open(os.path.join(REPO, 'config', name), encoding='utf-8') as f:
            params.update((yaml.safe_load(f) or {}).get('DWAPlannerROS', {}))
    return {key: params[key] for key in ('max_vel_x', 'min_vel_x', 'max_vel_theta')}


def feed_scan(costmap, world, robot):
    x, y, yaw = world.pose(robot)
    ox, oy = _nav.LASER_OFFSET
    origin = (x + ox * math.cos(yaw) - oy * math.sin(yaw),
              y + ox * math.sin(yaw) + oy * math.cos(yaw))
    scan = world.scan(robot)
    ends, hits = [], []
    for i, r in enumerate(scan['ranges']):
        if math.isnan(r) or r < scan['range_min']:
            continue
        hit = math.isfinite(r) and r < scan['range_max']
        length = r if hit else scan['range_max']
        a = yaw + scan['angle_min'] + i * scan['angle_increment']
        ends.append((origin[0] + length * math.cos(a), origin[1] + length * math.sin(a)))
        hits.append(hit)
    costmap.update_laser(origin, ends, hits)


def bench_stress(_args):
    """Each goal case of the stress rostest, driven by the navigation core on the simulator."""
    from leader_follower import _world  # the world component's bindings, when built
    with open(os.path.join(STRESS, 'scenarios.yaml'), encoding='utf-8') as f:
        spec = yaml.safe_load(f)
    world = _world.World.from_file(os.path.join(STRESS, 'world.yaml'), seed=0)
    ticks = round(CONTROL_DT / world.dt)
    ratios, contacts, failures = [], 0, 0
    for case in spec['cases']:
        if 'goal' not in case:
            continue
        poses = {**spec['parking'], **case['place']}
        for robot in [r for r in world.robots if r not in case['place']] + list(case['place']):
            world.set_robot_pose(robot, *poses[robot])
        robot = case['robot']
        params = robot_params(robot)
        costmap = _nav.Costmap(os.path.join(STRESS, 'nav_stress.yaml'))
        navigator = _nav.Navigator(costmap, {}, params)
        world.contacts()
        feed_scan(costmap, world, robot)
        start = world.time
        error = navigator.start(world.pose(robot), tuple(case['goal']), start)
        state, text = ('aborted', error) if error else ('planning', '')
        length = _path_length(navigator.plan()) if not error else 0.0
        while state in ('planning', 'controlling', 'clearing') and world.time - start < 150.0:
            if world.scan_due(robot):
                feed_scan(costmap, world, robot)
            step = navigator.update(world.pose(robot), world.time, CONTROL_DT)
            state, text = step['state'], step['text'] or text
            world.set_command(robot, step['v'], step['w'])
            world.step(ticks)
        elapsed = world.time - start
        touched = world.contacts()
        contacts += len(touched)
        failures += state != case['expect']
        straight = length / params['max_vel_x']
        ratio = elapsed / straight if state == 'succeeded' and length > 0.3 else float('nan')
        if not math.isnan(ratio):
            ratios.append(ratio)
        print(f"stress {case['name']:34s} {robot:8s} {state:10s} (expected {case['expect']}) "
              f"{elapsed:5.1f} s, plan {length:4.2f} m, straight drive {straight:4.1f} s, "
              f"ratio {ratio:.2f}, contacts {len(touched)}" + (f" ({text})" if text else ''))
    print(f"stress: {len(ratios)} goals with a plan; time / straight drive at max_vel_x: max "
          f"{max(ratios):.2f}, mean {statistics.mean(ratios):.2f}; contacts {contacts}; "
          f"unexpected outcomes {failures}")
    return 0 if contacts == 0 and failures == 0 else 1


def _path_length(path):
    return sum(math.dist(a, b) for a, b in zip(path, path[1:]))


def bench_service(args):
    """make_plan latency seen by a client while the whole mission runs."""
    import rospy
    from geometry_msgs.msg import PoseStamped
    from nav_msgs.srv import GetPlan
    env = dict(os.environ, ROS_MASTER_URI=f'http://127.0.0.1:{args.port}',
               ROS_IP='127.0.0.1', ROS_HOSTNAME='127.0.0.1')
    os.environ.update(env)
    master = subprocess.Popen(['roscore', '-p', str(args.port)], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    launch = subprocess.Popen(
        ['roslaunch', '--wait', 'leader_follower', 'mission.launch', f'world:={args.world}',
         'record:=false', f'real_time_factor:={args.real_time_factor}',
         'output_dir:=/tmp/bench_nav_service'],
        env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    times, empty, calls = [], 0, 0
    trivial = []  # goals outside the map: the same path through the node, no planning
    try:
        rospy.init_node('bench_nav_service', disable_signals=True)
        services = {}
        for robot in ('leader', 'follower'):
            name = f'/{robot}/move_base/make_plan'
            rospy.wait_for_service(name, 120.0)
            services[robot] = rospy.ServiceProxy(name, GetPlan, persistent=True)
        rng = random.Random(args.seed)
        costmap = _nav.Costmap(os.path.join(REPO, 'maps', f'{args.world}.yaml'))
        planner = _nav.OmplPlanner(costmap)
        cells = reachable_cells(costmap, _nav.GridPlanner(costmap, planner.clearance))
        wall_start = time.monotonic()
        while launch.poll() is None and time.monotonic() - wall_start < args.service_limit:
            robot = rng.choice(sorted(services))
            goal = PoseStamped()
            goal.header.frame_id = 'map'
            goal.pose.position.x, goal.pose.position.y = costmap.cell_to_world(*rng.choice(cells))
            goal.pose.orientation.w = 1.0
            outside = PoseStamped()
            outside.header.frame_id = 'map'
            outside.pose.position.x = outside.pose.position.y = 1e3
            outside.pose.orientation.w = 1.0
            try:
                t0 = time.perf_counter()
                answer = services[robot](PoseStamped(), goal, 0.0)
                times.append(time.perf_counter() - t0)
                time.sleep(0.5 / args.service_rate)
                t0 = time.perf_counter()
                services[robot](PoseStamped(), outside, 0.0)
                trivial.append(time.perf_counter() - t0)
            except (rospy.ServiceException, rospy.ROSException):
                break  # the mission ended and took move_base down
            calls += 1
            empty += not answer.plan.poses
            time.sleep(0.5 / args.service_rate)
        wall = time.monotonic() - wall_start
    finally:
        for process in (launch, master):
            if process.poll() is None:
                process.terminate()
                try:
                    process.wait(30)
                except subprocess.TimeoutExpired:
                    process.kill()
    ms = 1000.0
    print(f"make_plan from a client during the mission ({args.world}, real_time_factor "
          f"{args.real_time_factor}, {wall:.0f} s wall): {calls} calls, median "
          f"{statistics.median(times) * ms:.1f} ms, P95 {percentile(times, 95) * ms:.1f} ms, "
          f"max {max(times) * ms:.1f} ms, {empty} empty plans; the same calls with a goal "
          f"outside the map (answered before any planning): median "
          f"{statistics.median(trivial) * ms:.1f} ms, P95 {percentile(trivial, 95) * ms:.1f} ms")
    return 0


def print_header():
    print("command: /usr/bin/python3 tools/bench_nav.py " + " ".join(sys.argv[1:]))
    print(f"machine: {platform.node()} {cpu_model()}, {os.cpu_count()} cpus, Python "
          f"{platform.python_version()}, {platform.platform()}, load average "
          f"{os.getloadavg()[0]:.1f}")
    print(f"commit: {commit(REPO)}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map", default=os.path.join(REPO, "maps", "small_house.yaml"))
    parser.add_argument("--pairs", type=int, default=200)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--drives", type=int, default=20, help="pairs driven by the controller")
    parser.add_argument("--stress", action="store_true", help="the stress cases only")
    parser.add_argument("--service", action="store_true",
                        help="make_plan latency during the whole mission only")
    parser.add_argument("--world", default="small_house", help="--service: the mission's world")
    parser.add_argument("--real_time_factor", type=float, default=5.0)
    parser.add_argument("--port", type=int, default=11741, help="--service: ROS master port")
    parser.add_argument("--service_rate", type=float, default=10.0, help="calls per wall second")
    parser.add_argument("--service_limit", type=float, default=900.0, help="wall s at most")
    args = parser.parse_args()
    print_header()
    if args.stress:
        return bench_stress(args)
    if args.service:
        return bench_service(args)

    costmap = _nav.Costmap(args.map)
    planner = _nav.OmplPlanner(costmap)
    grid = _nav.GridPlanner(costmap, planner.clearance)
    cells = reachable_cells(costmap, grid)
    pairs = random_pairs(costmap, cells, args.pairs, args.seed)
    ompl_times, grid_times, ratios, failures = bench_planners(costmap, planner, grid, pairs)

    ms = 1000.0
    print(f"map: {os.path.relpath(args.map, REPO)}, clearance {planner.clearance:.3f} m, "
          f"{len(cells)} reachable cells, {len(pairs)} pairs (seed {args.seed}, >= 1 m apart)")
    print(f"OMPL   planning time: median {statistics.median(ompl_times) * ms:.1f} ms, "
          f"P95 {percentile(ompl_times, 95) * ms:.1f} ms, max {max(ompl_times) * ms:.1f} ms")
    print(f"grid A* planning time: median {statistics.median(grid_times) * ms:.1f} ms, "
          f"P95 {percentile(grid_times, 95) * ms:.1f} ms, max {max(grid_times) * ms:.1f} ms")
    print(f"OMPL success: {len(pairs) - len(failures)}/{len(pairs)} "
          f"({100.0 * (len(pairs) - len(failures)) / len(pairs):.1f} %)")
    for start, goal, error in failures[:5]:
        print(f"  failed {start} -> {goal}: {error}")
    if ratios:
        print(f"path length / grid optimum: mean {statistics.mean(ratios):.3f}, "
              f"median {statistics.median(ratios):.3f}, P95 {percentile(ratios, 95):.3f}, "
              f"max {max(ratios):.3f}, pairs above 1.10: {sum(r > 1.10 for r in ratios)}")

    times, blocked_ratios, blocked_failures, fallbacks = bench_blocked(costmap, planner, grid,
                                                                       pairs)
    print(f"with a robot-sized laser obstacle on the plan ({len(times)} pairs, "
          f"{fallbacks} planned by RRT-Connect): median {statistics.median(times) * ms:.1f} ms, "
          f"P95 {percentile(times, 95) * ms:.1f} ms, success {len(times) - blocked_failures}/"
          f"{len(times)}, length / grid optimum median {statistics.median(blocked_ratios):.3f}, "
          f"P95 {percentile(blocked_ratios, 95):.3f}")

    rrt = _nav.OmplPlanner(costmap, roadmap_milestones=0)
    rrt_times, _, rrt_ratios, rrt_failures = bench_planners(costmap, rrt, grid, pairs)
    print(f"ablation, RRT-Connect alone (no roadmap, {rrt_planning_attempts()} attempts): "
          f"median {statistics.median(rrt_times) * ms:.1f} ms, P95 "
          f"{percentile(rrt_times, 95) * ms:.1f} ms, success {len(pairs) - len(rrt_failures)}/"
          f"{len(pairs)}, length / grid optimum mean {statistics.mean(rrt_ratios):.3f}, P95 "
          f"{percentile(rrt_ratios, 95):.3f}, max {max(rrt_ratios):.3f}, pairs above 1.10: "
          f"{sum(r > 1.10 for r in rrt_ratios)}")

    for label, controller in (("follower (0.26 m/s)", {}),
                              ("leader (0.18 m/s)", {"max_vel_x": 0.18})):
        errors, finished, durations = bench_controller(costmap, pairs[:args.drives], 300.0,
                                                       controller)
        print(f"controller {label}: {finished}/{args.drives} goals reached; tracking error "
              f"mean {100 * statistics.mean(errors):.1f} cm, P95 {100 * percentile(errors, 95):.1f}"
              f" cm, max {100 * max(errors):.1f} cm; mean time to goal "
              f"{statistics.mean(durations):.1f} s (sim)")
    return 0 if not failures else 1


if __name__ == "__main__":
    sys.exit(main())
