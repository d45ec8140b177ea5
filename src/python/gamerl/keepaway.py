"""Keepaway N vs M as a PettingZoo AEC environment: the SMDP env of every such family
(smdp_env.py: only a keeper with the ball decides; the protocol, rewards and the parallel form
are there), with Keepaway's own beside: agents named keeper_k, rewards in simulated seconds (the
SMDP reward of Stone, Sutton & Kuhlmann 2005: the seconds since the keeper's own last decision),
how the episode ended in each keeper's final info, the noise and time limit as arguments, and
the field rendered as an image or text."""
import numpy as np

from . import _envs, arguments, env_classes
from .smdp_env import SmdpEnv, as_parallel

CYCLE_SECONDS = 0.1
_COLOURS = {"field": (46, 125, 50), "line": (235, 235, 235), "keeper": (21, 101, 192), "taker": (198, 40, 40),
            "ball": (255, 255, 255), "decider": (255, 213, 79)}
_TEXT_CELLS = 25  # the text frame's rows and columns


class KeepawayEnv(SmdpEnv):
    metadata = {"render_modes": ["human", "rgb_array", "ansi"], "render_fps": round(1 / CYCLE_SECONDS), "is_parallelizable": False,
                "name": "keepaway"}
    agent_prefix = "keeper"

    def __init__(self, name="keepaway-3v2", render_mode=None, noise=True, max_episode_seconds=600.0, pixels_per_metre=16):
        self._noise = arguments.flag(noise, "noise", "make")
        self._max_episode_seconds = arguments.number(max_episode_seconds, "max_episode_seconds", "make")
        if not arguments.number(pixels_per_metre, "pixels_per_metre", "make") > 0:
            raise ValueError(f"make: pixels_per_metre must be > 0, got {pixels_per_metre!r}")
        super().__init__(name, render_mode)
        self._arguments.update(noise=noise, max_episode_seconds=max_episode_seconds, pixels_per_metre=pixels_per_metre)
        self.pixels_per_metre = pixels_per_metre

    def _make_task(self, name):
        return _envs.Keepaway(name, self._noise, self._max_episode_seconds)

    def _reward_for(self, cycles):
        return cycles * CYCLE_SECONDS

    def _end_info(self):
        return {"end": self._task.end, "seconds": self._task.seconds}

    # Where the simulation stands, for policies and tests.
    @property
    def cycle(self):
        return self._task.time

    @property
    def seconds(self):
        return self._task.seconds

    @property
    def episode_end(self):
        """'none' while running, else 'ball_out', 'taken' or 'time_limit'."""
        return self._task.end

    def render(self):
        """rgb_array: the field as an image; ansi: as text; human: that text printed (no window
        toolkit is assumed), returning None, as after every reset and decision."""
        if self.render_mode == "rgb_array":
            return self._image()
        if self.render_mode == "ansi":
            return self._text()
        if self.render_mode == "human":
            print(self._text(), flush=True)
        return None

    def _players(self):
        """(x, y, kind) of every player, then the ball; kind: 'keeper', 'taker' or 'ball'."""
        positions, _ = self._task.snapshot()
        keepers = self._task.keepers
        return [(x, y, "keeper" if i < keepers else "taker") for i, (x, y) in enumerate(positions[:-1])] + [(*positions[-1], "ball")]

    def _image(self):
        ppm = self.pixels_per_metre
        side = int(round(self._task.field_size * ppm))
        image = np.empty((side, side, 3), dtype=np.uint8)
        image[:] = _COLOURS["field"]
        image[[0, -1], :] = _COLOURS["line"]
        image[:, [0, -1]] = _COLOURS["line"]
        ys, xs = np.mgrid[0:side, 0:side]

        def disc(x, y, radius, colour):
            cx, cy = x * ppm, (self._task.field_size - y) * ppm  # y up, as the viewer draws it
            image[(xs - cx) ** 2 + (ys - cy) ** 2 <= (radius * ppm) ** 2] = colour

        for i, (x, y, kind) in enumerate(self._players()):
            if kind == "ball":
                disc(x, y, 0.25, _COLOURS["ball"])
                continue
            if i == self._task.decider:
                disc(x, y, 0.55, _COLOURS["decider"])
            disc(x, y, 0.45, _COLOURS[kind])
        return image

    def _text(self):
        """Keeper k as its digit (* for the one deciding), takers T, the ball o, y up."""
        cells = [["."] * _TEXT_CELLS for _ in range(_TEXT_CELLS)]
        size = self._task.field_size

        def cell(x, y):
            return (min(_TEXT_CELLS - 1, max(0, int((size - y) / size * _TEXT_CELLS))), min(_TEXT_CELLS - 1, max(0, int(x / size * _TEXT_CELLS))))

        players = self._players()
        row, col = cell(*players[-1][:2])
        cells[row][col] = "o"
        for i, (x, y, kind) in enumerate(players[:-1]):
            row, col = cell(x, y)
            cells[row][col] = "T" if kind == "taker" else "*" if i == self._task.decider else str(i)
        end = self._task.end
        status = f"{self.agent_selection} decides" if end == "none" else f"episode over ({end})"
        return f"{self.name}  {self._task.seconds:.1f} s  {status}\n" + "\n".join("".join(r) for r in cells)



def parallel_env(name="keepaway-3v2", **kwargs):
    """Keepaway in PettingZoo's parallel API (smdp_env.as_parallel). Needs PettingZoo."""
    return as_parallel(KeepawayEnv(name, **kwargs))


env_classes.register("keepaway-NvM", KeepawayEnv)
