"""trajectory_follower: the tracker's cmd_vel, in the paper's mode or live.

Runs in the tracker's namespace; the logic is vision_tracking.control.tracker.
Subscribes: tf ~map_frame -> ~base_frame: the current pose cp, whoever publishes it (the
            scan matcher, pose_fusion, mocap; each new pose as it arrives);
            localization_ok (std_msgs/Bool, once heard: a pose source that has none, e.g.
            mocap, is judged by its age alone)
            desired_point (geometry_msgs/PointStamped, paper mode), target_position
            (geometry_msgs/PointStamped, live mode)
            target_state (std_msgs/String; remap to the target driver's ~state): the
            paper mode's capture window (running .. done), with ~capture = driver; live,
            the end of a track_target goal of duration 0
Publishes:  cmd_vel (geometry_msgs/Twist, yaw-aligned frame) at ~rate; live, with
            ~act_on_target, on each new target estimate (the ~rate tick then only when
            none came for 0.75 of its period: while the target is lost, or holding)
            ~state (std_msgs/String, latched): capturing | following | done | live |
            holding
            ~waypoints (nav_msgs/Path, latched): the desired points of paper mode
            ~reached (std_msgs/Int32, latched): waypoints reached so far
            live, for live plots (rqt_plot, PlotJuggler), each tick while it follows:
            ~setpoint (geometry_msgs/PointStamped, map): where it aims (the target
            filter's prediction, at the altitude it holds; stamped with the estimate's
            stamp when made on one, else the tick's time), ~reference (geometry_msgs/Vector3Stamped, map, m/s):
            the reference velocity before the lag compensation; ~target
            (geometry_msgs/PoseWithCovarianceStamped, map): the target filter's position
            and its covariance (xy), for rviz
            ~state_marker (visualization_msgs/Marker, latched): the state as a text above
            the tracker (frame <ns>/base_link), for rviz
At shutdown (rosnode kill, Ctrl-C) a zero cmd_vel: brake at once.
dynamic_reconfigure (live): the live loop's gains and limits (live_kp, live_ki, live_kd,
            live_max_speed, live_feedforward, live_lead, live_approach_accel,
            live_max_accel, live_vehicle_lag, live_velocity_gain), checked by the schema
            (rqt_reconfigure, or `rosrun vision_tracking reconfigure`)
Actions:    ~track_target (live mode), ~follow_path (paper mode): see
            vision_tracking.nodes.follower_actions (action/*.action)
Services:   ~stop (std_srvs/Trigger): hover and hold where it is; ~start: go on;
            ~reset: paper mode captures the target's lap again (live: forgets the target)
            /diagnostics: the inputs' rate and age, dropped inputs, the state
Watchdogs:  a pose older than ~pose_timeout, or a localization_ok not refreshed within
            ~localization_timeout (once heard): brake and hover (state holding)
Gates:      a pose, target position or desired point that is not finite, stamped in the
            past or future (~max_stamp_age, ~max_stamp_lead), or far outside the envelope
            (~pose_margin, ~target_margin) is dropped, logged (throttled) and counted
Params: SCHEMA below (doc/nodes.md's table is made from it); values in config/paper.yaml
and config/live.yaml, section trajectory_follower.
"""
import threading

import rospy
from geometry_msgs.msg import PointStamped, PoseWithCovarianceStamped, Twist, Vector3Stamped
from nav_msgs.msg import Path
from std_msgs.msg import Bool, Int32, String
from std_srvs.srv import Trigger, TriggerResponse
from visualization_msgs.msg import Marker

from vision_tracking import conversions as conv
from vision_tracking import params as P
from vision_tracking.control import tracker
from vision_tracking.control.tracker import TrackerController
from vision_tracking.geometry import yaw_of_quat
from vision_tracking.health import OK, WARN
from vision_tracking.nodes.common import (HEALTH, STAMPS, Health, Warnings, node_params,
                                          TfPoses, quiet_at_shutdown, start, sync_publisher)

SCHEMA = P.Schema('trajectory_follower', [
    P.num('rate', 20.0, 'command rate', 'Hz', lo=20.0),
    P.text('map_frame', 'map', 'the frame of the pose and of the targets (REP-105)'),
    P.text('base_frame', '', "the tracker's base frame, the pose's child frame in tf ('': "
           '<ns>/base_link)'),
    P.text('world_file', '', "a world file (config/worlds/*.yaml format): unless ~geofence "
           "is given, the geofence is the room its walls enclose around the middle of its "
           "boxes' extent, ~geofence_margin in ('': none)"),
    P.pos('action_feedback_period', 0.2, 'period of the actions\' feedback (sim time)', 's'),
    P.nonneg('geofence_margin', 0.2, "the geofence from ~world_file: this far inside the "
             "walls' inner faces", 'm'),
    P.flag('act_on_target', True, 'live: a command on each new target estimate, at once '
           '(the ~rate tick then fills in only when none came for 0.75 of its period)'),
] + tracker.SCHEMA.prefixed('') + HEALTH + STAMPS)


class FollowerNode(object):

    def __init__(self):
        p = node_params(SCHEMA)
        if p.world_file and not rospy.has_param('~geofence'):
            from vision_tracking.sim.world import load_world
            p['geofence'] = load_world(p.world_file, '~world_file').interior(p.geofence_margin)
            rospy.loginfo('trajectory_follower: geofence %s from %s'
                          % (', '.join('%.2f' % v for v in p.geofence), p.world_file))
        self.warn = Warnings('trajectory_follower')
        self.frame_id = p.map_frame
        self.cmd_pub = sync_publisher('cmd_vel', Twist)
        self.state_pub = rospy.Publisher('~state', String, queue_size=2, latch=True)
        self.wp_pub = rospy.Publisher('~waypoints', Path, queue_size=1, latch=True)
        self.reached_pub = rospy.Publisher('~reached', Int32, queue_size=5, latch=True)
        self.setpoint_pub = sync_publisher('~setpoint', PointStamped)
        self.reference_pub = sync_publisher('~reference', Vector3Stamped)
        self.target_pub = sync_publisher('~target', PoseWithCovarianceStamped)
        self.marker_pub = rospy.Publisher('~state_marker', Marker, queue_size=2, latch=True)
        ns = rospy.get_namespace().strip('/')
        self.base_frame = p.base_frame or ('%s/base_link' % ns if ns else 'base_link')
        self.target_z = 0.0              # m: the latest target position's height
        self.estimates = 0               # target estimates taken (live)
        self.act_on_target = p.act_on_target and p.mode == 'live'
        self.period = 1.0 / p.rate
        self.target_cmd_t = None         # sim time of the last command made on an estimate
        self.ctl = TrackerController(p.section(''), on_state=self.on_state,
                                     on_waypoints=self.on_waypoints,
                                     on_reached=self.on_reached, warn=self.warn)
        self.lock = threading.Lock()
        from vision_tracking.nodes.follower_actions import FollowerActions
        self.actions = FollowerActions(self, p.action_feedback_period)
        self.health = h = Health('trajectory_follower', p, self.warn, self.state)
        self.poses = TfPoses(p.map_frame, self.base_frame, self.on_pose, h, p.pose_timeout)
        self.subs = [h.subscribe('localization_ok', Bool, self.on_ok, queue_size=5,
                                 timeout=p.localization_timeout, once_heard=True)]
        self.subs.append(h.subscribe('target_state', String, self.on_target_state,
                                     queue_size=5, required=False))
        if p.mode == 'paper':
            self.subs.append(h.subscribe('desired_point', PointStamped, self.on_point,
                                         queue_size=50, required=False))
        else:
            self.subs.append(h.subscribe('target_position', PointStamped, self.on_target,
                                         queue_size=5, timeout=p.live_timeout,
                                         required=False))
        self.services = [rospy.Service('~' + name, Trigger, self.service(name))
                         for name in ('start', 'stop', 'reset')]
        self.reconfigure = None
        if p.mode == 'live':
            from vision_tracking.control.live import LiveController
            from vision_tracking.nodes.reconfigure import Reconfigure
            names = ['live_' + n for n in LiveController.TUNABLE]
            self.reconfigure = Reconfigure(SCHEMA, names, {n: p[n] for n in names},
                                           self.on_reconfigure)
        self.timer = rospy.Timer(rospy.Duration(1.0 / p.rate), quiet_at_shutdown(self.tick))
        rospy.on_shutdown(self.on_shutdown)

    def on_reconfigure(self, changes):
        with self.lock:
            self.ctl.live.tune({k[len('live_'):]: v for k, v in changes.items()})

    def on_shutdown(self):
        """A last zero cmd_vel: the vehicle brakes now instead of flying on the last command
        until the flight controller's timeout (hector's: 0.5 s) notices the silence."""
        with self.lock:
            self.ctl.stop()
        self.cmd_pub.publish(Twist())
        rospy.rostime.wallsleep(0.2)      # the publisher's thread sends it
    def service(self, name):
        def call(req):
            with self.lock:
                {'start': self.ctl.start, 'stop': self.ctl.stop, 'reset': self.ctl.restart}[name]()
                return TriggerResponse(True, 'state: %s' % self.ctl.state)
        return call

    def state(self):
        c = self.ctl
        level = WARN if c.state in ('holding', 'stopped') else OK
        pose = c.pose_
        return level, c.state, [
            ('pose [m]', '-' if pose is None else '(%.3f, %.3f, %.3f)' % pose[1:4]),
            ('localization ok', c.loc_ok)]

    # -- what the controller says ---------------------------------------------
    def on_state(self, state, why):
        self.state_pub.publish(String(state))
        self.marker_pub.publish(conv.marker_msg(
            self.base_frame, rospy.Time(0), Marker.TEXT_VIEW_FACING, (0.0, 0.0, 0.6),
            (0.0, 0.0, 0.25), (0.1, 0.1, 0.1, 1.0), ns='follower_state', text=state))
        rospy.loginfo('trajectory_follower: %s%s' % (state, (' (%s)' % why) if why else ''))

    def on_waypoints(self, frames, altitude):
        pts = [(x, y, altitude) for x, y in frames]
        self.wp_pub.publish(conv.path_msg(self.frame_id, rospy.Time.now(), pts))
        self.reached_pub.publish(Int32(0))

    def on_reached(self, i, n):
        rospy.loginfo('trajectory_follower: waypoint %d/%d reached' % (i, n))
        self.reached_pub.publish(Int32(i))

    # -- inputs ----------------------------------------------------------------
    def on_pose(self, t, pos, quat):
        if self.health.fresh(t, 'pose'):
            with self.lock:
                self.ctl.pose(t, pos, yaw_of_quat(quat))

    def on_ok(self, m):
        self.ctl.localization(m.data, rospy.get_time())

    def on_point(self, m):
        try:
            t, xyz = conv.point_arrays(m)
        except ValueError as e:
            return self.warn('desired point dropped: %s' % e)
        if not self.health.fresh(t, 'desired point'):
            return
        if self.ctl.path is None:
            self.frame_id = m.header.frame_id or 'map'
        self.ctl.desired_point(t, xyz[:2], self.now())

    def now(self):
        """Sim time: this node's clock, or the latest pose's stamp when that is later (the
        /clock connection may come after the run's start)."""
        pose = self.ctl.pose_
        return max(rospy.get_time(), pose[0] if pose else 0.0)

    def on_target_state(self, m):
        self.actions.target_state(m.data)
        if self.ctl.mode == 'paper':
            self.ctl.target_state(m.data, self.now())

    def on_target(self, m):
        try:
            t, xyz = conv.point_arrays(m)
        except ValueError as e:
            return self.warn('target position dropped: %s' % e)
        if self.health.fresh(t, 'target position'):
            with self.lock:
                self.estimates += int(bool(self.ctl.target(t, xyz[:2])))
                self.target_z = float(xyz[2])
            if self.act_on_target:
                self.tick(None, on_target=t)

    def tick(self, event, on_target=None):
        """One command: at the timer (``event``), or on a target estimate stamped
        ``on_target`` (s; the command's time is then not before it: /clock comes at 50 Hz
        and may lag the estimate's stamp)."""
        with self.lock:
            now = rospy.get_time()
            if on_target is not None:
                now = max(now, on_target)
                self.target_cmd_t = now
            elif self.act_on_target and self.target_cmd_t is not None and \
                    -self.period <= now - self.target_cmd_t < 0.75 * self.period:
                return                   # an estimate just made the command
            cmd = self.ctl.step(now)
            live = self.ctl.live if self.ctl.state == 'live' else None
            aim = None if live is None or live.setpoint is None else live.setpoint.copy()
            ref = None if live is None or live.v_ref is None else live.v_ref.copy()
            alt = self.ctl.altitude if self.ctl.altitude is not None else 0.0
            f = self.ctl.live.filter if self.ctl.mode == 'live' else None
            filt = None if f is None or f.t is None else \
                (f.predict(now)[0], f.P[:2, :2].copy())
        if cmd is not None:
            self.cmd_pub.publish(conv.twist_msg(*cmd))
        if aim is not None and ref is not None:
            # made on an estimate: its stamp (which image the command came from: a latency
            # can be traced); else the tick's time
            stamp = rospy.Time.from_sec(on_target if on_target is not None else now)
            self.setpoint_pub.publish(conv.point_stamped_msg(
                self.frame_id, stamp, (aim[0], aim[1], alt)))
            r = Vector3Stamped()
            r.header.stamp, r.header.frame_id = stamp, self.frame_id
            r.vector.x, r.vector.y = float(ref[0]), float(ref[1])
            self.reference_pub.publish(r)
        if filt is not None and self.target_pub.get_num_connections():
            m = PoseWithCovarianceStamped()
            m.header.stamp, m.header.frame_id = rospy.Time.from_sec(now), self.frame_id
            m.pose.pose.position.x, m.pose.pose.position.y = (float(v) for v in filt[0])
            m.pose.pose.position.z = self.target_z
            m.pose.pose.orientation.w = 1.0
            cov = [0.0] * 36
            cov[0], cov[1], cov[6], cov[7] = (float(v) for v in filt[1].reshape(-1))
            m.pose.covariance = cov
            self.target_pub.publish(m)


def main():
    start('trajectory_follower', FollowerNode)
