"""What a node knows of its inputs: their age and rate, and stamps that cannot be true.

ROS-free (times are passed in, sim seconds); the nodes publish it on /diagnostics through
vision_tracking.ros.diagnostics.Health.
"""
import math

OK, WARN, ERROR = 0, 1, 2        # diagnostic_msgs/DiagnosticStatus levels
#: s the clock may be behind an input's last stamp (a stamp a little ahead of the node's
#: clock) before it counts as the clock gone back (a bag looping, a simulator reset)
JUMP_BACK = 1.0


class StampGate(object):
    """Rejects a message whose stamp cannot be the present: older than ``max_age`` s or
    more than ``max_lead`` s ahead of the node's clock ``now`` (sim s), or not finite.

    ``check(t, now)`` returns None or the reason. A clock at 0 (no /clock yet) judges
    nothing. A clock that went back (a bag replay looping) moves the present with it: the
    gate compares with ``now``, never with the stamps it saw before."""

    def __init__(self, max_age, max_lead):
        if not (max_age > 0 and max_lead > 0):
            raise ValueError('max_age and max_lead must be > 0')
        self.max_age, self.max_lead = float(max_age), float(max_lead)
        self.last = {}                   # stream -> the last stamp let through (s)

    def admit(self, t, now, stream):
        """None when a message of ``stream`` stamped ``t`` may enter at ``now``, else why
        not: ``check``, then order: a stamp at or before the stream's last one is a copy or
        out of order, unless the clock itself went back (a bag looping: every stream starts
        over)."""
        why = self.check(t, now)
        last = self.last.get(stream)
        if why is None and last is not None and t <= last:
            if 0.0 < now < last - self.max_lead:
                self.last.clear()
            else:
                why = 'stamp %.3f s is not after the last (%.3f s)' % (t, last)
        if why is None:
            self.last[stream] = t
        return why

    def check(self, t, now):
        if not math.isfinite(t) or t <= 0.0:
            return 'stamp %r is not a time' % (t,)
        if now <= 0.0:
            return None
        if t < now - self.max_age:
            return 'stamp %.3f s is %.3f s old (> %.2f s)' % (t, now - t, self.max_age)
        if t > now + self.max_lead:
            return 'stamp %.3f s is %.3f s ahead of the clock (> %.2f s)' \
                % (t, t - now, self.max_lead)
        return None


class Stream(object):
    """One input: messages heard, when the last came (sim s), its rate over the last
    report period; ``timeout`` s (0: no limit) makes an old one a warning; with
    ``once_heard`` only after it has been heard (an input that some systems lack).

    A clock that went back (a bag looping, a simulator reset: ``now`` more than
    ``JUMP_BACK`` s before the last message) starts the stream's age over from there: its
    last message is of the old timeline, and it goes stale ``timeout`` s after the jump
    unless it is heard again (not fresh until the clock reaches its old stamp again)."""

    JUMP_BACK = JUMP_BACK

    def __init__(self, name, timeout=0.0, required=True, once_heard=False):
        self.name, self.timeout, self.required = name, float(timeout), required
        self.once_heard = once_heard
        self.count = 0
        self.last = None
        self._count0, self._t0 = 0, None

    def heard(self, t):
        self.count += 1
        self.last = t

    def age(self, now):
        """s since the last message (None: never heard), or since the clock went back."""
        if self.last is not None and now < self.last - self.JUMP_BACK:
            self.last = now                  # the clock went back: the age starts over
        return None if self.last is None else max(0.0, now - self.last)

    def stale(self, now):
        """True when a required stream with a timeout is older than it (or never heard)."""
        if not (self.required and self.timeout > 0):
            return False
        a = self.age(now)
        if a is None:
            return not self.once_heard
        return a > self.timeout

    def rate(self, now):
        """Messages per sim s since the previous call (None the first time)."""
        r = None
        if self._t0 is not None and now > self._t0:
            r = (self.count - self._count0) / (now - self._t0)
        self._count0, self._t0 = self.count, now
        return r


class Streams(object):
    """The inputs of one node, and the messages it rejected (kind -> count)."""

    def __init__(self):
        self.streams = {}
        self.order = []
        self.rejected = {}

    def add(self, name, timeout=0.0, required=True, once_heard=False):
        if name not in self.streams:
            self.order.append(name)
        self.streams[name] = Stream(name, timeout, required, once_heard)
        return self.streams[name]

    def heard(self, name, t):
        s = self.streams.get(name) or self.add(name)
        s.heard(t)

    def reject(self, kind):
        self.rejected[kind] = self.rejected.get(kind, 0) + 1

    def report(self, now, rejected=None):
        """(level, message, [(key, value text)]) of every stream at ``now`` (sim s), with
        the rejected messages (this object's and ``rejected``: kind -> count): a stale
        required stream is a warning that names it."""
        values, stale = [], []
        for name in self.order:
            s = self.streams[name]
            a, r = s.age(now), s.rate(now)
            values.append(('%s rate [Hz]' % name, '-' if r is None else '%.1f' % r))
            values.append(('%s age [s]' % name, 'never heard' if a is None else '%.3f' % a))
            if s.stale(now):
                stale.append(name)
        kinds = dict(self.rejected)
        for kind, n in (rejected or {}).items():
            kinds[kind] = kinds.get(kind, 0) + n
        values.append(('rejected messages', str(sum(kinds.values()))))
        for kind in sorted(kinds):
            values.append(('rejected: %s' % kind, str(kinds[kind])))
        if stale:
            return WARN, 'stale: %s' % ', '.join(stale), values
        return OK, 'inputs fresh', values


class Steady(object):
    """A value taken only once ``n`` messages in a row have brought it: for what a sensor
    cannot change from one message to the next (a camera's image size and intrinsics), so
    that one odd message among good ones changes nothing.

    ``offer(value)`` -> the value in force (None until the first has been seen ``n`` times);
    ``changed`` tells whether the last offer changed it."""

    def __init__(self, n=3):
        self.n = int(n)
        self.value = None
        self.changed = False
        self._candidate, self._count = None, 0

    def offer(self, value):
        self.changed = False
        if value == self.value:
            self._candidate, self._count = None, 0
            return self.value
        if value == self._candidate:
            self._count += 1
        else:
            self._candidate, self._count = value, 1
        if self._count >= self.n:
            self.value, self.changed = value, True
            self._candidate, self._count = None, 0
        return self.value


class Connections(object):
    """Finds the publishers a subscriber should be connected to and is not.

    rospy can lose the master's update for a publisher that registers while the
    subscriber itself is registering: the master's publisherUpdate (with the new
    publisher) and the reply to registerSubscriber (without it) reach the node's update
    queue in either order, and the queue keeps only the last one per topic. The
    subscriber then never connects, and says nothing. ``short_of`` compares, for each
    topic this node subscribes to, how many publishers the master lists with how many it
    is connected to (two checks in a row, so that a connection still being made is not
    counted); ``missing`` names what to connect to again, each (topic, publisher) once."""

    def __init__(self):
        self.short = set()       # topics short of publishers at the last check
        self.tried = set()       # (topic, publisher uri) already asked for again

    def short_of(self, published, connected):
        """The topics (set) that the master lists more publishers for than the node is
        connected to, seen at this check and the one before. ``published``: topic ->
        publishers' names (master's getSystemState); ``connected``: topic -> the number of
        connections to publishers, for every topic the node subscribes to."""
        now = {t for t, n in connected.items() if len(published.get(t, ())) > n}
        both, self.short = now & self.short, now
        return both

    def missing(self, topic, uris, connected_uris):
        """The publishers' XML-RPC ``uris`` of ``topic`` this node is not connected to
        (``connected_uris``) and has not asked for before: a list, in ``uris``' order."""
        new = [u for u in uris if u not in connected_uris and (topic, u) not in self.tried]
        self.tried.update((topic, u) for u in new)
        return new
