#!/usr/bin/python3
"""Benchmark of the navigation core: the OMPL planner against the grid A* baseline on the same
costmap, and the controller's tracking error on a simulated unicycle.

Prints the figures, the machine and the command. Run after a build:
    source build/ws/devel/setup.bash && /usr/bin/python3 tools/bench_nav.py
"""
import argparse
import math
import os
import platform
import random
import statistics
import sys
import time

from leader_follower import _nav

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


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
            if step["state"] != "following":
                break
            errors.append(step["tracking_error"])
            pose = _nav.integrate_unicycle(pose, step["v"], step["w"], dt)
            now += dt
        if step["state"] == "succeeded":
            finished += 1
            durations.append(now)
    return errors, finished, durations


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map", default=os.path.join(REPO, "maps", "small_house.yaml"))
    parser.add_argument("--pairs", type=int, default=200)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--drives", type=int, default=20, help="pairs driven by the controller")
    args = parser.parse_args()

    costmap = _nav.Costmap(args.map)
    planner = _nav.OmplPlanner(costmap)
    grid = _nav.GridPlanner(costmap, planner.clearance)
    cells = reachable_cells(costmap, grid)
    pairs = random_pairs(costmap, cells, args.pairs, args.seed)
    ompl_times, grid_times, ratios, failures = bench_planners(costmap, planner, grid, pairs)

    ms = 1000.0
    print("command: /usr/bin/python3 tools/bench_nav.py " + " ".join(sys.argv[1:]))
    print(f"machine: {platform.node()} {platform.machine()} {platform.processor() or ''} "
          f"{os.cpu_count()} cpus, Python {platform.python_version()}, {platform.platform()}")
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
