"""trajectory_follower: the tracker's cmd_vel, paper or live (control.tracker), in the
tracker's namespace; the reference is doc/nodes.md ("Following").
In:  tf ~map_frame -> ~base_frame (the pose), localization_ok (once heard), desired_point
     (paper), target_position (live), target_state; target_detection (live with
     ~live/occlusion_coast: images without the target, the camera alive)
Out: cmd_vel at ~rate, on the pose (a timer when none comes; live: on each estimate too;
     zero at shutdown), ~tick (each tick on the pose done, for the simulator's lockstep:
     ros.ticks), ~state, ~waypoints,
     ~reached, ~state_marker, live ~setpoint, ~reference, ~target; /diagnostics; ~progress
     (param: paper mode's, taken up by a restarted follower); services
     ~start, ~stop, ~reset; actions ~track_target, ~follow_path; live gains reconfigurable
"""
import threading

import rospy
from geometry_msgs.msg import PointStamped, PoseWithCovarianceStamped, Twist, Vector3Stamped
from nav_msgs.msg import Path
from std_msgs.msg import Bool, Int32, String
from visualization_msgs.msg import Marker

from vision_tracking import conversions as conv
from vision_tracking import params as P
from vision_tracking.control import safety, tracker
from vision_tracking.control.states import FollowerState as S
from vision_tracking.control.tracker import make_controller, tick_commands
from vision_tracking.geometry import yaw_of_quat
from vision_tracking.health import OK, WARN
from vision_tracking.msg import TargetDetection
from vision_tracking.ros.diagnostics import Health, Warnings
from vision_tracking.ros.lifecycle import quiet_at_shutdown, start
from vision_tracking.ros.params import HEALTH, STAMPS, node_params
from vision_tracking.ros.publishers import sync_publisher
from vision_tracking.ros.ticks import CountingPublisher, InputTicks
from vision_tracking.ros.transforms import TfPoses, base_frame

SCHEMA = P.Schema('trajectory_follower', [
    P.num('rate', 20.0, 'command rate', 'Hz', lo=20.0),
    P.text('map_frame', 'map', 'the frame of the pose and of the targets (REP-105)'),
    P.text('base_frame', '', "the tracker's base frame, the pose's child frame in tf ('': "
           '<ns>/base_link)'),
    P.pos('action_feedback_period', 0.2, 'period of the actions\' feedback (sim time)', 's'),
    P.items('progress', [], 'paper mode: where a restarted follower resumes (written by the '
            'node: altitude, yaw, waypoints reached, the frames; a launch sets it empty)'),
    P.flag('act_on_target', True, 'live: a command on each new target estimate, at once '
           '(the ~rate tick then fills in only when none came for ~fill_after periods)'),
    P.num('fill_after', 1.5, 'live, ~act_on_target: periods without an estimate before the '
          'tick commands (at least 1: below it, some timer phases make a second command '
          'between two estimates, which tracks worse); and periods without a tick on the '
          'pose before the timer makes one (localization lost, none yet)', '-', lo=1.0),
] + safety.WORLD.prefixed('') + tracker.SCHEMA.prefixed('') + HEALTH + STAMPS,
    renamed=tracker.SCHEMA.renamed)


class FollowerNode(object):

    def __init__(self):
        p = node_params(SCHEMA)
        if p.world_file and not rospy.has_param('~geofence'):
            p['geofence'] = safety.world_geofence(p.world_file, p.geofence_margin)
            rospy.loginfo('trajectory_follower: geofence %s from %s'
                          % (', '.join('%.2f' % v for v in p.geofence), p.world_file))
        self.warn = Warnings('trajectory_follower')
        self.frame_id = p.map_frame
        self.cmd_pub = CountingPublisher(sync_publisher('cmd_vel', Twist))
        self.state_pub = rospy.Publisher('~state', String, queue_size=2, latch=True)
        self.wp_pub = rospy.Publisher('~waypoints', Path, queue_size=1, latch=True)
        self.reached_pub = rospy.Publisher('~reached', Int32, queue_size=5, latch=True)
        self.setpoint_pub = sync_publisher('~setpoint', PointStamped)
        self.reference_pub = sync_publisher('~reference', Vector3Stamped)
        self.target_pub = sync_publisher('~target', PoseWithCovarianceStamped)
        self.marker_pub = rospy.Publisher('~state_marker', Marker, queue_size=2, latch=True)
        self.base_frame = base_frame(p.base_frame)
        self.target_z = 0.0              # m: the latest target position's height
        self.estimates = 0               # target estimates taken (live)
        self.act_on_target = p.act_on_target and p.mode == 'live'
        self.fill_after = p.fill_after
        self.period = 1.0 / p.rate
        self.target_cmd_t = None         # sim time of the last command made on an estimate
        self.ctl = make_controller(p.section(''), on_state=self.on_state,
                                     on_waypoints=self.on_waypoints,
                                     on_reached=self.on_reached, warn=self.warn)
        self.lock = threading.Lock()
        from vision_tracking.ros import follower_actions as fa
        self.actions = fa.FollowerActions(self, p.action_feedback_period)
        self.progress = fa.Progress(self.ctl, p.progress)
        self.health = h = Health('trajectory_follower', p, self.warn, self.state)
        self.pose_ticks = InputTicks(self.period, lambda: self.cmd_pub.count,
                                     'tf %s -> %s' % (p.map_frame, self.base_frame))
        self.pose_tick_at = None         # sim time (this node's clock) of the last one
        self.poses = TfPoses(p.map_frame, self.base_frame, self.on_pose, h, p.pose_timeout)
        self.subs = [
            h.subscribe('localization_ok', Bool, self.on_ok, queue_size=5,
                        timeout=p.localization_timeout, once_heard=True),
            h.subscribe('target_state', String, self.on_target_state, queue_size=5,
                        required=False),
            h.subscribe('desired_point', PointStamped, self.on_point, queue_size=50,
                        required=False) if p.mode == 'paper' else
            h.subscribe('target_position', PointStamped, self.on_target, queue_size=5,
                        timeout=p['live/timeout'], required=False)]
        if p.mode == 'live' and p['live/occlusion_coast'] > 0:
            self.subs.append(h.subscribe('target_detection', TargetDetection, self.on_detection,
                                         queue_size=5, required=False))
        self.services = fa.services(self)
        self.reconfigure = None
        if p.mode == 'live':
            from vision_tracking.control.live import LiveController
            from vision_tracking.ros.reconfigure import Reconfigure
            names = ['live/' + n for n in LiveController.TUNABLE]
            self.reconfigure = Reconfigure(SCHEMA, names, {n: p[n] for n in names},
                                           self.on_reconfigure)
        # the ticks on the pose (each at most every 1/~rate s of the poses' stamps: made on
        # that pose, not on whichever had come when a timer fired), and a timer that ticks
        # only when no pose made one for ~fill_after periods (localization lost, none yet)
        self.timer = rospy.Timer(rospy.Duration(1.0 / p.rate), quiet_at_shutdown(self.on_timer))
        rospy.on_shutdown(self.on_shutdown)

    def on_reconfigure(self, changes):
        with self.lock:
            self.ctl.live.tune({k[len('live/'):]: v for k, v in changes.items()})

    def on_shutdown(self):
        """A last zero cmd_vel: the vehicle brakes now instead of flying on the last command
        until the flight controller's timeout (hector's: 0.5 s) notices the silence."""
        with self.lock:
            self.ctl.stop()
        self.cmd_pub.publish(Twist())
        rospy.rostime.wallsleep(0.2)      # the publisher's thread sends it

    def state(self):
        c, pose = self.ctl, self.ctl.pose_
        return WARN if c.state in (S.HOLDING, S.STOPPED) else OK, c.state, [
            ('pose [m]', '-' if pose is None else '(%.3f, %.3f, %.3f)' % pose[1:4]),
            ('localization ok', c.loc_ok)]

    # -- what the controller says ---------------------------------------------
    def on_state(self, state, why):
        self.state_pub.publish(String(state))
        self.marker_pub.publish(conv.text_marker_msg(self.base_frame, state, 'follower_state'))
        rospy.loginfo('trajectory_follower: %s%s' % (state, (' (%s)' % why) if why else ''))

    def on_waypoints(self, frames, altitude):
        self.wp_pub.publish(conv.path_msg(self.frame_id, rospy.Time.now(),
                                          [(x, y, altitude) for x, y in frames]))
        self.reached_pub.publish(Int32(0))

    def on_reached(self, i, n):
        rospy.loginfo('trajectory_follower: waypoint %d/%d reached' % (i, n))
        self.reached_pub.publish(Int32(i))

    # -- inputs ----------------------------------------------------------------
    def on_pose(self, t, pos, quat):
        if self.health.fresh(t, 'pose'):
            with self.lock:
                self.ctl.pose(t, pos, yaw_of_quat(quat))
            if self.pose_ticks.due(t):
                try:
                    self.tick(None)
                finally:
                    self.pose_tick_at = rospy.get_time()
                    self.pose_ticks.done(t)

    def on_timer(self, event):
        if self.pose_tick_at is None or \
                rospy.get_time() - self.pose_tick_at >= self.fill_after * self.period:
            self.tick(event)

    def on_ok(self, m):
        self.ctl.localization(m.data, rospy.get_time())

    def on_point(self, m):
        got = self.health.point(m, 'desired point')
        if got is None:
            return
        t, xyz = got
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

    def on_detection(self, m):
        # an image without the target: the camera is alive, the target hidden
        if not m.found:
            with self.lock:
                self.ctl.no_target(self.now())

    def on_target(self, m):
        got = self.health.point(m, 'target position')
        if got is not None:
            with self.lock:
                self.estimates += int(bool(self.ctl.target(got[0], got[1][:2], self.now())))
                self.target_z = float(got[1][2])
            if self.act_on_target:
                self.tick(None, on_target=got[0])

    def tick(self, event, on_target=None):
        """One command: at the timer (``event``), or on a target estimate stamped
        ``on_target`` (s; the command's time is then not before it: /clock comes at 50 Hz
        and may lag the estimate's stamp)."""
        with self.lock:
            now = rospy.get_time()
            if on_target is not None:
                now = max(now, on_target)
                self.target_cmd_t = now
            elif self.act_on_target and not tick_commands(now, self.target_cmd_t,
                                                          self.period, self.fill_after):
                return                   # an estimate made the last command
            cmd = self.ctl.step(now)
            aim, ref, alt, filt = self.ctl.live_outputs(now)
            self.progress.update()
        if cmd is not None:
            self.cmd_pub.publish(conv.twist_msg(*cmd))
        if aim is not None and ref is not None:
            # made on an estimate: its stamp (which image the command came from: a latency
            # can be traced); else the tick's time
            stamp = rospy.Time.from_sec(on_target if on_target is not None else now)
            self.setpoint_pub.publish(conv.point_stamped_msg(
                self.frame_id, stamp, (aim[0], aim[1], alt)))
            self.reference_pub.publish(conv.vector3_stamped_msg(
                self.frame_id, stamp, (ref[0], ref[1], 0.0)))
        if filt is not None and self.target_pub.get_num_connections():
            self.target_pub.publish(conv.point_covariance_msg(
                self.frame_id, rospy.Time.from_sec(now), (*filt[0], self.target_z), filt[1]))


def main():
    start('trajectory_follower', FollowerNode)
