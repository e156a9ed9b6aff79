"""Helpers shared by the nodes: reading and checking ~params, starting, callbacks, logs."""
import re
import sys
import time

import rosgraph
import rospy
import tf2_ros

from vision_tracking import conversions as conv
from vision_tracking import environment
from vision_tracking import health
from vision_tracking import params as P
from vision_tracking.config import ConfigError
from vision_tracking.nodes import startup

#: ~param of the check that a node hears every publisher of its inputs (Reconnect)
RECONNECT = [
    P.num('reconnect_period', 5.0, 'period (wall time) of the check that this node is '
          'connected to every publisher the master lists for its inputs (rospy can lose '
          'an update at start-up); 0: no check', 's', lo=0.0),
]
#: ~params of every node's health report (composed into each node's SCHEMA)
HEALTH = [
    P.pos('diagnostic_period', 1.0, 'period of the /diagnostics report (diagnostic_updater)',
          's'),
] + RECONNECT
#: ~params of the nodes that judge their inputs' stamps
STAMPS = [
    P.pos('max_stamp_age', 1.0, 'an input stamped longer ago than this is dropped', 's'),
    P.pos('max_stamp_lead', 0.5, 'an input stamped further ahead of the clock is dropped',
          's'),
]

#: the defaults of HEALTH and STAMPS, for the nodes whose schema leaves them out
_DEFAULTS = {p.name: p.default for p in HEALTH + STAMPS}


def node_params(schema, name=None):
    """The node's ~params checked against ``schema`` (a params.Schema): a Params.

    An unknown key or a bad value stops the node with a message naming the ~param."""
    name = name or schema.name
    try:
        return schema.resolve(private_params())
    except ConfigError as e:
        fail(name, e)


def private_params():
    """The node's ~params as a dict, but its start-up handshake's ~ready (startup.say_ready:
    the node's own, not a user's)."""
    params = rospy.get_param('~', {})
    params.pop('ready', None)
    return params


def fail(name, error, kind='bad parameter'):
    """Log a bad parameter (or another ``kind`` of error at start) and stop the node (exit
    status 2)."""
    rospy.logfatal('%s: %s: %s' % (name, kind, error))
    sys.exit(2)


def init(name, **kwargs):
    """rospy.init_node, ~ready set to say the node will say when it is ready
    (startup.say_starting), then the environment's check (one copy of each library on the
    path, vision_tracking.environment): a mixed environment stops the node (exit status
    2) with a message naming the copies."""
    rospy.init_node(name, **kwargs)
    startup.say_starting()
    try:
        environment.check()
    except environment.EnvironmentProblem as e:
        fail(name, e, 'environment')


def start(name, factory):
    """init, build the node object with ``factory()``, stop on ConfigError, say it is
    ready (startup.say_ready: the simulator's clock waits for it), spin.

    A node whose ``failed`` attribute is set (a reason, logged where it happened, e.g. the
    evaluator's figures) exits with status 1 once it has shut down: never a clean finish."""
    init(name)
    try:
        node = factory()
    except ConfigError as e:
        fail(name, e)
    except environment.EnvironmentProblem as e:
        fail(name, e, 'environment')
    startup.say_ready()
    rospy.spin()
    if getattr(node, 'failed', None):
        rospy.logfatal('%s: exits with status 1: %s' % (name, node.failed))
        sys.exit(1)
    return node


def quiet_at_shutdown(callback):
    """``callback`` for a Subscriber or a Timer, made silent about publishing to topics
    that shutdown has already closed (rospy would print a traceback for a normal end)."""
    def wrapped(arg):
        try:
            callback(arg)
        except (rospy.ROSException, ValueError):
            # is_shutdown() turns true only after the shutdown hooks closed the topics
            if not (rospy.is_shutdown() or rospy.core.is_shutdown_requested()):
                raise
    return wrapped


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
        period = params.get('diagnostic_period', _DEFAULTS['diagnostic_period'])
        self.timer = rospy.Timer(rospy.Duration(period),
                                 quiet_at_shutdown(lambda e: self.updater.force_update()))
        period = params.get('reconnect_period', _DEFAULTS['reconnect_period'])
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


class Reconnect(object):
    """Connects this node again to a publisher of its inputs that rospy lost the master's
    update for (health.Connections says why), every ``period`` s of wall time (the clock
    may be held waiting for this very node), in a thread of its own; ``warn`` names what
    it connected. It asks through the node's own XML-RPC publisherUpdate, as the master
    would have, once a publisher within 4 periods (it may still be connecting);
    ``reconnected``: how many publishers it asked for."""

    def __init__(self, period, warn):
        import threading
        self.period, self.warn = period, warn
        self.connections = health.Connections()
        self.reconnected = 0
        self.asked = {}                  # (topic, publisher) -> when it was asked for (wall s)
        threading.Thread(target=self._run, name='reconnect', daemon=True).start()

    def _run(self):
        from xmlrpc.client import ServerProxy
        master, node = rosgraph.Master(rospy.get_name()), ServerProxy(rospy.get_node_uri())
        while not rospy.core.is_shutdown_requested():
            rospy.rostime.wallsleep(self.period)
            try:
                self.step(master, node)
            except (OSError, rosgraph.MasterException):
                pass                     # the master is away: rospy says so itself

    def step(self, master, node):
        """One check: ask ``node`` (its XML-RPC API) to connect to the publishers of its
        inputs that ``master`` (a rosgraph.Master) lists and it is not connected to."""
        topics = rospy.impl.registration.get_topic_manager()
        impls = {name: topics.get_subscriber_impl(name) for name, _ in topics.get_subscriptions()}
        impls = {name: impl for name, impl in impls.items() if impl is not None}
        published = dict(master.getSystemState()[0])
        for topic in self.connections.short_of(
                published, {t: len(i.connections) for t, i in impls.items()}):
            uris = []
            for name in published[topic]:
                try:
                    uris.append(master.lookupNode(name))
                except rosgraph.MasterError:
                    pass                 # gone meanwhile
            new = self.connections.missing(
                topic, uris, {c.endpoint_id for c in impls[topic].connections})
            # one asked for within the last few periods may still be connecting (a loaded
            # machine): not asked again until then
            now = time.time()
            new = [u for u in new if now - self.asked.get((topic, u), -1e9) > 4 * self.period]
            self.asked.update(((topic, u), now) for u in new)
            if new:
                self.reconnected += len(new)
                self.warn('%s: not connected to %d of its publishers the master lists (%s): '
                          'connecting again' % (topic, len(new), ', '.join(new)))
                node.publisherUpdate('/master', topic, uris)


def base_frame(given):
    """The tracker's base frame: ``given`` (a ~base_frame param), or '' for this node's
    namespace's ``<ns>/base_link`` (``base_link`` in the root namespace)."""
    ns = rospy.get_namespace().strip('/')
    return given or ('%s/base_link' % ns if ns else 'base_link')


def wait_for_all(flags, timeout):
    """Wait (wall time: the clock may have stopped) until every value of ``flags`` (a dict
    that callbacks set true) is true, at most ``timeout`` s: the keys still false."""
    t_end = time.time() + timeout
    while not all(flags.values()) and time.time() < t_end and not rospy.is_shutdown():
        rospy.rostime.wallsleep(0.1)
    return [k for k, done in flags.items() if not done]


def lookup(buffer, parent, child, stamp):
    """``parent`` -> ``child`` at ``stamp`` (rospy.Time(0): the latest) from the tf
    ``buffer``, a geometry.Transform; tf2_ros.TransformException or ValueError (not
    finite, not a unit quaternion) when there is none."""
    from vision_tracking.geometry import Transform
    return Transform.from_quat(*conv.transform_arrays(
        buffer.lookup_transform(parent, child, stamp)))


def map_to_odom(buffer, odom_frame, base_frame, T_map_base, stamp):
    """REP-105's map -> ``odom_frame`` (a geometry.Transform): the pose ``T_map_base`` times
    the inverse of the odometry's ``odom_frame`` -> ``base_frame`` from tf ``buffer`` at
    ``stamp`` (or its latest, when the odometry has not reached it). Raises
    tf2_ros.TransformException or ValueError when there is none."""
    at = stamp if buffer.can_transform(odom_frame, base_frame, stamp) else rospy.Time(0)
    return T_map_base * lookup(buffer, odom_frame, base_frame, at).inverse()


class StaticTfListener(object):
    """Fills a tf2_ros.Buffer from /tf_static only: for a node that needs only the sensor
    mounts (its /tf subscription would deserialize every moving frame of every vehicle,
    at 100 Hz each, for nothing)."""

    def __init__(self, buffer):
        from tf2_msgs.msg import TFMessage
        self.buffer = buffer
        self.sub = rospy.Subscriber('/tf_static', TFMessage, self.on_tf, queue_size=100)

    def on_tf(self, m):
        for t in m.transforms:
            try:
                self.buffer.set_transform_static(t, 'static_tf_listener')
            except Exception as e:  # a malformed transform: tf2 refuses it, the rest stays
                rospy.logwarn_throttle(5.0, 'a /tf_static transform refused: %s' % e)


def sync_publisher(topic, data_class, latch=False):
    """A rospy Publisher that writes in the publishing thread (queue_size None): no hand-over
    to a writer thread per subscriber (rospy's queued publishing sleeps(0) for each message
    and subscriber, most of a small message's cost). For small messages at a high rate; a
    subscriber process that freezes stalls the publisher once its socket buffer is full."""
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter('ignore')         # rospy warns that no queue_size was asked
        return rospy.Publisher(topic, data_class, queue_size=None, latch=latch)


class TfPoses(object):
    """The tracker's pose ``map_frame -> base_frame`` from tf, whoever publishes it: this
    package's scan_matcher or pose_fusion, mocap, VIO, another SLAM (directly or through
    an odom frame). Fills its own tf2_ros.Buffer from /tf and /tf_static (``buffer``).

    ``on_pose(t, pos, quat)`` (s, m, (x, y, z, w)) is called for each new pose: whenever a
    transform whose child is ``base_frame`` arrives, at its stamp (or, through a chain whose
    other links have not reached that stamp yet, at the latest time all of them have).
    ``health`` (a :class:`Health`) gets the pose as an input named 'tf <map> -> <base>'
    (its age judged against ``timeout`` s). ``latest(frame)`` is the latest map -> frame."""

    def __init__(self, map_frame, base_frame, on_pose=None, health=None, timeout=0.5,
                 required=True, cache_time=10.0):
        from tf2_msgs.msg import TFMessage
        self.map_frame, self.base_frame = map_frame.strip('/'), base_frame.strip('/')
        self.on_pose, self.health = on_pose, health
        self.name = 'tf %s -> %s' % (self.map_frame, self.base_frame)
        if health is not None:
            health.streams.add(self.name, timeout, required, False)
        self.buffer = tf2_ros.Buffer(cache_time=rospy.Duration(cache_time))
        self.last_t = None               # stamp of the last pose handed on (s)
        self.count = 0
        self.subs = [rospy.Subscriber('/tf', TFMessage, quiet_at_shutdown(self.on_tf),
                                      queue_size=100),
                     rospy.Subscriber('/tf_static', TFMessage,
                                      quiet_at_shutdown(lambda m: self.on_tf(m, True)),
                                      queue_size=100)]

    def on_tf(self, m, static=False):
        stamp = None
        for t in m.transforms:
            if not static and self.last_t is not None and \
                    t.header.stamp.to_sec() < self.last_t - 1.0:
                self.buffer.clear()      # time went back (a bag looped): start over
                self.last_t = None
            try:
                conv.transform_arrays(t)         # finite, a unit quaternion (tf2 only logs)
                if static:
                    self.buffer.set_transform_static(t, 'tf_poses')
                else:
                    self.buffer.set_transform(t, 'tf_poses')
            except Exception as e:  # a malformed transform: refused, the rest stays
                if self.health is not None:
                    self.health.warn('a tf transform %s -> %s refused: %s'
                                     % (t.header.frame_id, t.child_frame_id, e))
                else:
                    rospy.logwarn_throttle(5.0, 'a tf transform refused: %s' % e)
                continue
            if t.child_frame_id.strip('/') == self.base_frame:
                stamp = t.header.stamp
        if stamp is None:
            return
        if self.on_pose is not None:
            self._hand_on(stamp)
        elif self.health is not None:
            self.health.streams.heard(self.name, rospy.get_time())

    def _hand_on(self, stamp):
        try:
            at = stamp if self.buffer.can_transform(self.map_frame, self.base_frame, stamp) \
                else rospy.Time(0)
            tr = self.buffer.lookup_transform(self.map_frame, self.base_frame, at)
        except tf2_ros.TransformException:
            return
        t = tr.header.stamp.to_sec()
        if self.last_t is not None and t <= self.last_t and t > self.last_t - 0.5:
            return                       # not newer (time going back far: a bag looped)
        try:
            pos, quat = conv.transform_arrays(tr)
        except ValueError:
            return
        self.last_t = t
        self.count += 1
        if self.health is not None:
            self.health.streams.heard(self.name, rospy.get_time())
        self.on_pose(t, pos, quat)

    def latest(self, frame=None):
        """(stamp s, pos, quat) of the latest ``map_frame -> frame`` (``base_frame`` by
        default), or None (tf has no such chain)."""
        try:
            tr = self.buffer.lookup_transform(self.map_frame, (frame or self.base_frame).strip('/'),
                                              rospy.Time(0))
            pos, quat = conv.transform_arrays(tr)
        except (tf2_ros.TransformException, ValueError):
            return None
        return (tr.header.stamp.to_sec(), pos, quat)
