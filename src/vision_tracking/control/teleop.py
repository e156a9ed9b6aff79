"""Keyboard teleoperation of the target, as the paper moved its target by keyboard.

Keys (world frame, the target keeps yaw 0):
  i / k   +x / -x        j / l   +y / -y        u / o   up / down
  space   stop           + / -   faster / slower
A key sets the velocity for ``hold`` s (the terminal's key repeat keeps it going).
"""
import numpy as np

KEYS = {'i': (1, 0, 0), 'k': (-1, 0, 0), 'j': (0, 1, 0), 'l': (0, -1, 0),
        'u': (0, 0, 1), 'o': (0, 0, -1), ' ': (0, 0, 0)}


class Teleop(object):
    """Turns key presses into a velocity (m/s); ``speed`` m/s (the target driver's
    ``~speed``), ``hold`` s."""

    def __init__(self, speed, hold=0.6):
        self.speed = float(speed)
        self.hold = float(hold)
        self.reset()

    def key(self, ch, now):
        """Take key ``ch`` at time ``now`` (s); True if it was a known key."""
        if ch == '+':
            self.speed *= 1.25
            return True
        if ch == '-':
            self.speed /= 1.25
            return True
        if ch not in KEYS:
            return False
        self.velocity = np.array(KEYS[ch], dtype=float) * self.speed
        self.until = now + self.hold
        return True

    def reset(self):
        self.velocity = np.zeros(3)
        self.until = -1.0

    def step(self, now):
        """Velocity (3,) m/s at ``now``: zero once the last key is older than ``hold``."""
        return self.velocity.copy() if now <= self.until else np.zeros(3)
