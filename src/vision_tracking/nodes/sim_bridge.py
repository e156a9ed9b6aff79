"""sim_bridge: the PyBullet testbed published as hector_quadrotor's topics, in sim time.
The reference (every topic, frame and param) is doc/testbed.md.

Out: /clock; per vehicle <ns>/ground_truth/state, downward_cam/camera/image and
     camera_info, scan, pressure_height, sonar_height, raw_imu; /tf (the vehicles with
     ground_truth_tf), /tf_static (each sensor's mount); /diagnostics; ~pacing (param, each
     10 s of sim time: sim_s, wall_s, held_s: the wall s the clock was held for the pipeline),
     ~wind (param, as often: the wind met so far, sim.wind.Wind.report)
In:  <ns>/cmd_vel (geometry_msgs/Twist, yaw-aligned frame): one that is not finite or
     absurd is dropped (the command in force stays, its timeout runs on); ~set_wind
     (geometry_msgs/Vector3, m/s in world): the mean wind from now on (doc/testbed.md)
"""
import collections
import sys
import threading
import time

import genpy
import rospy
import tf2_ros
from geometry_msgs.msg import Twist, Vector3
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Image
from tf2_msgs.msg import TFMessage

from vision_tracking import conversions as conv
from vision_tracking import params as P
from vision_tracking.config import ConfigError
from vision_tracking.environment import EnvironmentProblem
from vision_tracking.health import OK
from vision_tracking.msg import Tick
from vision_tracking.ros import startup
from vision_tracking.ros.diagnostics import Health, Warnings
from vision_tracking.ros.lifecycle import init
from vision_tracking.ros.params import HEALTH, fail, private_params
from vision_tracking.ros.publishers import sync_publisher
from vision_tracking.sim import links, pacing, simulator
from vision_tracking.sim.messages import Publishers
from vision_tracking.sim.simulator import SimConfig, Simulator

#: a ~lag_topics message of this type is an image's detection: its ``found`` says whether
#: the follower's answer to that image is to come (sim.links.Answers)
DETECTION_TYPE = 'vision_tracking/TargetDetection'


def link_order(item):
    """The order the links deliver in within a step (a key of sorted over
    ((role, sensor), link) items): the lidars' before the cameras'."""
    return item[0][1] == 'camera'


SCHEMA = P.Schema('sim_bridge', [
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
] + pacing.SCHEMA.prefixed('') + simulator.SCHEMA.prefixed('') + links.SCHEMA.prefixed('') +
    HEALTH)


class SimBridge(object):
    """The node: owns the Simulator, its publishers and the cmd_vel subscribers."""

    def __init__(self, params):
        params = SCHEMA.resolve(params)
        self.max_rtf = params.max_rtf
        self.max_catch_up = params.max_catch_up
        sys.setswitchinterval(params.switch_interval)
        self.duration = params.duration
        self.clock_rate = params.clock_rate
        self.wait_for = pacing.parse_wait_for(params.wait_for, rospy.resolve_name)
        self.wait_timeout = params.wait_timeout
        self.wait_for_launch = params.wait_for_launch
        self.wait_for_names = [rospy.resolve_name(n) for n in params.wait_for_nodes]
        self.cfg = SimConfig(params)
        self.warn = Warnings('sim_bridge')
        self.sim = Simulator(self.cfg, warn=self.warn)
        # what lies between the sensors and their topics (sim/links.py; none by default)
        self.links = links.links(
            params, [(r, s) for r, v in self.cfg.vehicles.items() for s in v['sensors']],
            {'camera': self.cfg.camera_rate, 'lidar': self.cfg.lidar_rate}, self.cfg.seed)
        self.answers = links.Answers(self.links, params.answer_timeout, params.lag_silence,
                                     [rospy.resolve_name(t) for t in params.lag_topics])
        self._delivery_order = sorted(self.links.items(), key=link_order)
        # a scan is answered (its pose) only once the IMU sample at or after its stamp is
        # out (the scan matcher levels it with the attitude interpolated there): a
        # delivered scan is owed from then on
        self._imu_out = {}               # role -> stamp (ns) of its latest IMU reading out
        self._scans = {r: collections.deque() for r, v in self.cfg.vehicles.items()
                       if 'imu' in v['sensors']}
        self.commands = links.Commands(params['command/delay']) \
            if params['command/delay'] > 0 else None
        self.rtf = 0.0
        self._lock = threading.Lock()
        self._pending = {}
        self._pubs = {}
        self._published = set()          # the topics published at this instant (resolved)
        def small(topic, cls, queue_size):
            return sync_publisher(topic, cls) if params.synchronous else \
                rospy.Publisher(topic, cls, queue_size=queue_size)
        self.tf_pub = small('/tf', TFMessage, 100)
        self.out = Publishers(self.cfg, self._publish, self._publish_tf)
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
        self.answer_timeout = params.answer_timeout
        self.held = 0.0                  # wall s the clock was held for the pipeline
        self.lag_topics = [rospy.resolve_name(t) for t in params.lag_topics]
        self._lag_subs = [rospy.Subscriber(t, rospy.AnyMsg, lambda m, t=t: self._on_lag(m, t),
                                           queue_size=5) for t in self.lag_topics]
        # the ticks of the nodes that command on their pose (the follower, the target
        # drivers), waited for with the links on
        self.ticks = pacing.Ticks(params.answer_timeout)
        self.tick_inputs = pacing.parse_tick_topics(params.tick_topics, rospy.resolve_name)
        self._tick_subs = [rospy.Subscriber(t, Tick, lambda m, t=t: self._on_tick(m, t),
                                            queue_size=5) for t in self.tick_inputs] \
            if self.links else []
        self._stamps = {}                # lag topic -> its latest stamp heard (ns)
        self._subs = [self.health.subscribe('%s/cmd_vel' % v['ns'], Twist,
                                            lambda m, r=r: self._on_cmd(m, r), queue_size=5,
                                            required=False)
                      for r, v in self.cfg.vehicles.items()]
        self._wind_sub = rospy.Subscriber('~set_wind', Vector3, self._on_wind, queue_size=5)

    def state(self):
        return OK, 'running', [('sim time [s]', '%.2f' % self.sim.time),
                               ('real-time factor', '%.2f' % self.rtf)]

    def wait_for_nodes(self):
        """Hold the clock at 0 until the nodes it serves are up (at most ~wait_timeout s
        of wall time): startup.wait_for_nodes."""
        startup.wait_for_nodes(self.wait_for, list(self._pubs.values()) +
                               [self.static_tf.pub_tf, self.clock], self._subs + self._tick_subs,
                               self.clock,
                               self.wait_timeout, self.wait_for_launch, self.wait_for_names)
        # and the first announcement of each ticking node connected (latched: it comes
        # with the connection, but in its own time), so that the clock stops at its first tick
        t_end = time.perf_counter() + min(self.wait_timeout, 5.0)
        while not rospy.is_shutdown() and time.perf_counter() < t_end and any(
                s.get_num_connections() and s.resolved_name not in self.ticks.next
                for s in self._tick_subs):
            rospy.rostime.wallsleep(0.005)

    def _publish_tf(self, transform):
        self.tf_pub.publish(TFMessage([transform]))
        self._published.add('/tf')

    def _publish(self, topic, msg):
        pub = self._pubs[topic]
        pub.publish(msg)
        self._published.add(pub.resolved_name)

    def _on_lag(self, msg, topic):
        """A ~lag_topics message: only its header's stamp is read (the first 12 bytes
        after seq of a serialized Header-first message)."""
        st = conv.raw_header_secs_nsecs(msg._buff)
        if st is not None:
            wall = time.perf_counter()
            if self.links:
                found = None
                if msg._connection_header.get('type') == DETECTION_TYPE:
                    found = (conv.raw_after_header(msg._buff, '<?') or (None,))[0]
                ns = st[0] * 1000000000 + st[1]
                self.answers.heard(topic, ns, wall, found)
                if ns > self._stamps.get(topic, -1):
                    self._stamps[topic] = ns
            self.gate.heard(topic, st[0] + 1e-9 * st[1], wall)

    def _on_tick(self, msg, topic):
        """A ~tick_topics message: a periodic node's next tick (pacing.Ticks)."""
        caller = getattr(msg, '_connection_header', {}).get('callerid', '')
        self.ticks.heard(topic, msg.next.to_nsec(), caller, msg.commands,
                         self.tick_inputs[topic] or msg.input)

    def _publish_clock(self, clock, now_ns):
        """/clock at ``now_ns`` (sim ns), in the reused Clock message ``clock``."""
        clock.clock = genpy.Time(*conv.stamp_from_ns(now_ns))
        self.clock.publish(clock)
        self.clock_count += 1

    def _on_cmd(self, msg, role):
        if self._tick_subs:              # counted as sent, before it is checked
            self.ticks.command(getattr(msg, '_connection_header', {}).get('callerid', ''))
        try:
            cmd = conv.twist_command(msg, self.cfg.quad_params['absurd_vel'])
        except ValueError as e:
            return self.warn('cmd_vel for %s dropped: %s' % (role, e))
        self.answers.command(role)
        with self._lock:
            if self.commands is not None:        # applied ~command/delay s of sim time on
                self.commands.put(self.sim.time, role, cmd)
            else:
                self._pending[role] = cmd

    def _on_wind(self, msg):
        try:
            self.sim.wind.set_mean(msg.x, msg.y, msg.z)
        except ValueError as e:
            return self.warn('~set_wind dropped: %s' % e)
        rospy.loginfo('sim_bridge: the mean wind is now (%.2f, %.2f, %.2f) m/s'
                      % self.sim.wind.mean)

    def run(self):
        """Step until shutdown (or ~duration of sim time); log a summary at the end."""
        self.wait_for_nodes()
        startup.say_ready()
        wall0 = time.perf_counter()
        clock = Clock()
        next_log = 10.0
        pacer = pacing.Pacer(self.clock_rate, self.max_rtf,
                             max_catch_up=self.max_catch_up)
        while not rospy.is_shutdown():
            with self._lock:
                pending, self._pending = self._pending, {}
                if self.commands is not None:
                    pending = dict(self.commands.due(self.sim.time))
            for role, cmd in pending.items():
                self.sim.set_command(role, *cmd)
            self.sim.step_physics()
            t0 = time.perf_counter()
            now_ns = self.sim.time_ns
            # /clock at ~clock_rate: every node subscribes to it, so each message costs a
            # write per node (at 120 Hz to a dozen nodes it was the bridge's largest cost)
            if pacer.clock_due(now_ns):
                self._publish_clock(clock, now_ns)
            publishing = time.perf_counter() - t0
            # each reading published as soon as it is read: the scan (read before the
            # image) is out while the image is drawn, and its pose comes sooner
            self._published.clear()
            for r in self.sim.readings():
                t0 = time.perf_counter()
                if r.sensor == 'imu':
                    self._imu_out[r.role] = r.stamp_ns
                link = self.links.get((r.role, r.sensor))
                if link is None:
                    self.out.handle(r)
                else:                    # delivered when its link says (maybe never)
                    link.offer(r.stamp_ns, r.data)
                publishing += time.perf_counter() - t0
            if self._tick_subs and self._published:
                # the ticks made on this instant's readings (a target driver's on its pose)
                self.held += pacing.hold(lambda: self._owed(now_ns, answers=False),
                                         self.answer_timeout, rospy.rostime.wallsleep)
            scans_owed = False
            # the scans first (link_order): an image goes out once the scans before it have
            # their poses, so that its detection finds the camera's pose at its stamp in tf
            # (not a race between the scan matcher and the detector, won by either)
            for (role, sensor), link in self._delivery_order:
                due = link.due(now_ns)
                if due and pacer.clock_due(now_ns, force=True):
                    # the clock at the delivery's instant first: what the pipeline makes of
                    # it is timed by its delivery, not by the last regular /clock
                    self._publish_clock(clock, now_ns)
                if due and sensor == 'camera' and not scans_owed:
                    self._scans_owed()
                    scans_owed = True
                    self.held += pacing.hold(lambda: self._owed(now_ns),
                                             self.answer_timeout, rospy.rostime.wallsleep)
                for d in due:
                    t0 = time.perf_counter()
                    if sensor == 'lidar' and role in self._scans:
                        self._scans[role].append((link, d.stamp_ns))
                    else:
                        self.answers.delivered(link, d.stamp_ns, time.perf_counter())
                    self.out.handle(simulator.Reading(role, sensor, d.stamp_ns, d.data))
                    publishing += time.perf_counter() - t0
            self._scans_owed()
            self.sim.profile.add('publishing', publishing)
            t = self.sim.time
            if self.links:
                # the pipeline's answers to what the links delivered, and the ticks made on
                # them (the follower's on the pose answering a scan), before the clock goes on
                self.held += pacing.hold(lambda: self._owed(now_ns),
                                         self.answer_timeout, rospy.rostime.wallsleep)
            if self.gate.latest and self.gate.max_lag > 0:
                # with links: a topic made from a delayed sensor lags behind what the
                # pipeline was given, not behind the clock
                refs = self.answers.refs() if self.links else None
                self.held += pacing.hold(lambda: self.gate.lagging(t, time.perf_counter(), refs),
                                         self.max_hold, rospy.rostime.wallsleep)
            ahead = pacer.sleep_for(t, time.perf_counter() - wall0)
            if ahead > 0:
                # the simulator is the clock source: only wall time can pace it
                rospy.rostime.wallsleep(ahead)
            if t >= next_log:
                next_log += 10.0
                for topic in self.gate.unheard(self.lag_topics) if t < 11.0 else ():
                    n = self._lag_subs[self.lag_topics.index(topic)].get_num_connections()
                    rospy.logwarn('sim_bridge: ' + pacing.unheard(topic, n))
                wall = time.perf_counter() - wall0
                self.rtf = t / max(wall, 1e-9)
                rospy.loginfo('sim_bridge: t = %.0f s sim, real-time factor %.2f' % (t, self.rtf))
                rospy.set_param('~pacing', {'sim_s': t, 'wall_s': wall, 'held_s': self.held})
                rospy.set_param('~wind', self.sim.wind.report())
            if self.duration and t >= self.duration:
                break
        wall = time.perf_counter() - wall0
        self.summary(wall)
        self.sim.close()

    def _owed(self, now_ns, answers=True):
        """What the clock still waits for at ``now_ns``: the links' deliveries' answers
        (``answers``) and the ticks due (pacing.Ticks)."""
        wall = time.perf_counter()
        out = self.answers.owed(wall) if answers else []
        if self._tick_subs:
            out += self.ticks.owed(now_ns, wall, self._published, self._stamps)
        return out

    def _scans_owed(self):
        """The delivered scans whose IMU sample (at or after their stamps) is out: owed
        their poses from now on."""
        for role, scans in self._scans.items():
            while scans and scans[0][1] <= self._imu_out.get(role, -1):
                link, stamp = scans.popleft()
                self.answers.delivered(link, stamp, time.perf_counter())

    def summary(self, wall):
        counts = dict(self.out.counts, **{'/clock': self.clock_count})
        rospy.loginfo('sim_bridge: ' + pacing.summary(self.sim.time, wall, self.held, counts))
        for (role, sensor), link in sorted(self.links.items()):
            rospy.loginfo('sim_bridge: the %s %s link: %s' % (role, sensor, ', '.join(
                '%s %d' % kv for kv in sorted(link.counts.items()))))
        if self.ticks.missed:
            rospy.logwarn('sim_bridge: ticks not done within ~answer_timeout (%.2f s wall): %d'
                          % (self.answer_timeout, self.ticks.missed))
        if self.answers.missed:
            rospy.logwarn('sim_bridge: deliveries not answered within ~answer_timeout (%.2f s '
                          'wall): %s' % (self.answer_timeout, ', '.join(
                              '%s %d' % kv for kv in sorted(self.answers.missed.items()))))


def main():
    init('sim_bridge')
    try:
        node = SimBridge(private_params())
    except ConfigError as e:
        fail('sim_bridge', e)
    except EnvironmentProblem as e:        # pybullet cannot work beside this numpy
        fail('sim_bridge', e, 'environment')
    node.run()
    if not rospy.is_shutdown():
        rospy.signal_shutdown('duration reached')
