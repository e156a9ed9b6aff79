"""replay_player: a bag played with its clock, paced by the pipeline (replay.launch).

rosbag play publishes at the bag's rate whatever the nodes do: on a slow machine the scan
matcher fell behind a replay its live run had kept up with (slam_ate_m 0.15 m against the
live 1.5 mm). This player publishes the bag's messages as they are (raw, not
deserialized) and /clock at the bag's stamps, and, as the simulator does, holds while a
~answers pair's output (the pipeline's stamped answer to an input, e.g. slam_out_pose to
scan) has not answered the latest input played yet, so that a replay's metrics are the
live run's on any machine, only later.

Out: the bag's ~topics (/tf_static latched), /clock (at most ~clock_rate). It waits until
     every topic it plays has a subscriber (at most ~wait_timeout s), and exits at the
     bag's end. The reference is doc/rviz_and_bags.md.
"""
import time

import genpy
import rospy
from rosgraph_msgs.msg import Clock

from vision_tracking import conversions as conv
from vision_tracking import params as P
from vision_tracking.config import ConfigError
from vision_tracking.ros import startup
from vision_tracking.ros.diagnostics import Warnings
from vision_tracking.ros.lifecycle import init
from vision_tracking.ros.params import RECONNECT, private_params
from vision_tracking.ros.reconnect import Reconnect
from vision_tracking.sim import pacing

SCHEMA = P.Schema('replay_player', [
    P.text('bag', '', 'the bag file'),
    P.items('topics', [], 'the topics played (all of the bag\'s: [])'),
    P.nonneg('start_delay', 0.0, 'wall time between the subscribers found and the first '
             'message', 's'),
    P.items('answers', [], "'output:input' pairs: play on only once the stamped output "
            "(e.g. /tracker/slam_out_pose) has answered the latest input played (e.g. "
            "/tracker/scan: the same stamp)"),
    P.nonneg('reorder_window', 1.0, "messages played in the order of their header stamps, "
             "each held back until the bag is this far past it (a bag is in the order its "
             "recorder received them, which a loaded machine delays unevenly; 0: the bag's "
             'order)', 's'),
] + pacing.SCHEMA.prefixed('', exclude=(
    'duration', 'wait_for', 'wait_for_launch', 'wait_for_nodes', 'lag_topics', 'max_lag',
    'answer_timeout', 'tick_topics'))
    + RECONNECT)


def raw_class(datatype, md5sum, definition):
    """A rospy message class that publishes a serialized message as it is (AnyMsg's
    serialize writes its _buff) under the bag connection's type."""
    return type('Raw', (rospy.AnyMsg,), {'_type': datatype, '_md5sum': md5sum,
                                         '_full_text': definition})


def has_header(definition):
    """Whether a message of the full text ``definition`` (a bag connection's) begins with
    a std_msgs/Header: its first field, comments and blank lines aside."""
    for line in definition.splitlines():
        line = line.split('#', 1)[0].strip()
        if line:
            return line.split()[0] in ('Header', 'std_msgs/Header')
    return False


class ReplayPlayer(object):

    def __init__(self, params):
        import rosbag
        self.p = p = SCHEMA.resolve(params)
        if not p.bag:
            raise ConfigError('~bag: no bag given')
        try:
            self.bag = rosbag.Bag(p.bag)
        except (OSError, rosbag.ROSBagException) as e:
            raise ConfigError('~bag: %s' % e)
        conns = {c.topic: c for c in self.bag._get_connections()}
        self.topics = [t for t in (p.topics or sorted(conns)) if t in conns]
        self.stamped = {t for t in self.topics if has_header(conns[t].msg_def)}
        missing = sorted(set(p.topics) - set(conns))
        if missing:
            rospy.logwarn('replay_player: not in the bag: %s' % ', '.join(missing))
        self.pubs = {t: rospy.Publisher(t, raw_class(conns[t].datatype, conns[t].md5sum,
                                                     conns[t].msg_def),
                                        queue_size=1000, latch=(t == '/tf_static'))
                     for t in self.topics}
        self.clock = rospy.Publisher('/clock', Clock, queue_size=20)
        try:
            pairs = [str(a).rsplit(':', 1) for a in p.answers]
            self.gate = pacing.InputGate([(o, i) for o, i in pairs], p.lag_silence)
        except ValueError:
            raise ConfigError("~answers: want 'output:input' pairs, got %r" % (p.answers,))
        self.held = 0.0
        self.static = {}                 # child frame -> its /tf_static transform
        self.subs = [rospy.Subscriber(o, rospy.AnyMsg, lambda m, t=o: self.on_lag(m, t),
                                      queue_size=5) for o in self.gate.pairs]
        if p.reconnect_period > 0:
            self.reconnect = Reconnect(p.reconnect_period, Warnings('replay_player'))

    def messages(self):
        """(topic, raw, stamp): the bag's messages, stamp the header's of those with one
        within 2 ~reorder_window of their time in the bag (else that time: no header, an
        unset stamp or another clock's), in the order of the stamps within ~reorder_window."""
        far = 2.0 * self.p.reorder_window

        def keyed():
            for topic, raw, stamp in self.bag.read_messages(topics=self.topics, raw=True):
                st = conv.raw_header_secs_nsecs(raw[1]) if topic in self.stamped else None
                if st is not None and abs(genpy.Time(*st).to_sec() - stamp.to_sec()) <= far:
                    stamp = genpy.Time(*st)
                yield stamp.to_sec(), (topic, raw, stamp)
        return pacing.in_stamp_order(keyed(), self.p.reorder_window)

    def on_lag(self, msg, topic):
        stamp = conv.raw_header_stamp(msg._buff)
        if stamp is not None:
            self.gate.heard(topic, stamp, time.perf_counter())

    def static_tf(self, data):
        """/tf_static as one message of every static transform played so far (latched: a
        late subscriber, rviz, gets them all, as from tf2's static broadcasters; a bag
        holds one message per broadcaster), serialized."""
        import io
        from tf2_msgs.msg import TFMessage
        m = TFMessage()
        m.deserialize(data)
        for t in m.transforms:
            self.static[t.child_frame_id] = t
        buff = io.BytesIO()
        TFMessage(list(self.static.values())).serialize(buff)
        return buff.getvalue()

    def wait_for_subscribers(self):
        t_end = time.time() + self.p.wait_timeout
        while not rospy.is_shutdown() and time.time() < t_end:
            alone = [t for t, pub in self.pubs.items() if pub.get_num_connections() == 0]
            if not alone:
                return True
            rospy.rostime.wallsleep(0.1)
        rospy.logwarn('replay_player: playing although nobody subscribes to %s'
                      % ', '.join(alone))
        return False

    def run(self):
        self.wait_for_subscribers()
        startup.say_ready()
        rospy.rostime.wallsleep(self.p.start_delay)
        pacer = pacing.Pacer(self.p.clock_rate, self.p.max_rtf, max_catch_up=self.p.max_catch_up)
        clock, t_first, wall0, n = Clock(), None, time.perf_counter(), 0
        for topic, raw, stamp in self.messages():
            if rospy.is_shutdown():
                break
            t = stamp.to_sec()
            t_first = t if t_first is None else t_first
            if self.gate.latest:
                self.held += pacing.hold(lambda: self.gate.lagging(time.perf_counter()),
                                         self.p.max_hold, rospy.rostime.wallsleep)
            ahead = pacer.sleep_for(t - t_first, time.perf_counter() - wall0)
            if ahead > 0:
                rospy.rostime.wallsleep(ahead)
            if pacer.clock_due(stamp.to_nsec()):
                clock.clock = genpy.Time(stamp.secs, stamp.nsecs)
                self.clock.publish(clock)
            m = rospy.AnyMsg()
            m._buff = raw[1] if topic != '/tf_static' else self.static_tf(raw[1])
            self.pubs[topic].publish(m)
            if topic in self.gate.inputs:
                self.gate.sent(topic, conv.raw_header_stamp(raw[1]) or t)
            n += 1
        wall = time.perf_counter() - wall0
        sim = (t - t_first) if t_first is not None else 0.0
        rospy.loginfo('replay_player: %d messages, %.2f s of the bag in %.2f s wall (%.2fx; '
                      '%.2f s held for the pipeline)' % (n, sim, wall, sim / max(wall, 1e-9),
                                                         self.held))
        self.bag.close()


def main():
    init('replay_player')
    try:
        node = ReplayPlayer(private_params())
    except ConfigError as e:
        rospy.logfatal('replay_player: bad parameter: %s' % e)
        raise SystemExit(2)
    node.run()
