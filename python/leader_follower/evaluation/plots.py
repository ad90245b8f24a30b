"""Headless pictures of a run (matplotlib's Agg canvas, no display): the top-down view and
the follower-leader distance over time."""
import bisect

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from leader_follower.evaluation.runlog import MODES

MODE_COLOURS = {'detect_follow': '#2ca02c', 'rotate_search': '#ff7f0e', 'explore': '#9467bd',
                'stopped': '#7f7f7f', 'unknown': '#bcbcbc'}
LEADER_COLOUR, FOLLOWER_COLOUR = '#1f77b4', '#d62728'


def new_figure(width, height, dpi=100):
    figure = Figure(figsize=(width, height), dpi=dpi)
    FigureCanvasAgg(figure)
    return figure


def mode_at(log, times):
    """The follower's mode at each time ('unknown' before its first mode message)."""
    starts = [m.t for m in log.modes]
    names = [m.mode for m in log.modes]
    out = []
    for t in times:
        i = bisect.bisect_right(starts, t) - 1
        out.append(names[i] if i >= 0 else 'unknown')
    return out


def map_image(grid):
    """RGB image of an occupancy grid: free white, occupied black, unknown grey."""
    rgb = np.full(grid.data.shape + (3,), 0.82)
    rgb[grid.data == 0] = 1.0
    occupied = grid.data > 0
    rgb[occupied] = (1.0 - grid.data[occupied] / 100.0)[:, None] * 0.6
    return rgb


def grid_extent(grid):
    height, width = grid.data.shape
    return (grid.origin_x, grid.origin_x + width * grid.resolution,
            grid.origin_y, grid.origin_y + height * grid.resolution)


def draw_map(axes, grid):
    if grid is not None:
        axes.imshow(map_image(grid), origin='lower', extent=grid_extent(grid),
                    interpolation='nearest', zorder=0)


def decimate(track, period):
    """The poses of a track at least `period` s apart (first and last kept)."""
    kept = track[:1]
    for pose in track[1:]:
        if pose.t - kept[-1].t >= period:
            kept.append(pose)
    if track and kept[-1] is not track[-1]:
        kept.append(track[-1])
    return kept


def track_xy(track):
    return np.array([(p.x, p.y) for p in track]).reshape(-1, 2)


def mode_segments(log, track, width, zorder):
    xy = track_xy(track)
    segments = np.stack([xy[:-1], xy[1:]], axis=1) if len(xy) > 1 else np.empty((0, 2, 2))
    colours = [MODE_COLOURS.get(m, MODE_COLOURS['unknown'])
               for m in mode_at(log, [p.t for p in track[:-1]])]
    return LineCollection(segments, colors=colours, linewidths=width, zorder=zorder,
                          capstyle='round')


def position_at(track, t):
    times = [p.t for p in track]
    i = min(max(bisect.bisect_left(times, t), 0), len(track) - 1)
    return track[i].x, track[i].y


def known_bounds(grid):
    """Corners [[x0, y0], [x1, y1]] of the grid's known (not -1) cells, or None."""
    rows, cols = np.nonzero(grid.data != -1)
    if rows.size == 0:
        return None
    res = grid.resolution
    return np.array([[grid.origin_x + cols.min() * res, grid.origin_y + rows.min() * res],
                     [grid.origin_x + (cols.max() + 1) * res,
                      grid.origin_y + (rows.max() + 1) * res]])


def view_bounds(log, grid=None, margin=0.5):
    """(low, high) corners around the known map, the trajectories and the rooms."""
    parts = [track_xy(log.leader), track_xy(log.follower)]
    parts += [np.array([[u.x, u.y]]) for u in log.mission if not u.ended]
    if grid is not None and known_bounds(grid) is not None:
        parts.append(known_bounds(grid))
    xy = np.vstack(parts)
    low, high = xy.min(axis=0) - margin, xy.max(axis=0) + margin
    centre, size = (low + high) / 2.0, np.maximum(high - low, 2.0)
    return centre - size / 2.0, centre + size / 2.0


def frame_view(axes, log, grid=None):
    low, high = view_bounds(log, grid)
    axes.set_xlim(low[0], high[0])
    axes.set_ylim(low[1], high[1])
    axes.set_aspect('equal', adjustable='datalim')


def draw_events(axes, log, metrics):
    """Rooms, track losses and collisions on the top-down axes."""
    for room in metrics['rooms']['details']:
        reached = room['arrival'] is not None
        axes.plot(room['x'], room['y'], marker='*', markersize=16, zorder=5,
                  color='#ffbf00' if reached else '#ff00ff', markeredgecolor='black')
        axes.annotate(room['room'], (room['x'], room['y']), xytext=(6, 6),
                      textcoords='offset points', fontsize=9, zorder=6,
                      bbox={'boxstyle': 'round', 'fc': 'white', 'alpha': 0.8})
    for loss in metrics['tracking']['loss_events']:
        x, y = position_at(log.follower, loss['start'])
        axes.plot(x, y, marker='X', markersize=11, color='#ff7f0e', markeredgecolor='black',
                  zorder=7)
    for hit in metrics['collisions']['events']:
        axes.plot(hit['x'], hit['y'], marker='o', markersize=12, markerfacecolor='none',
                  markeredgecolor='red', markeredgewidth=2.5, zorder=7)


def legend_handles():
    handles = [Patch(color=MODE_COLOURS[m], label=m.replace('_', ' ')) for m in MODES]
    handles += [
        Line2D([], [], color='black', linewidth=4, alpha=0.45, label='leader (wide)'),
        Line2D([], [], color='black', linewidth=1.5, label='follower (thin)'),
        Line2D([], [], marker='*', linestyle='', color='#ffbf00', markeredgecolor='black',
               markersize=12, label='room (magenta: missed)'),
        Line2D([], [], marker='X', linestyle='', color='#ff7f0e', markeredgecolor='black',
               markersize=9, label='track loss'),
        Line2D([], [], marker='o', linestyle='', markerfacecolor='none',
               markeredgecolor='red', markeredgewidth=2, markersize=10, label='collision'),
    ]
    return handles


def draw_localization_error(axes, metrics):
    """Each robot's localization error (median / P95 / max) in a box in the corner."""
    lines = []
    for robot, error in metrics.get('localization', {}).items():
        if error.get('samples'):
            pos, yaw = error['position'], error['yaw_deg']
            lines.append(f"{robot} localization error: {pos['median']:.3f} / {pos['p95']:.3f} / "
                         f"{pos['max']:.3f} m, {yaw['median']:.1f} / {yaw['p95']:.1f} / "
                         f"{yaw['max']:.1f} deg")
    if lines:
        axes.text(0.01, 0.01, '\n'.join(['median / P95 / max'] + lines),
                  transform=axes.transAxes, fontsize=7, va='bottom', ha='left',
                  bbox={'facecolor': 'white', 'alpha': 0.85, 'edgecolor': 'grey'}, zorder=6)


def top_down(path, log, grid, metrics, title='leader_follower run'):
    """Writes the top-down PNG: map, both trajectories coloured by follower mode, events."""
    low, high = view_bounds(log, grid)
    ratio = (high[1] - low[1]) / (high[0] - low[0])
    figure = new_figure(10, float(np.clip(10 * ratio, 5, 14)))
    axes = figure.add_subplot(1, 1, 1)
    draw_map(axes, grid)
    leader = mode_segments(log, log.leader, 4.0, 2)
    leader.set_alpha(0.45)
    axes.add_collection(leader)
    axes.add_collection(mode_segments(log, log.follower, 1.5, 3))
    for track, colour, name in ((log.leader, LEADER_COLOUR, 'leader'),
                                (log.follower, FOLLOWER_COLOUR, 'follower')):
        axes.plot(track[0].x, track[0].y, 'o', color=colour, zorder=4)
        axes.plot(track[-1].x, track[-1].y, 's', color=colour, zorder=4)
        axes.annotate(f'{name} start', (track[0].x, track[0].y),
                      xytext=(-10, 8 if name == 'leader' else -14),
                      textcoords='offset points', fontsize=8, color=colour)
    draw_events(axes, log, metrics)
    frame_view(axes, log, grid)
    draw_localization_error(axes, metrics)
    rooms, hits = metrics['rooms'], metrics['collisions']
    axes.set_title(f"{title}: rooms {rooms['reached']}/{rooms['total']}, "
                   f"{metrics['tracking']['losses']} track losses, {hits['total']} collisions")
    axes.set_xlabel('x in map (m)')
    axes.set_ylabel('y in map (m)')
    axes.legend(handles=legend_handles(), loc='best', fontsize=8, framealpha=0.85)
    figure.tight_layout()
    figure.savefig(path)


def _spans(times, labels):
    """(start, end, label) runs of equal labels over a time grid."""
    spans, begin = [], 0
    for i in range(1, len(times) + 1):
        if i == len(times) or labels[i] != labels[begin]:
            spans.append((times[begin], times[min(i, len(times) - 1)], labels[begin]))
            begin = i
    return spans


def distance_plot(path, log, metrics, times, distance):
    """Writes the distance-over-time PNG with the target band, modes, losses and events."""
    figure = new_figure(11, 5)
    axes = figure.add_subplot(1, 1, 1)
    low, high = metrics['distance']['band']
    axes.axhspan(low, high, color='#2ca02c', alpha=0.12, label=f'target band {low:g}-{high:g} m')
    for begin, end, mode in _spans(list(times), mode_at(log, times)):
        axes.axvspan(begin, end, ymin=0.0, ymax=0.04, color=MODE_COLOURS.get(mode), lw=0)
    for loss in metrics['tracking']['loss_events']:
        end = loss['end'] if loss['end'] is not None else metrics['sim_time']['end']
        axes.axvspan(loss['start'], end, color='#ff7f0e', alpha=0.25, lw=0)
    axes.plot(times, distance, color='black', linewidth=1.2, label='follower-leader distance')
    for room in metrics['rooms']['details']:
        if room['arrival'] is not None:
            axes.axvline(room['arrival'], color='#1f77b4', linestyle='--', linewidth=0.8)
            axes.text(room['arrival'], 0.97, room['room'], rotation=90, fontsize=8,
                      va='top', ha='right', transform=axes.get_xaxis_transform())
    for hit in metrics['collisions']['events']:
        axes.axvline(hit['t'], color='red', linewidth=1.5)
    handles, _ = axes.get_legend_handles_labels()
    handles += [Patch(color='#ff7f0e', alpha=0.25, label='track loss'),
                Line2D([], [], color='red', label='collision'),
                Line2D([], [], color='#1f77b4', linestyle='--', label='room reached')]
    handles += [Patch(color=MODE_COLOURS[m], label=m.replace('_', ' ')) for m in MODES]
    axes.legend(handles=handles, loc='upper center', bbox_to_anchor=(0.5, -0.16), fontsize=7,
                ncol=6, frameon=False)
    dist = metrics['distance']
    if dist['median'] is not None:
        axes.set_title(f"follower-leader distance: median {dist['median']:.2f} m, "
                       f"P95 {dist['p95']:.2f} m, max {dist['max']:.2f} m, "
                       f"{100 * dist['in_band_share']:.0f} % in band")
    axes.set_xlabel('sim time (s)')
    axes.set_ylabel('distance (m)')
    top = max(float(np.max(distance)) if len(distance) else 0.0, high) * 1.15
    axes.set_ylim(0.0, top)
    if len(times):
        axes.set_xlim(times[0], times[-1])
    axes.grid(alpha=0.3)
    figure.tight_layout()
    figure.savefig(path)
