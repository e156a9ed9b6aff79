"""What a node says about itself: throttled warnings, and its health on /diagnostics."""
import re
import time

import rospy

from vision_tracking import conversions as conv
from vision_tracking import health
from vision_tracking.ros.lifecycle import quiet_at_shutdown
from vision_tracking.ros.params import DEFAULTS
from vision_tracking.ros.reconnect import Reconnect


class Warnings(object):
    """Throttled warnings of one node: ``warn(text)`` logs a text at most once per
    ``period`` s (wall time) for each kind of text (the text with its numbers left out),
    and counts them all (``counts``: kind -> number)."""

    def __init__(self, name, period=5.0):
        self.name, self.period = name, period
        self.last = {}
        self.counts = {}

    def __call__(self, text):
        kind = re.sub(r'-?[0-9][0-9.e+-]*', '#', text)
        self.counts[kind] = self.counts.get(kind, 0) + 1
        now = time.monotonic()
        if now - self.last.get(kind, -1e9) >= self.period:
            self.last[kind] = now
            n = self.counts[kind]
            rospy.logwarn('%s: %s%s' % (self.name, text, ' (%d so far)' % n if n > 1 else ''))


#: the subscription queue of an IMU (sensor_msgs/Imu): 2 s at 200 Hz. A node whose
#: callbacks stall (a busy machine: the simulated clock goes on after ~max_hold) takes the
#: samples it missed when it runs again, not a gap: with 20 (0.2 s at hector's 100 Hz) a
#: stall of 0.6 s lost them, and the scans that came with them were not matched ("no IMU
#: attitude within 0.10 s of the scan") and the scan matcher relocalized
IMU_QUEUE = 400


class Health(object):
    """One node's health on /diagnostics (diagnostic_updater, every ~diagnostic_period):
    status '<node>: inputs' (e.g. 'tracker/scan_matcher: inputs') has the rate and age
    (sim s) of each input subscribed through
    ``subscribe`` (a stale required one is WARN, named) and the messages dropped, by kind
    (the node's Warnings); status '<node>: state' is ``state()`` -> (level, message,
    [(key, value)]) when given. ``fresh(t, what)`` is the stamp gate (~max_stamp_age,
    ~max_stamp_lead): False (and a throttled warning) for a stamp that cannot be now."""

    def __init__(self, name, params, warn, state=None):
        import diagnostic_updater
        self.name, self.warn, self.state = name, warn, state
        self.streams = health.Streams()
        self.gate = health.StampGate(params['max_stamp_age'], params['max_stamp_lead']) \
            if 'max_stamp_age' in params else None
        self.updater = diagnostic_updater.Updater()
        self.updater.setHardwareID(rospy.get_name())
        # diagnostic_updater names each task '<node's full name>: <task>'
        self.updater.add('inputs', self._inputs)
        if state is not None:
            self.updater.add('state', self._state)
        period = params.get('diagnostic_period', DEFAULTS['diagnostic_period'])
        self.timer = rospy.Timer(rospy.Duration(period),
                                 quiet_at_shutdown(lambda e: self.updater.force_update()))
        period = params.get('reconnect_period', DEFAULTS['reconnect_period'])
        self.reconnect = Reconnect(period, warn) if period > 0 else None

    def subscribe(self, topic, cls, callback, queue_size, timeout=0.0, required=True,
                  once_heard=False, **kw):
        """rospy.Subscriber whose messages are counted as the input ``topic`` (its age
        judged against ``timeout`` s of sim time when > 0; with ``once_heard`` only after
        the first message); quiet at shutdown."""
        self.streams.add(topic, timeout, required, once_heard)

        def heard(msg):
            self.streams.heard(topic, rospy.get_time())
            callback(msg)
        return rospy.Subscriber(topic, cls, quiet_at_shutdown(heard), queue_size=queue_size,
                                **kw)

    def fresh(self, t, what):
        """True when the stamp ``t`` (s) can be now and is after the last one of ``what``;
        else a warning naming ``what``. A stamp at or before the last is a copy or
        out of order, unless the clock itself went back (a bag looping): then it starts
        over."""
        if self.gate is None:
            return True
        why = self.gate.admit(t, rospy.get_time(), what)
        if why is None:
            return True
        self.warn('%s dropped: %s' % (what, why))
        return False

    def point(self, m, what):
        """(t s, xyz (3,)) of a geometry_msgs/PointStamped that is finite and ``fresh``;
        else None and a warning naming ``what``."""
        try:
            t, xyz = conv.point_arrays(m)
        except ValueError as e:
            self.warn('%s dropped: %s' % (what, e))
            return None
        return (t, xyz) if self.fresh(t, what) else None

    def stale(self, topic):
        return self.streams.streams[topic].stale(rospy.get_time())

    def _inputs(self, stat):
        level, message, values = self.streams.report(rospy.get_time(), self.warn.counts)
        stat.summary(level, message)
        for k, v in values:
            stat.add(k, v)
        return stat

    def _state(self, stat):
        level, message, values = self.state()
        stat.summary(level, message)
        for k, v in values:
            stat.add(k, str(v))
        return stat
