"""The input gates and watchdogs that every node shares (vision_tracking.health), and the
gates of the components: what cannot be true never enters a state."""
import math

import numpy as np
import pytest
from geometry_msgs.msg import Pose, TransformStamped

from vision_tracking import conversions as conv
from vision_tracking import health
from vision_tracking.control.safety import Envelope
from vision_tracking.control.tracker import make_controller
from vision_tracking.health import OK, WARN, StampGate, Steady, Streams
from vision_tracking.perception.target_localizer import (LocateError, TargetLocalizer,
                                                      check_intrinsics)

K = [554.0, 0.0, 320.0, 0.0, 554.0, 240.0, 0.0, 0.0, 1.0]


@pytest.mark.parametrize('t, now, ok', [
    (10.0, 10.0, True), (9.2, 10.0, True), (10.4, 10.0, True),
    (8.9, 10.0, False),              # 1.1 s old
    (10.6, 10.0, False),             # 0.6 s ahead
    (0.0, 10.0, False), (float('nan'), 10.0, False), (float('inf'), 10.0, False),
    (-5.0, 10.0, False),
    (123.0, 0.0, True),              # no clock yet: nothing judged
    (1.0, 1.2, True),                # the clock went back with the stamps (a bag loop)
])
def test_stamp_gate(t, now, ok):
    why = StampGate(max_age=1.0, max_lead=0.5).check(t, now)
    assert (why is None) == ok, why


def test_stamp_gate_params_checked():
    with pytest.raises(ValueError):
        StampGate(max_age=0.0, max_lead=0.5)


def test_a_required_stream_goes_stale_and_comes_back():
    s = Streams()
    s.add('scan', timeout=0.5)
    s.add('sonar', timeout=0.0)             # age reported, never judged
    s.add('initialpose', timeout=0.5, required=False)
    level, msg, _ = s.report(1.0)
    assert level == WARN and 'scan' in msg and 'sonar' not in msg and 'initialpose' not in msg
    for k in range(40):
        s.heard('scan', 1.0 + 0.025 * k)
    level, msg, values = s.report(2.0)
    assert level == OK, msg
    v = dict(values)
    assert v['scan age [s]'] == '0.025'
    level, msg, _ = s.report(2.6)          # 0.625 s without a scan
    assert level == WARN and msg == 'stale: scan'
    s.heard('scan', 2.65)
    assert s.report(2.7)[0] == OK


def test_the_rate_is_over_the_last_period_and_rejections_are_counted():
    s = Streams()
    s.add('image', timeout=0.5)
    s.report(0.0)
    for k in range(20):
        s.heard('image', 0.05 * k)
    s.reject('nan')
    _, _, values = s.report(1.0, rejected={'nan': 2, 'stamp': 1})
    v = dict(values)
    assert v['image rate [Hz]'] == '20.0'
    assert v['rejected messages'] == '4' and v['rejected: nan'] == '3'


def test_steady_takes_a_value_only_when_it_repeats():
    s = Steady(3)
    assert s.offer('a') is None and s.offer('a') is None
    assert s.offer('a') == 'a' and s.changed
    # one odd message among good ones changes nothing
    for v in ('a', 'b', 'a', 'a', 'b', 'a'):
        assert s.offer(v) == 'a'
    assert s.offer('b') == 'a' and s.offer('b') == 'a' and s.offer('b') == 'b' and s.changed
    assert s.offer('b') == 'b' and not s.changed


@pytest.mark.parametrize('q, ok', [((0, 0, 0, 1), True), ((0, 0, 0.7071068, 0.7071068), True),
                                   ((0, 0, 0, 0), False), ((0, 0, 0, 2), False),
                                   ((0, 0, 0, 0.5), False), ((0, 0, 0, float('nan')), False)])
def test_a_pose_or_transform_that_is_not_a_rotation_is_refused(q, ok):
    p = Pose()
    p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = q
    t = TransformStamped()
    t.transform.rotation = p.orientation
    for f, m in ((conv.pose_arrays, p), (conv.transform_arrays, t)):
        if ok:
            f(m)
        else:
            with pytest.raises(ValueError):
                f(m)


@pytest.mark.parametrize('K_, size', [
    ([float('nan')] + K[1:], (640, 480)),
    ([1e300] + K[1:], (640, 480)),             # a 0 deg field of view
    ([1e-6] + K[1:], (640, 480)),              # 180 deg
    ([0.0] + K[1:], (640, 480)),
    (K[:8] + [2.0], (640, 480)),
    (K[:3] + [1.0] + K[4:], (640, 480)),       # K[1][0] != 0
    (K, (320, 240)),                           # principal point outside the image
    (K[:5], (640, 480)),
])
def test_a_camera_info_that_cannot_be_a_camera_is_refused(K_, size):
    with pytest.raises(LocateError):
        check_intrinsics(K_, *size)


def test_a_detection_uses_the_camera_info_of_its_own_image_size():
    loc = TargetLocalizer(transform='pinhole')
    loc.intrinsics(K, 640, 480)
    loc.intrinsics([100.0, 0, 80, 0, 100.0, 60, 0, 0, 1], 160, 120)   # another camera size
    from vision_tracking.geometry import Transform
    down = Transform(np.diag([1.0, -1.0, -1.0]), np.array([0.0, 0.0, 2.0]))
    target, _ = loc.locate(1.0, 320.0, 240.0, down, (640, 480))
    assert np.allclose(target[:2], [0.0, 0.0], atol=1e-9)
    with pytest.raises(LocateError, match='outside'):
        loc.locate(1.1, 500.0, 240.0, down, (160, 120))
    with pytest.raises(LocateError, match='no camera_info for a 1280x960'):
        loc.locate(1.2, 320.0, 240.0, down, (1280, 960))
    with pytest.raises(LocateError):
        loc.locate(1.3, float('nan'), 240.0, down, (640, 480))


@pytest.mark.parametrize('xyz, ok', [((0.0, 0.0, 2.0), True), ((-10.0, 0.0, 2.0), True),
                                     ((-11.0, 0.0, 2.0), False), ((0.0, 0.0, 5.0), False),
                                     ((0.0, 0.0, -1.6), False), ((0.0, 0.0, -2.4e8), False),
                                     ((float('nan'), 0.0, 2.0), False), ((1e12, 0, 2), False)])
def test_an_impossible_pose_is_dropped_before_the_controller_sees_it(xyz, ok):
    assert Envelope().plausible_pose(xyz) == ok
    warned = []
    c = make_controller(mode='live', warn=warned.append)
    assert c.pose(1.0, xyz, 0.0) == ok
    assert (c.pose_ is not None) == ok
    assert bool(warned) != ok
    if not ok:
        assert c.rejected['pose'] == 1


def test_an_impossible_target_is_dropped():
    c = make_controller(mode='live')
    c.pose(1.0, (0.0, 0.0, 2.0), 0.0)
    for xy in ((1e9, 0.0), (float('inf'), 0.0), (-12.0, 3.0)):
        assert not c.target(1.0, xy)
    assert c.rejected['target'] == 3
    assert c.target(1.0, (1.0, 2.0))
    assert math.isfinite(c.step(1.05).vx)


def test_an_input_some_systems_lack_is_judged_once_heard():
    s = Streams()
    s.add('localization_ok', timeout=0.5, once_heard=True)
    assert s.report(5.0)[0] == OK
    s.heard('localization_ok', 5.0)
    assert s.report(5.2)[0] == OK and s.report(5.8)[0] == WARN


def test_the_stamp_gate_keeps_each_stream_in_order_unless_the_clock_went_back():
    g = StampGate(max_age=1.0, max_lead=0.5)
    assert g.admit(10.0, 10.0, 'scan') is None
    assert 'not after' in g.admit(10.0, 10.01, 'scan')          # a copy
    assert 'not after' in g.admit(9.9, 10.02, 'scan')           # out of order
    assert g.admit(9.9, 10.02, 'imu') is None                   # another stream
    assert g.admit(10.05, 10.05, 'scan') is None
    # a bag looping: the clock and the stamps go back together: every stream starts over
    assert g.admit(0.2, 0.25, 'scan') is None
    assert g.admit(0.21, 0.25, 'imu') is None


def test_connections_short_of_needs_two_checks_in_a_row():
    c = health.Connections()
    published = {'/a': ['/p1'], '/b': ['/p1', '/p2'], '/other': ['/p3']}
    # a connection still being made is not a lost one: the first check only notes it
    assert c.short_of(published, {'/a': 0, '/b': 2}) == set()
    assert c.short_of(published, {'/a': 0, '/b': 1}) == {'/a'}
    # /b short at two checks in a row now; /a connected meanwhile: forgotten
    assert c.short_of(published, {'/a': 1, '/b': 1}) == {'/b'}
    assert c.short_of(published, {'/a': 1, '/b': 2}) == set()
    # a topic nobody publishes, or that this node does not subscribe to, is never short
    assert c.short_of({}, {'/a': 0}) == set() and c.short_of({}, {'/a': 0}) == set()


def test_connections_missing_asks_each_publisher_once():
    c = health.Connections()
    uris = ['http://h:1/', 'http://h:2/', 'http://h:3/']
    assert c.missing('/a', uris, {'http://h:2/'}) == ['http://h:1/', 'http://h:3/']
    # asked for already (a dead publisher the master still lists is not asked for forever)
    assert c.missing('/a', uris, set()) == ['http://h:2/']
    assert c.missing('/a', uris, set()) == []
    # the same publisher on another topic is another connection
    assert c.missing('/b', uris[:1], set()) == ['http://h:1/']


def test_a_stream_silent_after_the_clock_went_back_goes_stale():
    """A bag looping (60 s -> 5 s) and the scan's node dead since: its last scan is of the
    old timeline; it is stale a timeout after the jump, not only once the clock is back at
    60 s (age max(0, 5 - 59.9) = 0 kept it fresh for 55 s); heard again, it is fresh."""
    s = Streams()
    s.add('scan', timeout=0.5)
    s.heard('scan', 59.9)
    assert s.report(60.0)[0] == OK
    assert s.report(5.0)[0] == OK                    # the jump: the age starts over
    level, msg, values = s.report(5.6)
    assert level == WARN and msg == 'stale: scan', dict(values)['scan age [s]']
    s.heard('scan', 5.65)
    assert s.report(5.7)[0] == OK
    # a stamp a little ahead of the node's clock is not the clock gone back
    s.heard('scan', 6.3)
    assert s.report(6.0)[0] == OK and s.streams['scan'].last == 6.3
