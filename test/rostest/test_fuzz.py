#!/usr/bin/env python3
"""rostest: malformed messages on every topic that a node of the running live demo
subscribes to; the system must not notice more than a clean run does.

While the target moves (until ~duration s or the run's end), each topic that any node other
than this one subscribes to (found on the master; /clock and /rosout left out: the time
source, and the master's log) gets ~rate malformed messages per second of its own type, made
from the latest real message on it (or an empty one), each with one thing that cannot be
true: a NaN, an inf or a huge number in one field, a zero or non-unit quaternion, an empty
or shortened array, a stamp 10 s in the past or future or at 0, a wrong encoding, a width
that does not fit the data, a consistent image or camera_info of another size, a 100 kB
string. On /tf the huge and inf values go to a frame nobody uses (tf2 takes any finite
number: no listener can tell a huge one from the truth); NaNs and bad quaternions go to the
real frames (tf2 refuses them).

Asserted: no node died or restarted (each still registered, with the same pid); no message
that a node published during the run holds a non-finite float (every float of every message
on every topic a node publishes, messages from this node left out by their callerid; the
+-inf of a LaserScan's or Range's range is REP-117's "no return", not an error, and so is
+-inf as a dynamic_reconfigure parameter's bound in its description: no bound);
every slam_out_pose is within ~max_slam_error m (xy and z) of the ground truth at its stamp;
the run's tracking_rmse_m is at most ~max_tracking_rmse (about 2x a clean run of the same
scenario, demo_live_rectangle.test's).
Params: ~rate (Hz per topic), ~duration (sim s of fuzzing),
        ~metrics (path of this run's metrics.json), ~max_slam_error, ~max_tracking_rmse,
        ~timeout (wall s)."""
import copy
import json
import math
import os
import threading
import time
import unittest

import genpy
import numpy as np
import rosgraph
import rosnode
import rospy
import rostest
import roslib.message
from nav_msgs.msg import Odometry
from std_msgs.msg import String
from vision_tracking.ros.startup import say_ready

ME = None
SKIP = ('/clock', '/rosout', '/rosout_agg')
#: an action's goal and cancel topics are commands (a goal, a cancel: whatever its stamp,
#: a cancel stops the follower, as the ~stop service does), not data: not fuzzed here
#: (the follower's action tests send it bad goals)
COMMANDS = ('/goal', '/cancel')
FLOATS = ('float32', 'float64')
HUGE = 1e12


def fields(msg, path=()):
    """(path, type) of every leaf field of ``msg``, fixed arrays of floats as one leaf each
    element, variable arrays as themselves (type ending in [])."""
    out = []
    for name, typ in zip(msg.__slots__, msg._slot_types):
        value = getattr(msg, name)
        p = path + (name,)
        if typ.endswith(']'):
            base = typ[:typ.index('[')]
            out.append((p, typ))
            if base in FLOATS and not typ.endswith('[]'):
                out += [(p + (k,), base) for k in range(len(value))]
        elif hasattr(value, '__slots__') and not isinstance(value, genpy.Time) \
                and not isinstance(value, genpy.Duration):
            out.append((p, typ))
            out += fields(value, p)
        else:
            out.append((p, typ))
    return out


def get(msg, path):
    for k in path:
        msg = msg[k] if isinstance(k, int) else getattr(msg, k)
    return msg


def put(msg, path, value):
    parent = get(msg, path[:-1])
    k = path[-1]
    if isinstance(k, int):
        seq = list(parent)
        seq[k] = value
        put(msg, path[:-1], type(parent)(seq) if isinstance(parent, tuple) else seq)
    else:
        setattr(parent, k, value)


def has_floats(cls, seen=None):
    seen = seen or set()
    for typ in cls._slot_types:
        base = typ.split('[')[0]
        if base in FLOATS:
            return True
        if '/' in base and base not in seen:
            seen.add(base)
            sub = roslib.message.get_message_class(base)
            if sub is not None and has_floats(sub, seen):
                return True
    return False


#: fields where an infinity is a value, not an error: REP-117's "no return within range"
INF_ALLOWED = {('sensor_msgs/LaserScan', 'ranges'), ('sensor_msgs/Range', 'range')}
#: whole sub-messages where it is: dynamic_reconfigure's "no bound" in a parameter's range
#: (its generator writes inf; the current values, parameter_updates, must be finite)
INF_ALLOWED_BELOW = {('dynamic_reconfigure/ConfigDescription', 'max'),
                     ('dynamic_reconfigure/ConfigDescription', 'min')}


def non_finite(msg):
    """Paths of the non-finite floats in ``msg`` (but REP-117's infinities)."""
    bad = []
    for name, typ in zip(msg.__slots__, msg._slot_types):
        v = getattr(msg, name)
        base = typ.split('[')[0]
        if base in FLOATS:
            vals = v if typ.endswith(']') else [v]
            ok = (lambda x: not math.isnan(x)) if (msg._type, name) in INF_ALLOWED \
                else math.isfinite
            if not all(ok(x) for x in vals):
                bad.append(name)
        elif '/' in base and base not in ('time', 'duration'):
            if (msg._type, name) in INF_ALLOWED_BELOW:
                continue
            for item in (v if typ.endswith(']') else [v]):
                if hasattr(item, '__slots__'):
                    bad += ['%s.%s' % (name, b) for b in non_finite(item)]
    return bad


def mutations(template, now):
    """Malformed copies of ``template``: a list of (kind, make) with ``make()`` building the
    copy, each with one thing that cannot be true (made only when chosen: a copy of every
    variant of an image each round would cost more than the run)."""
    out = []
    leaves = fields(template)
    headers = [p for p, t in leaves if t in ('std_msgs/Header', 'Header')]
    quats = [p for p, t in leaves if t == 'geometry_msgs/Quaternion']
    floats = [p for p, t in leaves if t in FLOATS]
    arrays = [p for p, t in leaves if t.endswith('[]')]
    strings = [p for p, t in leaves if t == 'string' and p[-1] != 'frame_id']
    name = lambda p: '.'.join(map(str, p))  # noqa: E731

    def variant(kind, path, value):
        def make():
            m = copy.deepcopy(template)
            put(m, path, value)
            return m
        out.append((kind, make))

    def quat(kind, path, scale):
        def make():
            m = copy.deepcopy(template)
            q = get(m, path)
            if scale == 0:
                q.x = q.y = q.z = q.w = 0.0
            else:
                q.x, q.y, q.z, q.w = scale * q.x, scale * q.y, scale * q.z, scale * q.w or 2.0
            return m
        out.append(('%s quaternion %s' % (kind, name(path)), make))

    def another_size():
        small = copy.deepcopy(template)
        small.width, small.height = max(template.width // 2, 1), max(template.height // 2, 1)
        if hasattr(small, 'step') and hasattr(small, 'data'):
            ch = max(1, template.step // max(template.width, 1))
            small.step = small.width * ch
            small.data = bytes(small.step * small.height)
        if hasattr(small, 'K'):
            K = list(small.K)
            K[0], K[2], K[4], K[5] = K[0] / 2, K[2] / 2, K[4] / 2, K[5] / 2
            small.K = K
        return small

    for p in quats:
        quat('zero', p, 0.0)
        quat('non-unit', p, 2.0)
    for p in arrays:
        v = get(template, p)
        variant('empty ' + name(p), p, b'' if isinstance(v, bytes) else type(v)())
        if len(v) > 1:
            variant('short ' + name(p), p, v[:-1])
    for p in headers:
        for kind, t in (('past', now - 10.0), ('future', now + 10.0), ('zero', 0.0)):
            variant('%s stamp %s' % (kind, name(p)), p + ('stamp',),
                    rospy.Time.from_sec(max(t, 0.0)))
    for p in strings:
        variant('garbage ' + name(p), p, 'bogus' if p[-1] == 'encoding' else 'x' * 100000)
    # sizes that do not fit the data, and a consistent image / camera_info of another size
    if hasattr(template, 'width') and hasattr(template, 'height'):
        variant('width x2', ('width',), 2 * max(template.width, 1))
        out.append(('another size', another_size))
    for i, p in enumerate(floats):
        variant('nan ' + name(p), p, float('nan'))
        variant('inf ' + name(p), p, float('-inf') if i % 2 else float('inf'))
        variant('huge ' + name(p), p, HUGE)
    return out


def message_class(name):
    """The message class of a type name, or None (no type known to the master yet: a
    topic only subscribed to, e.g. an action server's goal before any client)."""
    if not name or '/' not in name:
        return None
    try:
        return roslib.message.get_message_class(name)
    except ValueError:
        return None


class Fuzz(unittest.TestCase):

    def setUp(self):
        self.lock = threading.Lock()
        self.gt = []
        self.slam = []
        self.bad = {}                     # topic -> [(callerid, paths)]
        self.heard = {}                   # topic -> messages from the nodes
        self.templates = {}
        self.states = []
        self.subs = [
            rospy.Subscriber('/tracker/ground_truth/state', Odometry, self.on_gt,
                             queue_size=1000),
            rospy.Subscriber('/target/target_driver/state', String,
                             lambda m: self.states.append(m.data), queue_size=10)]
        say_ready()          # the clock starts once this node listens (wait_for_nodes)

    def on_gt(self, m):
        if m._connection_header.get('callerid') != '/sim_bridge':
            return
        p = m.pose.pose.position
        with self.lock:
            self.gt.append((m.header.stamp.to_sec(), p.x, p.y, p.z))

    def on_any(self, m, topic):
        caller = m._connection_header.get('callerid')
        if caller == ME:
            return
        with self.lock:
            self.heard[topic] = self.heard.get(topic, 0) + 1
            self.templates[topic] = m
            bad = non_finite(m)
            if bad:
                self.bad.setdefault(topic, []).append((caller, bad))
            if topic == '/tracker/slam_out_pose':
                p = m.pose.position
                self.slam.append((m.header.stamp.to_sec(), p.x, p.y, p.z))

    def test_fuzz(self):
        rate = rospy.get_param('~rate', 5.0)
        duration = rospy.get_param('~duration', 20.0)
        timeout = rospy.get_param('~timeout', 400.0)
        deadline = time.time() + timeout
        metrics_path = rospy.get_param('~metrics')
        if os.path.exists(metrics_path):  # an earlier run's, in the same output_dir
            os.remove(metrics_path)
        while 'running' not in self.states:
            self.assertLess(time.time(), deadline, 'the target never started')
            time.sleep(0.05)
        master = rosgraph.Master(ME)
        pubs, subs, _ = master.getSystemState()
        types = dict(master.getTopicTypes())
        nodes0 = set(rosnode.get_node_names()) - {ME}
        pids0 = {n: _pid(n) for n in nodes0}
        # monitor every float of what the nodes publish
        for topic, names in pubs:
            cls = message_class(types.get(topic, ''))
            if topic in SKIP or cls is None or set(names) == {ME}:
                continue
            if has_floats(cls) or any(topic == t for t, _ in subs):
                self.subs.append(rospy.Subscriber(topic, cls, self.on_any, callback_args=topic,
                                                  queue_size=200, buff_size=2 ** 24))
        targets = {}
        for topic, names in subs:
            cls = message_class(types.get(topic, ''))
            if topic in SKIP or topic.endswith(COMMANDS) or cls is None or \
                    not (set(names) - {ME}):
                continue
            targets[topic] = (cls, rospy.Publisher(topic, cls, queue_size=20,
                                                   latch=topic == '/tf_static'))
        rospy.loginfo('test_fuzz: fuzzing %d topics: %s' % (len(targets), ', '.join(
            sorted(targets))))
        time.sleep(1.0)                   # connections
        t0 = rospy.get_time()
        sent, kinds, k = {}, set(), 0
        # until ~duration s or the end of the run (the evaluator has written its metrics)
        while rospy.get_time() < t0 + duration and not os.path.exists(metrics_path):
            self.assertLess(time.time(), deadline, 'fuzzing took too long')
            now = rospy.get_time()
            for topic, (cls, pub) in targets.items():
                with self.lock:
                    template = self.templates.get(topic)
                if template is None:
                    template = cls()
                if not template.__slots__:
                    continue
                variants = self.tf_variants(template, now) if topic in ('/tf', '/tf_static') \
                    else mutations(template, now)
                if not variants:
                    continue
                kind, make = variants[k % len(variants)]
                pub.publish(make())
                sent[topic] = sent.get(topic, 0) + 1
                kinds.add((topic, kind.split(' ')[0]))
            k += 1
            rospy.rostime.wallsleep(1.0 / rate)
        fuzzed = rospy.get_time() - t0
        rospy.loginfo('test_fuzz: sent %d malformed messages on %d topics (%d kinds) in %.1f s'
                      % (sum(sent.values()), len(sent), len(kinds), fuzzed))
        self.assertGreaterEqual(len(sent), 15, 'too few topics fuzzed: %s' % sorted(sent))
        self.assertGreater(fuzzed, 10.0, 'fuzzed for too short a time')
        self.assertGreater(min(sent.values()), 0.5 * rate * fuzzed)

        # the run goes on to its end: the evaluator writes the metrics
        while not os.path.exists(metrics_path):
            self.assertLess(time.time(), deadline, 'no metrics written')
            time.sleep(0.2)
        time.sleep(0.5)
        with open(metrics_path) as f:
            metrics = json.load(f)

        # no node died or restarted (the evaluator ends the run by itself: left out)
        alive = set(rosnode.get_node_names())
        gone = sorted(n for n in nodes0 - alive if n != '/evaluator')
        self.assertEqual(gone, [], 'nodes died: %s' % gone)
        restarted = sorted(n for n in nodes0 if n != '/evaluator' and pids0[n] is not None
                           and _pid(n) != pids0[n])
        self.assertEqual(restarted, [], 'nodes restarted: %s' % restarted)
        with self.lock:
            bad = dict(self.bad)
            heard = dict(self.heard)
            slam, gt = np.array(self.slam), np.array(self.gt)
        self.assertEqual(bad, {}, 'non-finite values published: %s'
                         % {t: v[:3] for t, v in bad.items()})
        self.assertGreater(len(heard), 10, 'monitored too few topics: %s' % heard)

        # the pose estimate stayed true
        limit = rospy.get_param('~max_slam_error', 0.1)
        sel = (slam[:, 0] >= gt[0, 0]) & (slam[:, 0] <= gt[-1, 0])
        s = slam[sel]
        ref = np.stack([np.interp(s[:, 0], gt[:, 0], gt[:, k]) for k in (1, 2, 3)], axis=1)
        exy = np.hypot(s[:, 1] - ref[:, 0], s[:, 2] - ref[:, 1])
        ez = np.abs(s[:, 3] - ref[:, 2])
        rospy.loginfo('test_fuzz: slam_out_pose vs ground truth over %d poses: xy max %.3f m, '
                      'z max %.3f m' % (len(s), exy.max(), ez.max()))
        self.assertGreater(len(s), 100)
        self.assertLessEqual(exy.max(), limit)
        self.assertLessEqual(ez.max(), limit)

        # tracking as good as without the fuzz: the clean scenario (demo_live_rectangle's)
        # measures 0.035-0.055 m, the fuzzed 0.045 m; the bound is about 2x (this test
        # reads no other test's output: it runs alone)
        bound = rospy.get_param('~max_tracking_rmse')
        rospy.loginfo('test_fuzz: tracking_rmse_m %.4f (bound %.3f)'
                      % (metrics['tracking_rmse_m'], bound))
        self.assertIsNotNone(metrics['tracking_rmse_m'])
        self.assertLessEqual(metrics['tracking_rmse_m'], bound)

    @staticmethod
    def tf_variants(template, now):
        """Malformed /tf messages: NaNs and bad quaternions on the real frames (tf2 refuses
        them), huge and inf values on a frame nobody uses, no transforms at all."""
        if not template.transforms:
            return []
        out = [('empty', lambda: type(template)())]
        for i, t in enumerate(template.transforms):
            for kind, change in (('nan', lambda x: setattr(x.transform.translation, 'x',
                                                           float('nan'))),
                                 ('nan', lambda x: setattr(x.transform.rotation, 'w',
                                                           float('nan'))),
                                 ('zero', lambda x: [setattr(x.transform.rotation, a, 0.0)
                                                     for a in 'xyzw']),
                                 ('non-unit', lambda x: setattr(x.transform.rotation, 'w',
                                                                2.0 + x.transform.rotation.w)),
                                 ('huge', lambda x: setattr(x.transform.translation, 'x', HUGE)),
                                 ('inf', lambda x: setattr(x.transform.translation, 'y',
                                                           float('inf'))),
                                 ('past', lambda x: setattr(x.header, 'stamp', rospy.Time.from_sec(
                                     max(now - 10.0, 0.0)))),
                                 ('future', lambda x: setattr(x.header, 'stamp',
                                                              rospy.Time.from_sec(now + 10.0)))):
                m = copy.deepcopy(template)
                tr = m.transforms[i]
                change(tr)
                if kind in ('huge', 'inf', 'past', 'future'):
                    tr.child_frame_id = 'fuzz/' + tr.child_frame_id.strip('/')
                m.transforms = [tr]
                out.append((kind, lambda m=m: m))
        return out


def _pid(node):
    try:
        api = rosnode.get_api_uri(rosgraph.Master(ME), node)
        import xmlrpc.client
        code, _, pid = xmlrpc.client.ServerProxy(api).getPid(ME)
        return pid if code == 1 else None
    except Exception:
        return None


if __name__ == '__main__':
    rospy.init_node('test_fuzz')
    ME = rospy.get_name()
    rostest.rosrun('vision_tracking', 'test_fuzz', Fuzz)
