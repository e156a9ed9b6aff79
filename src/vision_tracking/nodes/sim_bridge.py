"""sim_bridge: the PyBullet testbed published as hector_quadrotor's topics, in sim time.

Publishes (relative to each vehicle's namespace ``<ns>``; see doc/testbed.md for the list):
  /clock (rosgraph_msgs/Clock)                    ~clock_rate (50 Hz)
  <ns>/ground_truth/state (nav_msgs/Odometry)     ~ground_truth/rate, frame world
  <ns>/downward_cam/camera/image (sensor_msgs/Image), .../camera_info   ~camera/rate
  <ns>/scan (sensor_msgs/LaserScan)               ~lidar/rate, frame <ns>/laser0_frame
  <ns>/pressure_height (geometry_msgs/PointStamped)  ~baro/rate, altitude in z
  <ns>/sonar_height (sensor_msgs/Range)           ~sonar/rate
  <ns>/raw_imu (sensor_msgs/Imu)                  ~imu/rate
  /tf: world -> <ns>/base_link (ground truth) of the vehicles with ground_truth_tf (the
       target by default). /tf_static: <ns>/base_link -> each sensor frame.
Vehicles: ~tracker/*, ~target/* and any number more in ~vehicles (a list of dicts: ns,
       spawn, sensors, ground_truth_tf), each with its own namespace, spawn and sensors.
Subscribes: <ns>/cmd_vel (geometry_msgs/Twist, yaw-aligned frame); one that is not finite
            or absurd is dropped (the command in force stays, its timeout runs on).
Diagnostics: /diagnostics, the commands' rate and age, drops, the sim time and
            real-time factor.

Params: SCHEMA below (doc/testbed.md's table is made from it); values in config/sim.yaml.
"""
import math
import sys
import threading
import time

import genpy
import rospy
import tf2_ros
from geometry_msgs.msg import Twist
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Image
from tf2_msgs.msg import TFMessage

from vision_tracking import conversions as conv
from vision_tracking import params as P
from vision_tracking.config import ConfigError
from vision_tracking.health import OK
from vision_tracking.nodes.common import HEALTH, Health, Warnings, sync_publisher
from vision_tracking.sim import pacing, simulator
from vision_tracking.sim.messages import Publishers
from vision_tracking.sim.simulator import SimConfig, Simulator

SCHEMA = P.Schema('sim_bridge', [
    P.nonneg('max_rtf', 0.0, 'cap on the real-time factor (0: as fast as possible)', '-'),
    P.nonneg('duration', 0.0, 'sim time after which the node exits (0: never)', 's'),
    P.pos('clock_rate', 50.0, 'rate of /clock (each message is a write to every node)', 'Hz'),
    P.flag('synchronous', True, "publish every topic but the images in the loop's own thread "
           "(rospy's queued publishing hands each message to a writer thread per subscriber, "
           'with a time.sleep(0) each: a third of the bridge\'s time); a subscriber that '
           'freezes (SIGSTOP) then stalls the clock once its socket buffer is full'),
    P.flag('synchronous_images', True, "publish the images in the loop's own thread too: "
           'each subscriber has its copy as the image is made (with a writer thread per '
           'subscriber the copies waited for the interpreter: image -> target_position p95 '
           'over 16 runs of each, 1.93-2.82 ms synchronous, 1.99-3.99 ms queued); a subscriber '
           'that stops reading then stalls the clock once its socket buffer (some 20-30 '
           'images) is full; false: a writer thread per subscriber, a slow reader only '
           'loses images'),
    P.pos('switch_interval', 0.0005, "the bridge's Python thread switch interval "
          "(sys.setswitchinterval; Python's default 0.005): its other threads (the "
          "subscribers' callbacks; with ~synchronous_images false the images' writer "
          'threads) wait up to this long for the interpreter while the loop runs (writer '
          'threads, one pair of runs: an image reached its target_position at p95 3.6 ms '
          "with the default, 2.5 ms with 0.0005; runs spread by 1-2 ms)", 's'),
    P.items('lag_topics', [], 'stamped outputs of the pipeline (e.g. tracker/slam_out_pose, '
            'tracker/target_detection) that the clock waits for: it holds while the latest '
            'one is more than ~max_lag behind (as fast as possible, never faster than the '
            'nodes keep up)'),
    P.nonneg('max_lag', 0.05, 'sim time a ~lag_topics stream may fall behind the clock', 's'),
    P.pos('max_hold', 0.05, 'wall time the clock holds for them at most per step', 's'),
    P.pos('lag_silence', 0.5, 'a ~lag_topics stream silent this long (wall) holds nothing '
          '(its node died)', 's'),
    P.items('wait_for', [], "topics ('topic' or 'topic:n') whose nodes must be up before the "
            "clock starts (n live connections for the sim's own topics, /tf_static included, and "
            'every node registered at their other end connected; for the others n nodes)'),
    P.nonneg('wait_timeout', 60.0, 'wall time to wait for them at most', 's'),
] + simulator.SCHEMA.prefixed('') + HEALTH)

class SimBridge(object):
    """The node: owns the Simulator, its publishers and the cmd_vel subscribers."""

    def __init__(self, params):
        params = SCHEMA.resolve(params)
        self.max_rtf = params.max_rtf
        sys.setswitchinterval(params.switch_interval)
        self.duration = params.duration
        self.clock_rate = params.clock_rate
        self.wait_for = pacing.parse_wait_for(params.wait_for, rospy.resolve_name)
        self.wait_timeout = params.wait_timeout
        self.cfg = SimConfig(params)
        self.warn = Warnings('sim_bridge')
        self.sim = Simulator(self.cfg, warn=self.warn)
        self.rtf = 0.0
        self._lock = threading.Lock()
        self._pending = {}
        self._pubs = {}
        def small(topic, cls, queue_size):
            return sync_publisher(topic, cls) if params.synchronous else \
                rospy.Publisher(topic, cls, queue_size=queue_size)
        self.tf_pub = small('/tf', TFMessage, 100)
        self.out = Publishers(self.cfg, self._publish,
                              lambda t: self.tf_pub.publish(TFMessage([t])))
        for topic, cls in self.out.topics():
            # ~synchronous_images false: an image is written by a thread of its own per
            # subscriber, a slow reader never stalls the loop
            if cls is Image:
                self._pubs[topic] = sync_publisher(topic, cls) if params.synchronous_images \
                    else rospy.Publisher(topic, cls, queue_size=2)
            else:
                self._pubs[topic] = small(topic, cls, 100)
        self.clock = small('/clock', Clock, 20)
        self.clock_count = 0
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        self.static_tf.sendTransform(self.out.static_transforms())
        self.health = Health('sim_bridge', params, self.warn, self.state)
        self.gate = pacing.LagGate(params.max_lag, params.lag_silence)
        self.max_hold = params.max_hold
        self.held = 0.0                  # wall s the clock was held for the pipeline
        self._lag_subs = [rospy.Subscriber(t, rospy.AnyMsg, lambda m, t=t: self._on_lag(m, t),
                                           queue_size=5) for t in params.lag_topics]
        self._subs = [self.health.subscribe('%s/cmd_vel' % v['ns'], Twist,
                                            lambda m, r=r: self._on_cmd(m, r), queue_size=5,
                                            required=False)
                      for r, v in self.cfg.vehicles.items()]

    def state(self):
        return OK, 'running', [('sim time [s]', '%.2f' % self.sim.time),
                               ('real-time factor', '%.2f' % self.rtf)]

    def wait_for_nodes(self):
        """Hold the clock at 0 until the ~wait_for topics have their nodes (other nodes
        publishing or subscribing), so that no node misses the start; at most
        ~wait_timeout s of wall time."""
        if not self.wait_for:
            return
        import rosgraph
        master = rosgraph.Master(rospy.get_name())
        me = rospy.get_name()
        clock = Clock()
        t_end = time.time() + self.wait_timeout
        missing = self.wait_for

        def others(entries):
            """topic -> the set of the nodes of a getSystemState list other than this one"""
            return {topic: set(x for x in names if x != me) for topic, names in entries}
        while not rospy.is_shutdown() and time.time() < t_end:
            self.clock.publish(clock)
            try:
                pubs, subs, _ = master.getSystemState()
            except Exception:  # the master is busy: ask again
                pubs, subs = [], []
            pub_nodes, sub_nodes = others(pubs), others(subs)
            nodes = {t: pub_nodes.get(t, set()) | sub_nodes.get(t, set())
                     for t in set(pub_nodes) | set(sub_nodes)}
            # registered with the master is not enough: count live connections where this
            # node is one end, and every node registered at the other end must be one of
            # them (a node registers before it connects), so that no message of the start
            # is lost
            connected, peers = {}, {}
            for p in list(self._pubs.values()) + [self.static_tf.pub_tf, self.clock]:
                # a publisher's connections name their subscribers
                connected[p.resolved_name] = set(c.endpoint_id for c in list(p.impl.connections))
                peers[p.resolved_name] = sub_nodes.get(p.resolved_name, set())
            for s in self._subs:
                # a subscription's name their publishers' URIs: a count
                connected[s.resolved_name] = s.get_num_connections()
                peers[s.resolved_name] = pub_nodes.get(s.resolved_name, set())
            missing = pacing.missing(self.wait_for, connected, nodes, peers)
            if not missing:
                rospy.loginfo('sim_bridge: all nodes are up, starting the clock')
                return
            rospy.rostime.wallsleep(0.1)
        if missing:
            rospy.logwarn('sim_bridge: starting although %s still lack nodes' % ', '.join(
                '%s (%d%s)' % (t, n, ': %s not connected' % ' '.join(a) if a else '')
                for t, n, a in missing))

    def _publish(self, topic, msg):
        self._pubs[topic].publish(msg)

    def _on_lag(self, msg, topic):
        """A ~lag_topics message: only its header's stamp is read (the first 12 bytes
        after seq of a serialized Header-first message)."""
        stamp = conv.raw_header_stamp(msg._buff)
        if stamp is not None:
            self.gate.heard(topic, stamp, time.perf_counter())

    def _on_cmd(self, msg, role):
        try:
            cmd = (float(msg.linear.x), float(msg.linear.y), float(msg.linear.z),
                   float(msg.angular.z))
            unused = (float(msg.angular.x), float(msg.angular.y))
        except (TypeError, ValueError, AttributeError):
            return self.warn('malformed cmd_vel for %s dropped' % role)
        if not all(math.isfinite(v) and abs(v) <= self.cfg.quad_params['absurd_vel']
                   for v in unused):
            # roll and pitch rates are not flown, but a message that carries an absurd one
            # is malformed as a whole
            return self.warn('cmd_vel for %s with an absurd angular x or y dropped' % role)
        with self._lock:
            self._pending[role] = cmd

    def run(self):
        """Step until shutdown (or ~duration of sim time); log a summary at the end."""
        self.wait_for_nodes()
        wall0 = time.perf_counter()
        clock = Clock()
        next_log = 10.0
        pacer = pacing.Pacer(self.clock_rate, self.max_rtf)
        while not rospy.is_shutdown():
            with self._lock:
                pending, self._pending = self._pending, {}
            for role, cmd in pending.items():
                self.sim.set_command(role, *cmd)
            self.sim.step_physics()
            t0 = time.perf_counter()
            now_ns = self.sim.time_ns
            # /clock at ~clock_rate: every node subscribes to it, so each message costs a
            # write per node (at 120 Hz to a dozen nodes it was the bridge's largest cost)
            if pacer.clock_due(now_ns):
                clock.clock = genpy.Time(*conv.stamp_from_ns(now_ns))
                self.clock.publish(clock)
                self.clock_count += 1
            publishing = time.perf_counter() - t0
            # each reading published as soon as it is read: the scan (read before the
            # image) is out while the image is drawn, and its pose comes sooner
            for r in self.sim.readings():
                t0 = time.perf_counter()
                self.out.handle(r)
                publishing += time.perf_counter() - t0
            self.sim.profile.add('publishing', publishing)
            t = self.sim.time
            if self.gate.latest and self.gate.max_lag > 0:
                t_hold = time.perf_counter()
                while self.gate.lagging(t, time.perf_counter()) and \
                        time.perf_counter() - t_hold < self.max_hold:
                    rospy.rostime.wallsleep(0.0005)
                self.held += time.perf_counter() - t_hold
            ahead = pacer.sleep_for(t, time.perf_counter() - wall0)
            if ahead > 0:
                # the simulator is the clock source: only wall time can pace it
                rospy.rostime.wallsleep(ahead)
            if t >= next_log:
                next_log += 10.0
                self.rtf = t / max(time.perf_counter() - wall0, 1e-9)
                rospy.loginfo('sim_bridge: t = %.0f s sim, real-time factor %.2f'
                              % (t, t / max(time.perf_counter() - wall0, 1e-9)))
            if self.duration and t >= self.duration:
                break
        wall = time.perf_counter() - wall0
        self.summary(wall)
        self.sim.close()

    def summary(self, wall):
        t = self.sim.time
        lines = ['sim_bridge: %.2f s simulated in %.2f s wall (real-time factor %.2f; %.2f s '
                 'held for the pipeline)' % (t, wall, t / max(wall, 1e-9), self.held)]
        for topic, n in sorted(self.out.counts.items()):
            lines.append('  %-44s %6d msgs  %6.1f Hz (sim)' % (topic, n, n / max(t, 1e-9)))
        lines.append('  %-44s %6d msgs  %6.1f Hz (sim)' % ('/clock', self.clock_count,
                                                            self.clock_count / max(t, 1e-9)))
        rospy.loginfo('\n'.join(lines))


def main():
    rospy.init_node('sim_bridge')
    try:
        node = SimBridge(rospy.get_param('~', {}))
    except ConfigError as e:
        rospy.logfatal('sim_bridge: bad parameter: %s' % e)
        sys.exit(2)
    node.run()
    if not rospy.is_shutdown():
        rospy.signal_shutdown('duration reached')
