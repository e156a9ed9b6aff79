"""trajectory_follower's actions against a kinematic stand-in for the vehicle: the test
integrates cmd_vel into the pose it publishes on /tf (map -> <ns>/base_link, yaw 0 so the
yaw-aligned command is the world's). Each action driven to success, and track_target
preempted: the follower hovers (zero command). Wall clock (no /clock)."""
import math
import threading
import time

import pytest

from conftest import node_process, tf_pose, wait_for
from vision_tracking.control import waypoints
from vision_tracking.control.states import FollowerState as S


class Vehicle(object):
    """A point that moves at the last cmd_vel, published on /tf at 50 Hz; a target
    position ``target`` (x, y) published with each pose when set."""

    def __init__(self, ns, x=0.0, y=0.0):
        import rospy
        from geometry_msgs.msg import PointStamped, Twist
        from tf2_msgs.msg import TFMessage
        self.ns, self.xy, self.v, self.target = ns, [x, y], (0.0, 0.0), None
        self.speeds = []                 # (wall s, |v| m/s) of each command
        self.tf = rospy.Publisher('/tf', TFMessage, queue_size=10)
        self.tpos = rospy.Publisher('/%s/target_position' % ns, PointStamped, queue_size=10)
        self.sub = rospy.Subscriber('/%s/cmd_vel' % ns, Twist, self.on_cmd, queue_size=10)
        self.stop = False
        self.thread = threading.Thread(target=self.run, daemon=True)
        self.thread.start()

    def on_cmd(self, m):
        self.v = (m.linear.x, m.linear.y)
        self.speeds.append((time.time(), math.hypot(*self.v)))

    def run(self):
        import rospy
        from geometry_msgs.msg import PointStamped
        while not self.stop:
            self.xy = [self.xy[0] + 0.02 * self.v[0], self.xy[1] + 0.02 * self.v[1]]
            now = rospy.Time.now()
            msg = tf_pose(now, '%s/base_link' % self.ns)
            msg.transforms[0].transform.translation.x = self.xy[0]
            msg.transforms[0].transform.translation.y = self.xy[1]
            self.tf.publish(msg)
            if self.target is not None:
                t = PointStamped()
                t.header.stamp, t.header.frame_id = now, 'map'
                t.point.x, t.point.y, t.point.z = self.target[0], self.target[1], 0.3
                self.tpos.publish(t)
            time.sleep(0.02)


@pytest.fixture
def live_follower(master, ros_node):
    yield from node_process(master, 'trajectory_follower', '__ns:=/act_live', '_mode:=live',
                            '_action_feedback_period:=0.1')


@pytest.fixture
def paper_follower(master, ros_node):
    yield from node_process(master, 'trajectory_follower', '__ns:=/act_paper', '_mode:=paper',
                            '_action_feedback_period:=0.1')


def test_track_target_succeeds_and_a_preempted_goal_hovers(live_follower):
    import actionlib
    from vision_tracking.msg import TrackTargetAction, TrackTargetGoal
    v = Vehicle('act_live')
    v.target = (0.5, 0.0)
    client = actionlib.SimpleActionClient('/act_live/trajectory_follower/track_target',
                                          TrackTargetAction)
    assert client.wait_for_server(timeout=__import__('rospy').Duration(30))
    # a goal whose duration is not a time is refused, and the goal it preempted does not
    # stop the follower (only a cancel does)
    client.send_goal(TrackTargetGoal(duration=0.0))
    time.sleep(0.5)
    client.send_goal(TrackTargetGoal(duration=float('nan')))
    assert client.wait_for_result(__import__('rospy').Duration(10))
    assert client.get_state() == actionlib.GoalStatus.ABORTED
    assert client.get_result().state == S.LIVE, client.get_result()
    v.target = (v.xy[0] + 0.4, v.xy[1] + 0.3)     # 0.5 m ahead, off both axes
    time.sleep(0.2)
    feedback, truth = [], []         # each feedback; the stand-in's own distance then

    def on_feedback(f):
        feedback.append(f)
        truth.append(math.hypot(v.target[0] - v.xy[0], v.target[1] - v.xy[1]))
    client.send_goal(TrackTargetGoal(duration=3.0), feedback_cb=on_feedback)
    assert client.wait_for_result(__import__('rospy').Duration(20))
    r = client.get_result()
    assert client.get_state() == actionlib.GoalStatus.SUCCEEDED
    assert r.success and r.state == S.STOPPED and 2.9 <= r.duration < 4.0
    assert r.in_view_fraction > 0.9 and r.estimates > 50
    # the tracker flew to the target 0.5 m away: the error shrank from 0.5 m
    assert feedback[0].tracking_error_m > 0.3 and feedback[-1].tracking_error_m < 0.1
    assert r.tracking_error_max_m >= r.tracking_error_rms_m > 0.0
    assert len(feedback) >= 10 and all(f.target_in_view for f in feedback[3:])
    # each feedback's tracking error is the ground truth's distance (the vehicle moves at
    # most ~0.5 m/s: 20 ms of tf age and the feedback's delivery; measured 1.1 mm)
    off = [abs(f.tracking_error_m - d) for f, d in zip(feedback, truth)]
    print('feedback against ground truth: worst %.4f m over %d' % (max(off), len(off)))
    assert max(off) < 0.01, off
    # the elapsed time each feedback reports is the goal's (0.1 s period, in order)
    el = [f.elapsed for f in feedback]
    assert el == sorted(el) and el[0] < 0.3 and 2.7 <= el[-1] <= 3.3, el
    # a goal preempted while the tracker flies: stopped, zero command within 2 s
    v.target = (v.xy[0] + 1.5, v.xy[1])
    client.send_goal(TrackTargetGoal(duration=0.0))
    assert wait_for(lambda: v.speeds and v.speeds[-1][1] > 0.3, 10), v.speeds[-3:]
    t_cancel = time.time()
    client.cancel_goal()
    assert client.wait_for_result(__import__('rospy').Duration(10))
    assert client.get_state() == actionlib.GoalStatus.PREEMPTED
    assert client.get_result().state == S.STOPPED
    assert wait_for(lambda: v.speeds[-1][1] < 0.1 and v.speeds[-1][0] > t_cancel, 2.0), \
        v.speeds[-3:]
    xy = list(v.xy)
    time.sleep(1.0)
    assert math.hypot(v.xy[0] - xy[0], v.xy[1] - xy[1]) < 0.1
    v.stop = True


def test_follow_path_reaches_its_waypoints(paper_follower):
    import actionlib
    import rospy
    from geometry_msgs.msg import PoseStamped
    from vision_tracking.msg import FollowPathAction, FollowPathGoal
    v = Vehicle('act_paper')
    client = actionlib.SimpleActionClient('/act_paper/trajectory_follower/follow_path',
                                          FollowPathAction)
    assert client.wait_for_server(timeout=rospy.Duration(30))
    goal = FollowPathGoal()
    for x, y in ((0.6, 0.0), (0.6, 0.6)):
        p = PoseStamped()
        p.header.frame_id = 'map'
        p.pose.position.x, p.pose.position.y, p.pose.orientation.w = x, y, 1.0
        goal.path.poses.append(p)
    feedback, at = [], []            # each feedback; the stand-in's position then

    def on_feedback(f):
        feedback.append(f)
        at.append(tuple(v.xy))
    time.sleep(1.0)                      # the follower has a pose
    client.send_goal(goal, feedback_cb=on_feedback)
    assert client.wait_for_result(rospy.Duration(40))
    assert client.get_state() == actionlib.GoalStatus.SUCCEEDED, client.get_goal_status_text()
    r = client.get_result()
    assert r.success and (r.waypoints_reached, r.waypoints) == (2, 2)
    assert [f.waypoint for f in feedback] == sorted(f.waypoint for f in feedback)
    assert feedback[0].waypoint == 0 and feedback[0].waypoints == 2
    # a waypoint the feedback counts as reached is one the vehicle has been at: the first
    # feedback that counts (0.6, 0) finds the vehicle within the tolerant radius of it
    radius = waypoints.SCHEMA.defaults()['tolerant_radius']      # the follower's default
    first = next(i for i, f in enumerate(feedback) if f.waypoint >= 1)
    near = math.hypot(at[first][0] - 0.6, at[first][1])
    print('feedback against ground truth: %.3f m from the waypoint it counted' % near)
    assert near < radius + 0.05, (near, at[first])       # measured 0.095 m
    assert all(f.waypoint == 0 for f in feedback[:first])
    assert math.hypot(v.xy[0] - 0.6, v.xy[1] - 0.6) < 0.3
    v.stop = True
