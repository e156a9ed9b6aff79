"""trajectory_follower: the tracker's cmd_vel, in the paper's mode or live.

Runs in the tracker's namespace.
Subscribes: slam_out_pose (geometry_msgs/PoseStamped): the current pose cp (from the
            scan matcher); localization_ok (std_msgs/Bool)
            desired_point (geometry_msgs/PointStamped, paper mode), target_position
            (geometry_msgs/PointStamped, live mode)
            target_state (std_msgs/String; remap to the target driver's ~state): the
            paper mode's capture window (running .. done), with ~capture = driver
Publishes:  cmd_vel (geometry_msgs/Twist, yaw-aligned frame) at ~rate
            ~state (std_msgs/String, latched): capturing | following | done | live |
            holding
            ~waypoints (nav_msgs/Path, latched): the desired points of paper mode
            ~reached (std_msgs/Int32, latched): waypoints reached so far
Params (config/paper.yaml and config/live.yaml, section trajectory_follower):
  ~mode (paper)             paper | live
  ~rate (20 Hz)             command rate (>= 20)
  ~n_frames (23)            N: frames of the target's lap that make the desired trajectory
  ~capture (driver)         driver: the window of target_state running..done |
                            duration: ~capture_duration s from the first desired_point
  ~capture_duration (30 s)
  ~kp (0.5), ~ki (0.002), ~kd (0.0005)   the paper's per-axis PID (velocity per error)
  ~tolerant_radius (0.1 m)  move on to the next point when |e| < this
  ~max_speed (1.0 m/s)      saturation of the horizontal command
  ~max_accel (1.5 m/s^2)    rate limit of the horizontal command (keeps the tilt, and so
                            the lidar's view of the walls, moderate)
  ~altitude (-1)            m; held constant (< 0: the altitude of the first pose)
  ~kz (1.0 1/s), ~kyaw (1.0 1/s)   altitude and yaw hold
  ~live_kp (1.2), ~live_ki (0.0), ~live_kd (0.05), ~live_max_speed (1.5 m/s),
  ~feedforward (1.0), ~target_timeout (0.5 s), ~lead (0.0 s)
                            live mode: the position loop over the target's velocity
  ~target_noise (0.01 m), ~target_accel_psd (1.0 m^2/s^3), ~target_gate (0.5 m)
                            live: the target's constant-velocity Kalman filter
  ~velocity_gain (0.0)      live: inner loop on the tracker's own velocity (from its poses),
                            u = v_ref + gain (v_ref - v); makes up for the vehicle's lag
  ~pose_filter (0.3)        live: smoothing (0..1) of that velocity, per pose
  ~approach_accel (0 m/s^2) live: closing speed <= sqrt(2 a |e|), no overshoot (0: off)
  ~vehicle_lag (0 s)        live: the vehicle's velocity time constant (hector: 1/kp of its
                            velocity loop), fed forward: cmd += lag * d(v_ref)/dt
"""
import math

import numpy as np
import rospy
from geometry_msgs.msg import PointStamped, PoseStamped, Twist
from nav_msgs.msg import Path
from std_msgs.msg import Bool, Int32, String

from vision_tracking.config import ConfigError, non_negative, one_of, positive
from vision_tracking.following import LiveFollower, PointToPoint, pick_frames, world_to_body
from vision_tracking.geometry import yaw_of_quat
from vision_tracking.nodes.common import mark_window, node_params, quiet_at_shutdown, start

DEFAULTS = {'mode': 'paper', 'rate': 20.0, 'n_frames': 23, 'capture': 'driver',
            'capture_duration': 30.0, 'kp': 0.5, 'ki': 0.002, 'kd': 0.0005,
            'tolerant_radius': 0.1, 'max_speed': 1.0, 'altitude': -1.0, 'kz': 1.0,
            'kyaw': 1.0, 'live_kp': 1.2, 'live_ki': 0.0, 'live_kd': 0.05,
            'live_max_speed': 1.5, 'feedforward': 1.0, 'target_noise': 0.01,
            'target_accel_psd': 1.0, 'target_gate': 0.5,
            'target_timeout': 0.5, 'lead': 0.0, 'max_accel': 1.5, 'velocity_gain': 0.0,
            'pose_filter': 0.3, 'approach_accel': 0.0, 'vehicle_lag': 0.0}


class FollowerNode(object):

    def __init__(self):
        p = node_params(DEFAULTS, 'trajectory_follower')
        self.p = p
        self.mode = one_of('~mode', p['mode'], ('paper', 'live'))
        rate = positive('~rate', p['rate'])
        if rate < 20.0:
            raise ConfigError('~rate must be >= 20 Hz, got %r' % p['rate'])
        n = p['n_frames']
        if not isinstance(n, int) or n < 2:
            raise ConfigError('~n_frames must be an integer >= 2, got %r' % (n,))
        self.capture = one_of('~capture', p['capture'], ('driver', 'duration'))
        self.capture_duration = positive('~capture_duration', p['capture_duration'])
        self.kz = non_negative('~kz', p['kz'])
        self.kyaw = non_negative('~kyaw', p['kyaw'])
        self.altitude = float(p['altitude'])
        self.max_accel = positive('~max_accel', p['max_accel'])
        self.v_prev = np.zeros(2)
        # build the controllers now so that bad gains stop the node at start
        PointToPoint([[0.0, 0.0]], p['kp'], p['ki'], p['kd'], p['tolerant_radius'],
                     p['max_speed'])
        self.live = LiveFollower(
            kp=p['live_kp'], ki=p['live_ki'], kd=p['live_kd'], max_speed=p['live_max_speed'],
            feedforward=p['feedforward'], target_noise=p['target_noise'],
            target_accel_psd=p['target_accel_psd'], target_gate=p['target_gate'],
            timeout=p['target_timeout'], lead=p['lead'], velocity_gain=p['velocity_gain'],
            pose_filter=p['pose_filter'], approach_accel=p['approach_accel'],
            max_accel=self.max_accel, lag=p['vehicle_lag'])
        self.pose = None                 # (t, x, y, z, yaw)
        self.loc_ok = True
        self.path = None
        self.window = [None, None]       # capture window (sim s)
        self.first_path_t = None
        self.ptp = None
        self.yaw_hold = None
        self.hold_xy = None
        self.state = None
        self.last_t = None
        self.cmd_pub = rospy.Publisher('cmd_vel', Twist, queue_size=10)
        self.state_pub = rospy.Publisher('~state', String, queue_size=2, latch=True)
        self.wp_pub = rospy.Publisher('~waypoints', Path, queue_size=1, latch=True)
        self.reached_pub = rospy.Publisher('~reached', Int32, queue_size=5, latch=True)
        self.set_state('capturing' if self.mode == 'paper' else 'live')
        self.subs = [rospy.Subscriber('slam_out_pose', PoseStamped, self.on_pose, queue_size=5),
                     rospy.Subscriber('localization_ok', Bool, self.on_ok, queue_size=5)]
        if self.mode == 'paper':
            self.subs += [rospy.Subscriber('desired_point', PointStamped, self.on_point,
                                           queue_size=50),
                          rospy.Subscriber('target_state', String, self.on_target_state,
                                           queue_size=5)]
        else:
            self.subs.append(rospy.Subscriber('target_position', PointStamped, self.on_target,
                                              queue_size=5))
        self.timer = rospy.Timer(rospy.Duration(1.0 / rate), quiet_at_shutdown(self.tick))

    def set_state(self, s, why=''):
        if s != self.state:
            self.state = s
            self.hold_xy = None          # a hold starts where the vehicle is now
            self.state_pub.publish(String(s))
            rospy.loginfo('trajectory_follower: %s%s' % (s, (' (%s)' % why) if why else ''))

    # -- inputs ----------------------------------------------------------------
    def on_pose(self, m):
        q, pp = m.pose.orientation, m.pose.position
        vals = [pp.x, pp.y, pp.z, q.x, q.y, q.z, q.w]
        if not all(math.isfinite(v) for v in vals):
            rospy.logwarn_throttle(5.0, 'trajectory_follower: non-finite pose dropped')
            return
        self.pose = (m.header.stamp.to_sec(), pp.x, pp.y, pp.z, yaw_of_quat(vals[3:]))
        self.live.pose(self.pose[0], (pp.x, pp.y))
        if self.yaw_hold is None:
            self.yaw_hold = self.pose[4]
        if self.altitude < 0:
            self.altitude = pp.z

    def on_ok(self, m):
        self.loc_ok = bool(m.data)

    def on_point(self, m):
        if not (math.isfinite(m.point.x) and math.isfinite(m.point.y)):
            return
        if self.path is None:
            self.path = []
            self.frame_id = m.header.frame_id or 'map'
            self.first_path_t = rospy.get_time()
        if len(self.path) < 100000:
            self.path.append((m.header.stamp.to_sec(), m.point.x, m.point.y))

    def on_target_state(self, m):
        mark_window(self.window, m.data, 'running')

    def on_target(self, m):
        if not (math.isfinite(m.point.x) and math.isfinite(m.point.y)):
            return
        self.live.target(m.header.stamp.to_sec(), [m.point.x, m.point.y])

    # -- paper mode: capture, then point to point ------------------------------
    def capture_done(self, now):
        if self.path is None:
            return False
        if self.capture == 'driver':
            return self.window[1] is not None
        return now - self.first_path_t >= self.capture_duration

    def start_following(self):
        _, x0, y0, _, _ = self.pose
        t0, t1 = self.window if self.capture == 'driver' else (None, None)
        pts = [(x, y) for t, x, y in self.path
               if (t0 is None or t >= t0 - 1e-6) and (t1 is None or t <= t1 + 1e-6)]
        if len(pts) < 2:
            rospy.logwarn_throttle(5.0, 'trajectory_follower: only %d desired points in the '
                                   'capture window; waiting' % len(pts))
            return
        frames = pick_frames(pts, self.p['n_frames'])
        # the desired trajectory starts where the tracker is: the displacements count from
        # the first of the N frames (the target may have flown to its path's start first)
        frames = frames - frames[0] + np.array([x0, y0])
        waypoints = frames[1:]          # frame 1 is the initial position: N-1 targets
        p = self.p
        self.ptp = PointToPoint(waypoints, p['kp'], p['ki'], p['kd'], p['tolerant_radius'],
                                p['max_speed'], on_reached=self.on_reached)
        wp = Path()
        wp.header.frame_id = self.frame_id
        wp.header.stamp = rospy.Time.now()
        for x, y in frames:
            ps = PoseStamped()
            ps.header = wp.header
            ps.pose.position.x, ps.pose.position.y, ps.pose.position.z = x, y, self.altitude
            ps.pose.orientation.w = 1.0
            wp.poses.append(ps)
        self.wp_pub.publish(wp)
        self.reached_pub.publish(Int32(0))
        self.set_state('following', '%d frames, %d waypoints' % (len(frames), len(waypoints)))

    def on_reached(self, i, n):
        rospy.loginfo('trajectory_follower: waypoint %d/%d reached' % (i, n))
        self.reached_pub.publish(Int32(i))

    # -- the loop --------------------------------------------------------------
    def tick(self, event):
        now = rospy.get_time()
        dt = 0.0 if self.last_t is None else now - self.last_t
        self.last_t = now
        if self.pose is None:
            return
        _, x, y, z, yaw = self.pose
        vxy = np.zeros(2)
        if not self.loc_ok:
            # no trustworthy pose: brake (zero velocity) and say so
            if self.mode == 'live' or self.state == 'following':
                self.set_state('holding', 'localization lost')
            self.v_prev = np.zeros(2)
            self.publish(0.0, 0.0, 0.0, 0.0)
            return
        if self.mode == 'paper':
            if self.state == 'capturing' and self.capture_done(now):
                self.start_following()
            if self.state == 'holding':
                self.set_state('following', 'localization back')
            if self.state == 'following':
                vxy = self.ptp.update((x, y), dt)
                if self.ptp.done:
                    self.set_state('done', 'all %d waypoints reached' % len(self.ptp.waypoints))
            if self.state in ('capturing', 'done'):
                vxy = self.hold((x, y))
        else:
            v = self.live.update((x, y), now, dt)
            if v is None:
                if self.state != 'holding':
                    self.live.reset()
                self.set_state('holding', 'target lost' if self.live.last else 'no target yet')
                vxy = self.hold((x, y))
            else:
                self.set_state('live', 'following the target')
                vxy = v
        # acceleration limit: a gentle tilt keeps the lidar on the walls (live following
        # limits its reference velocity itself)
        if dt > 0 and self.state != 'live':
            dv = vxy - self.v_prev
            n = np.linalg.norm(dv)
            if n > self.max_accel * dt:
                vxy = self.v_prev + dv * (self.max_accel * dt / n)
        self.v_prev = np.asarray(vxy, dtype=float)
        vz = self.kz * (self.altitude - z)
        dyaw = math.atan2(math.sin(self.yaw_hold - yaw), math.cos(self.yaw_hold - yaw))
        self.publish(vxy[0], vxy[1], vz, self.kyaw * dyaw, yaw)

    def hold(self, xy):
        if self.hold_xy is None:
            self.hold_xy = np.array(xy)
        e = self.hold_xy - np.asarray(xy)
        return np.clip(0.8 * e, -0.5, 0.5)

    def publish(self, vx, vy, vz, wz, yaw=0.0):
        bx, by = world_to_body(vx, vy, yaw)
        m = Twist()
        m.linear.x, m.linear.y, m.linear.z, m.angular.z = bx, by, vz, wz
        self.cmd_pub.publish(m)


def main():
    start('trajectory_follower', FollowerNode)
