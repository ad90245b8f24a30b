"""A video of the run from its bag: the follower's camera beside the top-down view,
rendered headless (Agg) and encoded by ffmpeg (MP4) or Pillow (animated GIF)."""
import shutil
import subprocess

import numpy as np
from matplotlib.collections import LineCollection

from leader_follower.evaluation import plots

WIDTH, HEIGHT = 1280, 480
TRAIL_PERIOD = 0.25  # s of sim time between two points of a drawn trail


class VideoError(RuntimeError):
    """The video cannot be written; the text says why."""


class Mp4Writer:
    def __init__(self, path, fps):
        ffmpeg = shutil.which('ffmpeg')
        if ffmpeg is None:
            raise VideoError('ffmpeg is not installed (apt-get install ffmpeg), use --video gif')
        codec = 'libx264' if b'libx264' in subprocess.run(
            [ffmpeg, '-hide_banner', '-encoders'], capture_output=True).stdout else 'mpeg4'
        self.process = subprocess.Popen(
            [ffmpeg, '-y', '-loglevel', 'error', '-f', 'rawvideo', '-pix_fmt', 'rgba',
             '-s', f'{WIDTH}x{HEIGHT}', '-r', str(fps), '-i', '-', '-an', '-c:v', codec,
             '-pix_fmt', 'yuv420p', '-q:v', '4', path],
            stdin=subprocess.PIPE, stderr=subprocess.PIPE)
        self.path = path

    def add(self, rgba):
        try:
            self.process.stdin.write(rgba.tobytes())
        except BrokenPipeError:
            self.close()
            raise VideoError(f'ffmpeg stopped while writing {self.path}')

    def close(self):
        self.process.stdin.close()
        error = self.process.stderr.read().decode(errors='replace')
        if self.process.wait() != 0:
            raise VideoError(f'ffmpeg failed writing {self.path}: {error.strip()}')


class GifWriter:
    def __init__(self, path, fps):
        from PIL import Image
        self.image, self.path, self.fps, self.frames = Image, path, fps, []

    def add(self, rgba):
        frame = self.image.fromarray(np.ascontiguousarray(rgba[:, :, :3]))
        self.frames.append(frame.resize((WIDTH // 2, HEIGHT // 2)).quantize(colors=128))

    def close(self):
        if not self.frames:
            raise VideoError(f'no frame to write to {self.path}')
        self.frames[0].save(self.path, save_all=True, append_images=self.frames[1:],
                            duration=int(1000 / self.fps), loop=0)


class Scene:
    """The figure of one video frame; update(t, image) redraws only what moves."""

    def __init__(self, log, grid):
        self.log = log
        self.figure = plots.new_figure(WIDTH / 100, HEIGHT / 100)
        self.camera = self.figure.add_axes([0.0, 0.0, 0.5, 1.0])
        self.camera.set_axis_off()
        self.picture = self.camera.imshow(np.zeros((480, 640, 3), dtype=np.uint8))
        self.top = self.figure.add_axes([0.53, 0.06, 0.44, 0.88])
        plots.draw_map(self.top, grid)
        plots.frame_view(self.top, log, grid)
        self.top.tick_params(labelsize=7)
        self.tracks = {}
        for name, track, width in (('leader', log.leader, 3.5), ('follower', log.follower, 1.5)):
            track = plots.decimate(track, TRAIL_PERIOD)
            xy = plots.track_xy(track)
            times = np.array([p.t for p in track])
            colours = [plots.MODE_COLOURS.get(m) for m in plots.mode_at(log, times)]
            trail = LineCollection([], linewidths=width, alpha=0.5 if name == 'leader' else 1)
            self.top.add_collection(trail)
            colour = plots.LEADER_COLOUR if name == 'leader' else plots.FOLLOWER_COLOUR
            body, = self.top.plot([], [], marker='o', markersize=9, color=colour, zorder=6,
                                  linestyle='', label=name)
            self.tracks[name] = (times, xy, np.array(colours, dtype=object), trail, body)
        self.top.legend(loc='upper right', fontsize=7, framealpha=0.8)
        self.text = self.top.set_title('', fontsize=9)
        self.camera_text = self.camera.text(8, 24, 'no camera image', color='white',
                                            fontsize=10)

    def update(self, t, image):
        for times, xy, colours, trail, body in self.tracks.values():
            k = int(np.searchsorted(times, t, side='right'))
            trail.set_segments(np.stack([xy[:k - 1], xy[1:k]], axis=1) if k > 1 else [])
            trail.set_colors(list(colours[:max(k - 1, 0)]))
            if k:
                body.set_data([xy[k - 1, 0]], [xy[k - 1, 1]])
        mode = plots.mode_at(self.log, [t])[0]
        lead, follow = self.tracks['leader'][1], self.tracks['follower'][1]
        i = max(0, int(np.searchsorted(self.tracks['leader'][0], t, side='right')) - 1)
        j = max(0, int(np.searchsorted(self.tracks['follower'][0], t, side='right')) - 1)
        distance = float(np.hypot(*(lead[i] - follow[j])))
        self.text.set_text(f't = {t:6.1f} s   follower: {mode}   distance {distance:.2f} m')
        if image is not None:
            self.picture.set_data(image)
            self.picture.set_extent((-0.5, image.shape[1] - 0.5, image.shape[0] - 0.5, -0.5))
            self.camera_text.set_text('follower camera')
        self.figure.canvas.draw()
        return np.asarray(self.figure.canvas.buffer_rgba())


def render(path, log, grid, frames, start, end, fps=10.0, speed=4.0, kind='mp4'):
    """Writes the video; frames yields (t, rgb) in time order. Returns the frame count."""
    writer = Mp4Writer(path, fps) if kind == 'mp4' else GifWriter(path, fps)
    scene, image, pending, count = Scene(log, grid), None, next(frames, None), 0
    for t in np.arange(start, end + 1e-9, speed / fps):
        while pending is not None and pending[0] <= t:
            image, pending = pending[1], next(frames, None)
        writer.add(scene.update(t, image))
        count += 1
    writer.close()
    return count
