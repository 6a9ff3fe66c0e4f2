"""Frames of an episode (the tether's attitude and the altitude history), drawn off-screen
for "rgb_array" and shown in a window for "human"."""

from __future__ import annotations

import math

import numpy as np

from edt_gym.constants import R_EARTH, SECONDS_PER_DAY


def render_frame(sim, history, width=720, height=360) -> np.ndarray:
    """(height, width, 3) uint8: left, the tether in the orbital frame (in-plane view x-y
    with the pitch, out-of-plane view x-z with the roll); right, the semi-major axis
    above R_E against days."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width / 100, height / 100), dpi=100)
    canvas = FigureCanvasAgg(fig)
    ax1, ax2, ax3 = fig.add_subplot(1, 3, 1), fig.add_subplot(1, 3, 2), fig.add_subplot(1, 3, 3)
    theta, phi = float(sim.states[0, 6]), float(sim.states[0, 7])
    et = np.array([math.cos(phi) * math.cos(theta), math.cos(phi) * math.sin(theta),
                   math.sin(phi)])
    for ax, (i, j), label in ((ax1, (1, 0), "in plane: y (flight) / x (zenith)"),
                              (ax2, (2, 0), "out of plane: z (normal) / x (zenith)")):
        ax.plot([0, et[i]], [0, et[j]], "-", color="tab:orange", lw=3)
        ax.plot([0], [0], "s", color="tab:blue", ms=10)
        ax.plot([et[i]], [et[j]], "o", color="tab:red", ms=6)
        ax.set_xlim(-1.1, 1.1)
        ax.set_ylim(-1.1, 1.1)
        ax.set_aspect("equal")
        ax.set_title(label, fontsize=7)
        ax.tick_params(labelsize=6)
    ax1.set_xlabel(f"theta = {math.degrees(theta):.1f} deg", fontsize=7)
    ax2.set_xlabel(f"phi = {math.degrees(phi):.1f} deg", fontsize=7)
    if history:
        h = np.array(history)
        ax3.plot(h[:, 0] / SECONDS_PER_DAY, (h[:, 1] - R_EARTH) / 1e3, color="tab:blue", lw=1)
    ax3.set_xlabel("days", fontsize=7)
    ax3.set_ylabel("a - R_E [km]", fontsize=7)
    ax3.tick_params(labelsize=6)
    fig.tight_layout()
    canvas.draw()
    frame = np.asarray(canvas.buffer_rgba())[:, :, :3].copy()
    return frame


class HumanWindow:
    """A matplotlib window that shows the latest frame ("human" render mode), updated
    without blocking; with a non-interactive backend (no display) it draws off-screen."""

    def __init__(self):
        import matplotlib.pyplot as plt

        self._plt = plt
        self.fig, self.ax = plt.subplots(figsize=(7.2, 3.6))
        self.ax.set_axis_off()
        self.fig.subplots_adjust(0, 0, 1, 1)
        self._image = None

    def show(self, frame: np.ndarray):
        if self._image is None:
            self._image = self.ax.imshow(frame)
        else:
            self._image.set_data(frame)
        self.fig.canvas.draw_idle()
        self.fig.canvas.flush_events()
        self._plt.pause(0.001)

    def close(self):
        self._plt.close(self.fig)
