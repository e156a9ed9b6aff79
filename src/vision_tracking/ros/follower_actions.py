"""trajectory_follower's actions (actionlib), for a mission executive (SMACH, a behaviour
tree, a script): the job with feedback and a result, not a latched JSON string.

~track_target (vision_tracking/TrackTargetAction, live mode): follow the target for
            ``duration`` s of sim time (0: until the target's path is done: the driver's
            state on ``target_state``); feedback every ~action_feedback_period (state,
            tracking error estimate, target in view); result: the error's RMS and max over
            the goal, the share in view, the estimates taken
~follow_path (vision_tracking/FollowPathAction, paper mode): the goal's path point to
            point (empty: capture the target's lap again, as the paper); feedback:
            waypoint i of N; result: waypoints reached
Services ~start, ~stop, ~reset (std_srvs/Trigger): go on, hover where it is, capture again.
Paper mode's progress (:class:`Progress`) is kept in ~progress for a restarted follower.
An error not known (no pose or no target estimate yet) is -1 (never a non-finite value).
A cancelled goal stops the follower: it brakes and hovers where it is (state stopped)
until a new goal or ~start. Only one goal at a time: a new one preempts the current
without stopping (a new goal with a duration that is not a time is refused: aborted).
"""
import math

import actionlib
import rospy
from std_srvs.srv import Trigger, TriggerResponse

from vision_tracking.control.states import FollowerState as S
from vision_tracking.msg import (FollowPathAction, FollowPathFeedback, FollowPathResult,
                                 TrackTargetAction, TrackTargetFeedback, TrackTargetResult)


class Progress(object):
    """Paper mode's progress (PaperTracker.progress) in ``~progress`` on the parameter
    server, written when it changed (the path made, a waypoint reached; ``update()`` per
    command), and taken up at start from ``saved`` (the param's value; the launch sets it
    empty): a respawned follower resumes at its first unreached waypoint."""

    def __init__(self, ctl, saved):
        self.ctl, self.last = ctl, None
        if saved:
            if ctl.resume(saved):
                self.last = ctl.progress()
            else:
                rospy.logwarn('trajectory_follower: ~progress ignored: not a progress (%r)'
                              % (saved[:6],))

    def update(self):
        now = self.ctl.progress()
        if now is not None and now != self.last:
            self.last = now
            rospy.set_param('~progress', now)


def services(node):
    """~start, ~stop and ~reset of FollowerNode ``node`` (its ``ctl`` under its ``lock``)."""
    def service(name):
        def call(req):
            with node.lock:
                {'start': node.ctl.start, 'stop': node.ctl.stop,
                 'reset': node.ctl.restart}[name]()
                return TriggerResponse(True, 'state: %s' % node.ctl.state)
        return call
    return [rospy.Service('~' + name, Trigger, service(name))
            for name in ('start', 'stop', 'reset')]


class FollowerActions(object):
    """The action servers of a FollowerNode ``node`` (its ``ctl`` and ``lock``)."""

    def __init__(self, node, period):
        self.node, self.period = node, period
        self.target_done = False         # the target driver said 'done' (live mode)
        if node.ctl.mode == 'live':
            self.server = actionlib.SimpleActionServer('~track_target', TrackTargetAction,
                                                       self.track, auto_start=False)
        else:
            self.server = actionlib.SimpleActionServer('~follow_path', FollowPathAction,
                                                       self.follow, auto_start=False)
        self.server.start()

    def target_state(self, state):
        self.target_done = state == 'done'

    def _wait(self):
        """One feedback period (sim time); False when the goal is preempted or ROS ends.
        A cancel stops the follower (it hovers); a new goal preempting this one does not
        (the new goal takes over, or, refused, leaves the follower as it was)."""
        try:
            rospy.sleep(self.period)
        except rospy.ROSInterruptException:      # shutdown, or time went back (a bag)
            return False
        if self.server.is_preempt_requested() or rospy.is_shutdown():
            if not self.server.is_new_goal_available():
                with self.node.lock:
                    self.node.ctl.stop()
            return False
        return True

    def track(self, goal):
        ctl, lock = self.node.ctl, self.node.lock
        if not (goal.duration >= 0 and math.isfinite(goal.duration)):
            return self.server.set_aborted(TrackTargetResult(state=ctl.state),
                                           'duration %r is not a time' % goal.duration)
        with lock:
            ctl.start()
            n0 = self.node.estimates
        t0 = rospy.get_time()
        self.target_done = False
        errors, in_view, ticks = [], 0, 0
        result = TrackTargetResult()
        while True:
            if not self._wait():
                result.state = ctl.state
                self._fill(result, t0, errors, in_view, ticks, self.node.estimates - n0)
                return self.server.set_preempted(result, 'preempted: hovering')
            now = rospy.get_time()
            with lock:
                err, view = self.error(now)
            ticks += 1
            in_view += int(view)
            if err is not None:
                errors.append(err)
            self.server.publish_feedback(TrackTargetFeedback(
                state=ctl.state, tracking_error_m=err if err is not None else -1.0,
                target_in_view=view, elapsed=now - t0))
            if (goal.duration > 0 and now - t0 >= goal.duration) or \
                    (goal.duration == 0 and self.target_done):
                break
        with lock:
            ctl.stop()                   # the job is done: hover where it is
        result.state = ctl.state
        self._fill(result, t0, errors, in_view, ticks, self.node.estimates - n0)
        result.success = bool(errors) and result.in_view_fraction > 0.5
        self.server.set_succeeded(result, 'tracked for %.1f s' % result.duration)

    @staticmethod
    def _fill(result, t0, errors, in_view, ticks, seen):
        result.duration = rospy.get_time() - t0
        if errors:
            result.tracking_error_rms_m = math.sqrt(sum(e * e for e in errors) / len(errors))
            result.tracking_error_max_m = max(errors)
        else:
            result.tracking_error_rms_m = result.tracking_error_max_m = -1.0   # none
        result.in_view_fraction = in_view / ticks if ticks else 0.0
        result.estimates = seen

    def error(self, now):
        """(xy distance tracker -> the target filter's estimate now, or None; whether a
        target estimate is fresh)."""
        ctl = self.node.ctl
        live, pose = ctl.live, ctl.pose_
        view = live.last is not None and now - live.last[0] <= live.p.timeout
        f = live.filter
        if pose is None or f.t is None:
            return None, view
        xy = f.predict(now)[0]
        return math.hypot(float(xy[0]) - pose[1], float(xy[1]) - pose[2]), view

    def follow(self, goal):
        ctl, lock = self.node.ctl, self.node.lock
        pts = [(p.pose.position.x, p.pose.position.y) for p in goal.path.poses]
        with lock:
            if pts:
                ok = ctl.follow(pts)
            else:
                ctl.restart()
                ok = True
        if not ok:
            return self.server.set_aborted(FollowPathResult(), 'no pose yet, or a waypoint '
                                           'that is not finite')
        while True:
            if not self._wait():
                return self.server.set_preempted(self._path_result(), 'preempted: hovering')
            with lock:
                state = ctl.state
                n = len(ctl.ptp.waypoints) if ctl.ptp is not None else 0
                i = ctl.ptp.reached if ctl.ptp is not None else 0
            self.server.publish_feedback(FollowPathFeedback(waypoint=i, waypoints=n,
                                                            state=state))
            if state == S.DONE:
                return self.server.set_succeeded(self._path_result(), 'all %d waypoints '
                                                 'reached' % n)

    def _path_result(self):
        ctl = self.node.ctl
        n = len(ctl.ptp.waypoints) if ctl.ptp is not None else 0
        i = ctl.ptp.reached if ctl.ptp is not None else 0
        return FollowPathResult(success=n > 0 and i == n, waypoints_reached=i, waypoints=n)
