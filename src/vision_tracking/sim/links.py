"""What lies between a sensor and its topic on a real drone (ROS-free): the camera's and the
lidar's delivery delay (fixed plus jitter), lost frames (independent and in bursts), a
frozen camera (the last frame delivered again for a while) and lidar blackouts. All off
by default: a reading then goes out at the instant it is captured, as before.

A reading keeps its capture stamp; it is delivered (published) when the simulated clock
reaches capture + delay, in capture order (a camera pipeline is first in, first out: a
frame never overtakes the one before it). Every decision is drawn from a seeded stream per
vehicle and sensor, per reading, so the same seed gives the same run however fast the
machine is. Times: sim s; stamps in integer ns (the simulator's).
"""
import collections

import numpy as np

from vision_tracking import params as P

SCHEMA = P.Schema('links', [
    P.nonneg('camera/delay', 0.0, 'capture to delivery of an image, the fixed part (the image '
             'keeps its capture stamp)', 's'),
    P.nonneg('camera/delay_jitter', 0.0, 'capture to delivery, a random part uniform in [0, '
             'this] (images stay in order)', 's'),
    P.num('camera/drop_rate', 0.0, 'share of images lost, each on its own', '-', 0.0, 0.99),
    P.nonneg('camera/burst_rate', 0.0, 'bursts of lost images per second (a Poisson process)',
             '1/s'),
    P.integer('camera/burst_frames', 5, lo=1, unit='-', doc='images a burst loses'),
    P.nonneg('camera/freeze_rate', 0.0, 'freezes per second: the last image delivered again '
             '(new stamps, the same pixels), as a stuck camera driver does', '1/s'),
    P.pos('camera/freeze_duration', 1.0, 'how long a freeze lasts', 's'),
    P.nonneg('lidar/delay', 0.0, 'capture to delivery of a scan, the fixed part', 's'),
    P.nonneg('lidar/delay_jitter', 0.0, 'capture to delivery of a scan, uniform in [0, this]',
             's'),
    P.nonneg('lidar/blackout_rate', 0.0, 'lidar blackouts per second: no scan for a while',
             '1/s'),
    P.pos('lidar/blackout_duration', 0.5, 'how long a blackout lasts', 's'),
    P.flag('lockstep', False, 'with no link on too, every camera and lidar reading is '
           'answered before the clock goes on (Answers: each behind a link that changes '
           'nothing), so the same seed gives the same run on a loaded machine as on an idle '
           'one. Off (and no link on), the clock waits only while a ~lag_topics stream is '
           'more than ~max_lag behind, and the pipeline\'s lag in sim time grows with the '
           "machine's load (the live demo, seeds 0-2, beside two CPU-bound processes: "
           'tracking_rmse_m +5-12 %). On, the pipeline and the physics take turns: the live '
           'demo takes some 20 % more wall time, the paper demo 45 %'),
    P.nonneg('command/delay', 0.0, "a cmd_vel's arrival to the vehicle acting on it: the "
             "pipeline's compute time and the flight controller's link, in sim time", 's'),
])

#: the sensors a link can sit on
SENSORS = ('camera', 'lidar')

Delivery = collections.namedtuple('Delivery', 'stamp_ns at_ns data kind')
"""One reading on its way: capture stamp and delivery time (ns), its data, and what
happened to it: 'ok' or 'frozen' (the data of an earlier reading)."""


class Link(object):
    """The link of one sensor of one vehicle: ``offer(stamp_ns, data)`` for every reading
    captured, ``due(now_ns)`` for those to publish now (a list of Delivery, in order).

    ``period`` (s) the sensor's; ``rng`` a numpy Generator; the rest as in SCHEMA (s, 1/s,
    a share). ``counts``: readings offered, delivered, dropped, frozen.
    """

    def __init__(self, period, rng, delay, delay_jitter, drop_rate, burst_rate, burst_frames,
                 freeze_rate, freeze_duration, blackout_rate, blackout_duration):
        self.period = float(period)
        self.rng = rng
        self.delay, self.jitter = float(delay), float(delay_jitter)
        self.drop_rate = float(drop_rate)
        # a Poisson process sampled once a reading: the chance that one starts in a period
        self.p_burst = 1.0 - np.exp(-float(burst_rate) * self.period)
        self.burst_frames = int(burst_frames)
        self.p_freeze = 1.0 - np.exp(-float(freeze_rate) * self.period)
        self.freeze_ns = int(round(float(freeze_duration) * 1e9))
        self.p_blackout = 1.0 - np.exp(-float(blackout_rate) * self.period)
        self.blackout_ns = int(round(float(blackout_duration) * 1e9))
        self.reset()

    def reset(self):
        self.queue = collections.deque()
        self.burst_left = 0
        self.frozen_until = None        # ns: a freeze lasts until then
        self.frozen_data = None
        self.blackout_until = None
        self.last_data = None
        self.last_at = -1
        self.delivered_stamp = None     # ns: capture stamp of the latest reading delivered
        self.recent = collections.deque(maxlen=64)    # the capture stamps delivered last
        self.counts = {'offered': 0, 'delivered': 0, 'dropped': 0, 'frozen': 0}

    @property
    def active(self):
        """Whether the link changes anything (else the bridge publishes directly)."""
        return bool(self.delay or self.jitter or self.drop_rate or self.p_burst or
                    self.p_freeze or self.p_blackout)

    @property
    def max_delay(self):
        """The longest capture-to-delivery delay (s) but for the order's wait."""
        return self.delay + self.jitter

    def offer(self, stamp_ns, data):
        """A reading captured at ``stamp_ns``; what happens to it is drawn now (four
        uniform draws a reading, whichever models are on, so that turning one on does not
        move the others' draws)."""
        self.counts['offered'] += 1
        u_drop, u_burst, u_event, u_jitter = self.rng.random(4)
        if self.blackout_until is not None and stamp_ns < self.blackout_until:
            return self._drop()
        self.blackout_until = None
        if self.p_blackout and u_event < self.p_blackout:
            self.blackout_until = stamp_ns + self.blackout_ns
            return self._drop()
        if self.burst_left > 0:
            self.burst_left -= 1
            return self._drop()
        if self.p_burst and u_burst < self.p_burst:
            self.burst_left = self.burst_frames - 1
            return self._drop()
        if self.drop_rate and u_drop < self.drop_rate:
            return self._drop()
        kind = 'ok'
        if self.frozen_until is not None and stamp_ns < self.frozen_until:
            data, kind = self.frozen_data, 'frozen'
        else:
            self.frozen_until = None
            if self.p_freeze and u_event < self.p_freeze and self.last_data is not None:
                self.frozen_until = stamp_ns + self.freeze_ns
                self.frozen_data = self.last_data
                data, kind = self.frozen_data, 'frozen'
        if kind == 'frozen':
            self.counts['frozen'] += 1
        else:
            self.last_data = data
        at = stamp_ns + int(round((self.delay + self.jitter * u_jitter) * 1e9))
        at = max(at, self.last_at)                    # first in, first out
        self.last_at = at
        self.queue.append(Delivery(stamp_ns, at, data, kind))

    def _drop(self):
        self.counts['dropped'] += 1

    def due(self, now_ns):
        """The readings to deliver at ``now_ns`` (oldest first)."""
        out = []
        while self.queue and self.queue[0].at_ns <= now_ns:
            d = self.queue.popleft()
            self.delivered_stamp = d.stamp_ns
            self.recent.append(d.stamp_ns)
            self.counts['delivered'] += 1
            out.append(d)
        return out


class Commands(object):
    """Commands that take ``delay`` s (sim time) from their arrival to the vehicle:
    ``put(t, role, cmd)`` at arrival, ``due(t)`` the (role, cmd) to apply now, in order."""

    def __init__(self, delay):
        self.delay = float(delay)
        self.queue = collections.deque()

    def put(self, t, role, cmd):
        self.queue.append((t + self.delay, role, cmd))

    def due(self, t):
        out = []
        while self.queue and self.queue[0][0] <= t + 1e-12:
            out.append(self.queue.popleft()[1:])
        return out


def links(params, roles_sensors, rates, seed):
    """{(role, sensor): Link} for each (role, sensor) of ``roles_sensors`` (an iterable,
    in a fixed order) whose link is active, from resolved ``params`` (SCHEMA's keys),
    ``rates`` {sensor: Hz} and the run's ``seed``: each its own stream, [seed, 2000 + i, j]
    (i the place of the pair, j the sensor's in SENSORS). When any is active, the others
    too, as links that change nothing (each reading delivered at its capture): then every
    camera and lidar reading is answered before the clock goes on (:class:`Answers`), the
    undelayed ones as the delayed; so too with none active when ``params['lockstep']``;
    else {} (each reading published at once)."""
    out, every = {}, {}
    for i, (role, sensor) in enumerate(roles_sensors):
        if sensor not in SENSORS:
            continue
        rng = np.random.default_rng([int(seed), 2000 + i, SENSORS.index(sensor)])
        k = sensor + '/'
        if sensor == 'camera':     # a camera has no blackout (a freeze, or lost frames)
            link = Link(1.0 / rates[sensor], rng, params[k + 'delay'], params[k + 'delay_jitter'],
                        params[k + 'drop_rate'], params[k + 'burst_rate'],
                        params[k + 'burst_frames'], params[k + 'freeze_rate'],
                        params[k + 'freeze_duration'], 0.0, 1.0)
        else:                      # a lidar's losses are blackouts
            link = Link(1.0 / rates[sensor], rng, params[k + 'delay'], params[k + 'delay_jitter'],
                        0.0, 0.0, 1, 0.0, 1.0, params[k + 'blackout_rate'],
                        params[k + 'blackout_duration'])
        every[role, sensor] = link
        if link.active:
            out[role, sensor] = link
    return every if out or params['lockstep'] else {}


class Answers(object):
    """Which link each of the clock's lag topics (pacing.LagGate) answers, learnt from its
    first message: a pipeline's output carries the stamp of the reading it was made from
    (a detection the image's, a pose the scan's), so one whose first stamp is the capture
    stamp of a reading a link delivered follows that link, and lags behind what that link
    delivered, not behind the clock (a delayed or lost image holds nothing); any other
    follows the clock. ``links``: {(role, sensor): Link}.

    And what each delivery is still owed (:meth:`owed`): after a link delivers a reading,
    the clock waits for every topic that follows the link to answer it, with a message
    stamped with the reading's capture (within ``SLACK_NS``; a follower's tick, stamped with
    its own time, answers nothing). A detection (a topic heard with a ``found`` flag)
    answers every image; another topic that follows a link some detection follows (the
    follower's reference) answers only the images whose detection found the target; on a
    link with no detection (the lidar's) every topic answers every reading. A delivery is
    owed nothing ``timeout`` s (wall) after it was made (a node that dropped the reading, a
    follower in a state that makes no command on an estimate: taking off, searching), and a
    topic that let one go is not waited for again until it answers a reading again (one
    timeout a stretch, not one an image); nor by a topic silent for ``silence`` s (its node
    died); once the follower answered an image, the vehicle's cmd_vel (published before that
    answer, on another connection) must have come too (:meth:`command`). A topic of
    ``topics`` (every lag topic) not heard yet is owed by the first image whose detection
    found the target (which link it follows is learnt from its first message: the
    follower's first reference would otherwise come whenever it came). With it the
    pipeline's compute time is free in sim time with the links on as without them: a delayed
    estimate reaches the follower at its delivery's clock, whatever the load.
    """

    def __init__(self, links, timeout, silence, topics):
        self.links = links
        self.topics = list(topics)      # every lag topic, heard or not
        self.timeout = float(timeout)
        self.silence = float(silence)
        self.of = {}                    # topic -> Link, or None: the clock
        self.stamps = {}                # topic -> the capture stamps (ns) it answered last
        self.found = {}                 # detection topic -> {stamp_ns: found}
        self.last_wall = {}             # topic -> when it was last heard (wall s)
        self.owing = {}                 # Link -> (capture stamp ns, wall s) of its delivery
        self.missed = collections.Counter()   # topic -> deliveries it never answered
        self.quiet = set()              # topics that let their last one go: not waited for
        self.role_of = {lk: role for (role, _), lk in links.items()}
        self.commanded = {}             # Link -> whether its vehicle's cmd_vel came since

    #: ns a stamp may be off its reading's capture and still be its answer (a node that
    #: stamps through a float of seconds rounds to within a ns or two)
    SLACK_NS = 1000

    @classmethod
    def _match(cls, stamp_ns, stamps):
        """The stamp of ``stamps`` that ``stamp_ns`` is, or None."""
        return next((s for s in stamps if abs(s - stamp_ns) <= cls.SLACK_NS), None)

    def heard(self, topic, stamp_ns, wall_s=0.0, found=None):
        """A lag topic's message stamped ``stamp_ns`` came at ``wall_s``; ``found``: a
        detection's flag (None: not a detection)."""
        if topic not in self.of:
            self.of[topic] = next((lk for lk in self.links.values()
                                   if self._match(stamp_ns, lk.recent) is not None), None)
        link = self.of[topic]
        capture = None if link is None else self._match(stamp_ns, link.recent)
        stamp_ns = stamp_ns if capture is None else capture
        self.stamps.setdefault(topic, collections.deque(maxlen=64)).append(stamp_ns)
        if topic in self.quiet and capture is not None:
            self.quiet.discard(topic)   # it answers again
        if found is not None:
            got = self.found.setdefault(topic, collections.OrderedDict())
            got[stamp_ns] = bool(found)
            while len(got) > 64:
                got.popitem(last=False)
        self.last_wall[topic] = wall_s

    def delivered(self, link, stamp_ns, wall_s):
        """``link`` delivered the reading captured at ``stamp_ns`` at ``wall_s``."""
        self.owing[link] = (stamp_ns, wall_s)
        self.commanded[link] = False

    def command(self, role):
        """A cmd_vel for vehicle ``role`` came (it is published before the reference that
        answers an estimate: the answer holds until the command is in too)."""
        for link, r in self.role_of.items():
            if r == role:
                self.commanded[link] = True

    def owed(self, wall_s):
        """The topics (sorted) that still owe an answer to their link's latest delivery."""
        out = []
        for link, (stamp, w) in list(self.owing.items()):
            # heard() adds topics in the subscribers' threads: a copy (under the GIL)
            topics = [t for t, lk in list(self.of.items()) if lk is link and t not in self.quiet and
                      wall_s - self.last_wall.get(t, -1e9) < self.silence]
            detections = [t for t in topics if t in self.found]
            found = any(self.found[t].get(stamp) for t in detections)
            here = [t for t in topics if stamp not in self.stamps.get(t, ()) and
                    (t in detections or not detections or found)]
            if found:
                # a topic never heard may answer this link's found targets (the follower's
                # reference, first made on the run's first estimate it follows)
                here += [t for t in self.topics if t not in self.of and t not in self.quiet]
            if found and not self.commanded.get(link) and any(
                    t not in detections and t not in here for t in topics):
                here.append('%s/cmd_vel' % self.role_of[link])     # its command still to come
            if here and wall_s - w > self.timeout:
                self.missed.update(here)
                self.quiet.update(t for t in here if t in self.of or t in self.topics)
                here = []
            if not here:
                del self.owing[link]
            out += here
        return sorted(out)

    def refs(self):
        """{topic: the sim time (s) it lags behind}: for the topics that follow a link,
        the capture stamp of its latest delivery (0 before the first)."""
        return {t: 0.0 if lk.delivered_stamp is None else lk.delivered_stamp * 1e-9
                for t, lk in list(self.of.items()) if lk is not None}
