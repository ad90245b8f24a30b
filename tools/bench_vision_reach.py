#!/usr/bin/python3
"""Detection reach of the follower's camera: detection rate and pose error of the 0.15 m
marker at 640x480 by distance and by angle, with the R200 effects of config/camera.yaml on
and off (no ROS master).

    /usr/bin/python3 tools/bench_vision_reach.py [--trials 40] [--plot docs/images/vision_reach.png]

Each cell is `trials` frames of the leader's back plate seen by the follower's camera in an
empty 16 m x 16 m room: the plate centre on the optical axis at the distance, turned by the
angle about the vertical, shifted sideways by up to 0.2 m, while the follower drives at
0-0.26 m/s and turns at -0.5..0.5 rad/s (uniform, seeded), so the motion blur and the noise
differ from frame to frame. Each frame goes to a fresh detector searching the whole frame
(no region tracking, no pose history). Found: the marker's id is reported. Errors: distance
between the estimated and the true marker position (cm), and the angle between the estimated
and the true marker normal (deg). Ten frames of the scene before each cell let the auto
exposure settle.
"""
import argparse
import math
import os
import platform
import sys
import tempfile

import numpy as np
import yaml

from leader_follower import _vision
from leader_follower._core import course_marker, waffle
from leader_follower.marker_layout import course_layout
from leader_follower.machine_info import commit, cpu_model
from leader_follower.transforms import planar_matrix

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DISTANCES = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0]
ANGLES = [0, 15, 30, 45, 60, 65, 70, 75]
ANGLE_DISTANCE = 1.5  # m, where the angles are measured
BACK = course_layout().back  # the plate seen: the back face looks along -x of the leader


def empty_room(folder, size_m=16.0, resolution=0.05):
    cells = int(size_m / resolution)
    image = np.full((cells, cells), 254, np.uint8)
    image[0, :] = image[-1, :] = image[:, 0] = image[:, -1] = 0
    with open(os.path.join(folder, 'room.pgm'), 'wb') as f:
        f.write(b'P5\n%d %d\n255\n' % (cells, cells) + image.tobytes())
    with open(os.path.join(folder, 'room.yaml'), 'w') as f:
        yaml.safe_dump({'image': 'room.pgm', 'resolution': resolution,
                        'origin': [-size_m / 2, -size_m / 2, 0.0], 'negate': 0,
                        'occupied_thresh': 0.65, 'free_thresh': 0.196}, f)
    return os.path.join(folder, 'room.yaml')


def camera_config(effects):
    """The camera and the renderer's effects as config/camera.yaml gives them."""
    with open(os.path.join(ROOT, 'config', 'camera.yaml')) as f:
        c = yaml.safe_load(f)
    camera = _vision.PinholeCamera.from_hfov(c.get('width', waffle.camera_width),
                                             c.get('height', waffle.camera_height),
                                             c.get('hfov', waffle.camera_hfov))
    if not effects:
        return camera, None, 0.0
    camera.distortion = c['distortion']
    keys = ['read_noise_sd', 'shot_noise_gain', 'blur_sigma', 'exposure_time', 'vignetting',
            'brightness', 'auto_exposure', 'exposure_target', 'exposure_speed',
            'exposure_min_gain', 'exposure_max_gain']
    settings = {k: c[k] for k in keys}
    settings['offset'] = c['brightness_offset']
    return camera, settings, c['exposure_time']


class Bench:
    def __init__(self, map_yaml, effects, seed):
        self.renderer = _vision.Renderer(map_yaml)
        self.camera, settings, _ = camera_config(effects)
        if settings:
            self.renderer.set_effects(seed=seed, **settings)
        self.effects = effects
        self.rng = np.random.default_rng(seed)
        self.mount = _vision.waffle_camera_mount()
        self.plate_offset = _vision.upright_plate_offset(BACK.x, BACK.y, BACK.z, BACK.yaw)
        self.plates = [_vision.MarkerPlate('leader', self.plate_offset)]

    def view(self, distance, angle_deg, lateral):
        follower = planar_matrix(0.0, 0.0, 0.0)
        camera_in_map = follower @ self.mount
        cam = camera_in_map[:3, 3]
        yaw = math.radians(angle_deg)  # the back plate looks along -x of the leader
        offset_xy = np.array([[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]]
                             ) @ self.plate_offset[:2, 3]
        plate_xy = np.array([cam[0] + distance, cam[1] + lateral])
        leader = planar_matrix(*(plate_xy - offset_xy), yaw)
        truth = np.linalg.inv(camera_in_map) @ leader @ self.plate_offset
        return [('follower', follower), ('leader', leader)], camera_in_map, truth

    def frame(self, robots, camera_in_map):
        v = self.rng.uniform(0.0, waffle.max_linear_speed)
        w = self.rng.uniform(-0.5, 0.5)
        linear, angular = _vision.camera_motion(camera_in_map, camera_in_map[:3, 3] * [1, 1, 0],
                                                np.array([v, 0.0, 0.0]), np.array([0, 0, w]))
        return self.renderer.render(robots, self.plates, camera_in_map, self.camera, 'follower',
                                    linear=np.asarray(linear), angular=np.asarray(angular))

    def cell(self, distance, angle_deg, trials):
        robots, camera_in_map, _ = self.view(distance, angle_deg, 0.0)
        for _ in range(10):
            self.frame(robots, camera_in_map)
        found, position_cm, normal_deg = 0, [], []
        for _ in range(trials):
            robots, camera_in_map, truth = self.view(distance, angle_deg,
                                                     self.rng.uniform(-0.2, 0.2))
            image = self.frame(robots, camera_in_map)
            detector = _vision.Detector(track_regions=False)
            hits = [d for d in detector.detect(image, self.camera, 0.0) if d.id == 0]
            if not hits:
                continue
            found += 1
            d = hits[0]
            position_cm.append(100.0 * np.linalg.norm(np.asarray(d.translation) - truth[:3, 3]))
            cos = float(np.clip(np.asarray(d.rotation_matrix)[:, 2] @ truth[:3, 2], -1, 1))
            normal_deg.append(math.degrees(math.acos(cos)))
        return found / trials, position_cm, normal_deg


def summary(values):
    if not values:
        return '-', '-'
    return '%.1f' % np.median(values), '%.1f' % np.percentile(values, 95)


def reach(rows, key):
    """Largest value of `key` up to which every cell is found at least 90 % of the time."""
    best = None
    for row in rows:
        if row['rate'] < 0.9:
            break
        best = row[key]
    return best


def plot(results, path):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex='col')
    for effects, style in ((True, 'o-'), (False, 's--')):
        label = 'R200 effects on' if effects else 'effects off'
        for col, (key, rows) in enumerate((('distance', results[effects]['distance']),
                                           ('angle', results[effects]['angle']))):
            x = [r[key] for r in rows]
            axes[0][col].plot(x, [100 * r['rate'] for r in rows], style, label=label)
            axes[1][col].plot(x, [np.median(r['position']) if r['position'] else np.nan
                                  for r in rows], style, label=label + ', median')
            axes[1][col].plot(x, [np.percentile(r['position'], 95) if r['position'] else np.nan
                                  for r in rows], style, alpha=0.4, label=label + ', P95')
    axes[0][0].set_ylabel('detection rate (%)')
    axes[1][0].set_ylabel('position error (cm)')
    axes[1][0].set_xlabel('distance (m), frontal')
    axes[1][1].set_xlabel('angle (deg) at %.1f m' % ANGLE_DISTANCE)
    for ax in axes.flat:
        ax.grid(True, alpha=0.3)
    for ax in axes[0]:
        ax.axhline(90, color='grey', lw=0.8)
        ax.set_ylim(-5, 105)
    axes[1][0].set_yscale('log')
    axes[1][1].set_yscale('log')
    axes[0][0].legend(loc='lower left')
    axes[1][1].legend(loc='upper left', fontsize=8)
    fig.suptitle('%.2f m marker, 640x480, whole-frame detection (tools/bench_vision_reach.py)'
                 % course_marker.size)
    fig.tight_layout()
    fig.savefig(path, dpi=80)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--trials', type=int, default=40)
    parser.add_argument('--seed', type=int, default=0)
    parser.add_argument('--plot', help='write the figure to this PNG')
    args = parser.parse_args()
    os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    print('command: /usr/bin/python3 ' + ' '.join(sys.argv))
    print('machine: %s, %s, %d cores online (pinned to one), load average %.1f, Python %s; '
          'commit %s' % (platform.node(), cpu_model(), os.cpu_count(), os.getloadavg()[0],
                         platform.python_version(), commit(ROOT)))
    results = {}
    with tempfile.TemporaryDirectory() as folder:
        map_yaml = empty_room(folder)
        for effects in (True, False):
            bench = Bench(map_yaml, effects, args.seed)
            results[effects] = {'distance': [], 'angle': []}
            for distance in DISTANCES:
                rate, position, normal = bench.cell(distance, 0.0, args.trials)
                results[effects]['distance'].append(
                    {'distance': distance, 'rate': rate, 'position': position, 'normal': normal})
            for angle in ANGLES:
                rate, position, normal = bench.cell(ANGLE_DISTANCE, angle, args.trials)
                results[effects]['angle'].append(
                    {'angle': angle, 'rate': rate, 'position': position, 'normal': normal})
    for key, unit, where in (('distance', 'm', 'frontal'),
                             ('angle', 'deg', 'at %.1f m' % ANGLE_DISTANCE)):
        print()
        print('| %s (%s), %s | found, on | found, off | position cm median / P95, on | '
              'off | normal deg median / P95, on | off |' % (key, unit, where))
        print('| --- | --- | --- | --- | --- | --- | --- |')
        for on, off in zip(results[True][key], results[False][key]):
            cells = [('%g' % on[key]), '%.0f %%' % (100 * on['rate']),
                     '%.0f %%' % (100 * off['rate'])]
            for metric in ('position', 'normal'):
                for row in (on, off):
                    cells.append('%s / %s' % summary(row[metric]))
            print('| ' + ' | '.join(cells) + ' |')
    print()
    for effects in (True, False):
        print('found >= 90 %% (%s, %d frames a cell): up to %s m frontal, up to %s deg at %.1f m'
              % ('effects on' if effects else 'effects off', args.trials,
                 reach(results[effects]['distance'], 'distance'),
                 reach(results[effects]['angle'], 'angle'), ANGLE_DISTANCE))
    if args.plot:
        plot(results, args.plot)
        print('plot: ' + os.path.relpath(args.plot, ROOT))


if __name__ == '__main__':
    main()
