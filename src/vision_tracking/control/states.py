"""The follower's states: the tracker controller's state, the text of trajectory_follower's
~state topic, what the evaluator and the actions read from it."""
import enum


class FollowerState(str, enum.Enum):
    """One state of the follower. A str: it equals its topic text (``FollowerState.LIVE ==
    'live'``), is published as it, and ``FollowerState(text)`` reads a text back."""

    CAPTURING = 'capturing'   # paper mode: recording the target's lap (Algorithm 1's frames)
    FOLLOWING = 'following'   # paper mode: flying the desired trajectory point to point
    DONE = 'done'             # paper mode: every waypoint reached
    LIVE = 'live'             # live mode: following the target's estimate
    HOLDING = 'holding'       # hovering: no trusted pose, or no target (yet)
    SEARCHING = 'searching'   # live mode: climbing to find a lost target
    STOPPED = 'stopped'       # hovering on a user's stop (~stop, an action preempted)

    # hashed as its text: a set or a dict of states takes the text too
    __hash__ = str.__hash__

    def __str__(self):
        return self.value

    def __format__(self, spec):
        return format(self.value, spec)


#: the states in which the follower hovers instead of doing its job
HOVERING = (FollowerState.HOLDING, FollowerState.SEARCHING, FollowerState.STOPPED)
