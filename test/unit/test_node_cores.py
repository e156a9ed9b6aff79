"""The small pieces of logic the nodes hand over to the core: the simulator's start-up and
pacing, the display trail, the target localizer, the detector's time check, the
scan matcher's covariance (no master)."""
import numpy as np
import pytest

from vision_tracking import constants
from vision_tracking.config import ConfigError
from vision_tracking.evaluation.trail import Trail
from vision_tracking.geometry import Transform, rpy_to_matrix
from vision_tracking.perception.detector import TargetDetector
from vision_tracking.perception.target_localizer import LocateError, TargetLocalizer
from vision_tracking.sim import pacing

K = [268.5, 0, 319.5, 0, 268.5, 239.5, 0, 0, 1]


def test_parse_wait_for():
    assert pacing.parse_wait_for(['a', 'b:3', 'c:0'], lambda n: '/ns/' + n) == \
        [('/ns/a', 1), ('/ns/b', 3), ('/ns/c', 0)]
    for bad in ('a', ['a:x'], ['a:-1'], [':2']):
        with pytest.raises(ConfigError) as e:
            pacing.parse_wait_for(bad)
        assert '~wait_for' in str(e.value)


def test_expected_nodes_are_the_launch_s_but_this_one_and_the_master_and_the_named():
    procs = ['master', 'rosout-1', 'sim_bridge-2', 'tracker/target_detector-5',
             'tracker/my-node-12', 'record-9']
    got = pacing.expected_nodes(procs, '/sim_bridge', ['/demo_test'])
    assert got == {'/rosout': False, '/tracker/target_detector': False,
                   '/tracker/my-node': False, '/record': False, '/demo_test': True}
    assert pacing.expected_nodes([], '/sim_bridge') == {}


def test_not_ready_until_each_node_said_its_own_uri_or_registered_a_topic():
    expected = {'/det': False, '/rec': False, '/test': True, '/gone': False}
    uris = {'/det': 'http://h:1/', '/rec': 'http://h:2/', '/test': 'http://h:3/'}
    # this package's node at init: STARTING; a foreign node with only /rosout and /clock;
    # a named node that said nothing
    got = pacing.not_ready(expected, uris, {'/det': pacing.STARTING}, {})
    assert got == [('/det', 'not ready'), ('/gone', 'not registered'),
                   ('/rec', 'no topic'), ('/test', 'not ready')]
    # a ~ready an earlier run of the node left (another URI) does not count
    got = pacing.not_ready(expected, uris, {'/det': 'http://h:9/', '/test': 'http://h:3/'},
                           {'/rec': {'/scan'}})
    assert got == [('/det', 'not ready'), ('/gone', 'not registered')]
    del expected['/gone']
    assert pacing.not_ready(expected, uris, {'/det': 'http://h:1/', '/test': 'http://h:3/'},
                            {'/rec': {'/scan'}}) == []


def test_missing_counts_connections_for_own_topics_and_nodes_for_others():
    wait = [('/scan', 2), ('/pose', 2), ('/cmd', 1)]
    assert pacing.missing(wait, {'/scan': 2, '/cmd': 0}, {'/pose': {'a', 'b'}}) == \
        [('/cmd', 1, [])]
    assert pacing.missing(wait, {'/scan': 1, '/cmd': 1}, {'/pose': {'a'}}) == \
        [('/scan', 2, []), ('/pose', 2, [])]


def test_missing_waits_for_every_registered_node_to_be_connected():
    # the case seen in a sweep: /clock had its 6 connections (the bridge's own among them)
    # while the scan matcher, registered, was not yet connected: it lost the first second
    names = {'/sim_bridge', '/driver', '/evaluator', '/detector', '/localizer', '/follower'}
    subs = names - {'/sim_bridge'} | {'/scan_matcher'}
    wait = [('/clock', 6), ('/raw_imu', 1)]
    got = pacing.missing(wait, {'/clock': names, '/raw_imu': {'/localizer'}}, {},
                         {'/clock': subs, '/raw_imu': {'/localizer', '/scan_matcher'}})
    assert got == [('/clock', 6, ['/scan_matcher']), ('/raw_imu', 1, ['/scan_matcher'])]
    assert pacing.missing(wait, {'/clock': names | {'/scan_matcher'},
                                 '/raw_imu': {'/localizer', '/scan_matcher'}}, {},
                          {'/clock': subs, '/raw_imu': {'/localizer', '/scan_matcher'}}) == []
    # the count still bounds from below: nodes that have not even registered yet
    assert pacing.missing([('/clock', 8)], {'/clock': names}, {}, {'/clock': subs}) == \
        [('/clock', 8, ['/scan_matcher'])]
    # a subscription's connections are only counted: as many as the publishers registered
    assert pacing.missing([('/cmd', 1)], {'/cmd': 1}, {}, {'/cmd': {'/a', '/b'}}) == \
        [('/cmd', 1, [])]
    assert pacing.missing([('/cmd', 1)], {'/cmd': 2}, {}, {'/cmd': {'/a', '/b'}}) == []


def test_pacer_clock_and_real_time_factor():
    p = pacing.Pacer(clock_rate=50.0, max_rtf=2.0)
    due = [k for k in range(0, 100) if p.clock_due(k * 2500000)]     # 400 Hz steps
    assert due == list(range(0, 100, 8))                              # every 20 ms
    assert p.sleep_for(1.0, 0.2) == pytest.approx(0.3)               # 2x: 0.5 s wall
    assert p.sleep_for(1.0, 0.499) == 0.0                             # under min_sleep
    assert pacing.Pacer(50.0, 0.0).sleep_for(10.0, 0.0) == 0.0        # uncapped
    # a link's delivery forces one at its instant (once), and the 20 ms count from there
    p = pacing.Pacer(clock_rate=50.0, max_rtf=0.0)
    assert p.clock_due(0) and not p.clock_due(2500000)
    assert p.clock_due(7500000, force=True) and not p.clock_due(7500000, force=True)
    assert [k for k in range(4, 20) if p.clock_due(k * 2500000)] == [11, 19]


def test_the_pacer_makes_up_at_most_max_catch_up():
    # real time; a slow stretch leaves it 5 s behind at 10 s sim (15 s wall)
    p = pacing.Pacer(clock_rate=50.0, max_rtf=1.0, max_catch_up=0.1)
    assert p.sleep_for(10.0, 15.0) == 0.0
    # then it runs at real time from there, not at full speed until 5 s are made up: a
    # step of 0.1 s sim done in 0.01 s wall sleeps 0.1 s less the 0.1 s it may make up
    assert p.sleep_for(10.1, 15.01) == pytest.approx(0.0, abs=1e-9)
    assert p.sleep_for(10.2, 15.02) == pytest.approx(0.08)
    # in full (no bound): 5 s at full speed
    q = pacing.Pacer(clock_rate=50.0, max_rtf=1.0)
    assert q.sleep_for(10.2, 15.02) == 0.0 and q.sleep_for(14.9, 15.5) == 0.0


def test_a_replay_plays_in_stamp_order_what_a_loaded_recorder_wrote_late():
    # a bag as a starved recorder wrote it: the IMU of 1.00-1.04 s arrived after the scan
    # of 1.025 s and the one of 1.05 s (0.47 s late at worst, as measured), one headerless
    # message (keyed by its bag time) between them
    bag = [(1.025, 'scan 1.025'), (1.05, 'scan 1.05'), (1.0, 'imu 1.00'), (1.01, 'imu 1.01'),
           (1.02, 'imu 1.02'), (1.03, 'imu 1.03'), (1.03, 'state 1.03'), (1.04, 'imu 1.04'),
           (1.52, 'imu 1.52')]
    out = list(pacing.in_stamp_order(iter(bag), 1.0))
    assert out == ['imu 1.00', 'imu 1.01', 'imu 1.02', 'scan 1.025', 'imu 1.03',
                   'state 1.03', 'imu 1.04', 'scan 1.05', 'imu 1.52']   # equal keys: as read
    # a message is held only until the bag is a window past it, not to the end
    seen = []

    def bag_stream():
        for k in range(40):
            seen.append(k)
            yield 0.1 * k, k
    first = next(pacing.in_stamp_order(bag_stream(), 1.0))
    assert first == 0 and len(seen) == 11          # 0.0 s released once 1.0 s was read
    # window 0: the bag's order
    assert [x for x in pacing.in_stamp_order(iter([(2.0, 'a'), (1.0, 'b')]), 0.0)] == \
        ['a', 'b']


def test_trail_decimates_caps_and_restarts():
    tr = Trail(min_distance=0.1, max_poses=3)
    kept = [tr.add(0.1 * k, (0.04 * k, 0.0, 1.0), k) for k in range(12)]
    assert tr.items == [3, 6, 9]                    # 0, 3, 6, 9 kept; the oldest dropped
    assert kept[0] and not kept[1] and kept[3]
    assert tr.add(0.0, (0.0, 0.0, 1.0), 'new') and tr.items == ['new']   # time went back


def test_target_localizer_scale_anchors_once_and_resets_when_time_goes_back():
    resets = []
    loc = TargetLocalizer(on_reset=lambda: resets.append(1))
    loc.intrinsics(K)
    cam = Transform(np.eye(3), [1.0, 2.0, 2.5])
    assert loc.needs_camera
    target, desired = loc.locate(1.0, 319.5, 239.5, cam)
    assert target[:2] == pytest.approx([1.0, 2.0]) and not loc.needs_camera
    t2, d2 = loc.locate(1.05, 319.5 + 10, 239.5, Transform(np.eye(3), [5.0, 5.0, 2.5]))
    assert t2[:2] == pytest.approx([1.0 + 10 * 32 / 3780, 2.0])      # still the first anchor
    assert d2[0] - desired[0] == pytest.approx(10 * 32 / 3780)        # Eq. (1) displacement
    loc.locate(0.5, 319.5, 239.5)
    assert resets == [1]


def test_target_localizer_pinhole_needs_intrinsics_and_a_camera_pose():
    loc = TargetLocalizer(transform='pinhole', desired_path='above')
    R = rpy_to_matrix(np.pi, 0.0, 0.0)              # optical z down
    cam = Transform(R, [0.0, 0.0, 2.3])
    with pytest.raises(LocateError):
        loc.locate(1.0, 319.5, 239.5, cam)           # no camera_info yet
    loc.intrinsics(K)
    with pytest.raises(LocateError):
        loc.locate(1.0, 319.5, 239.5, None)          # no camera pose
    target, desired = loc.locate(1.0, 319.5, 239.5, cam)
    assert target == pytest.approx([0.0, 0.0, constants.TARGET_TOP], abs=1e-9)
    assert desired[:2] == pytest.approx([0.0, 0.0])
    for bad in ([float('nan')] + K[1:], [-1.0] + K[1:], K[:8]):
        with pytest.raises(LocateError):
            loc.intrinsics(bad)
    with pytest.raises(LocateError):
        loc.locate(1.1, float('inf'), 0.0, cam)
    loc.intrinsics(K, 640, 480)
    with pytest.raises(LocateError):
        loc.locate(1.2, 700.0, 100.0, cam)           # outside the image camera_info gives
    with pytest.raises(LocateError):
        loc.intrinsics(K, 200, 200)                  # principal point outside that size


def test_detector_resets_when_time_goes_back():
    img = np.full((48, 64), 220, np.uint8)
    img[40:, :] = 10
    img[10:20, 20:30] = 10
    d = TargetDetector(selection='nearest', area_min=50, area_max=1000)
    det, back = d.step(1.0, img)
    assert det.found and not back and d.previous is not None
    det, back = d.step(0.5, np.full((48, 64), 220, np.uint8))
    assert back and not det.found and d.misses == 1


def test_pose_covariance_layout():
    from vision_tracking.estimation.tracker_pose import pose_covariance
    c = np.array(pose_covariance(np.diag([1.0, 2.0, 3.0]), 4.0, 5.0)).reshape(6, 6)
    assert np.diag(c) == pytest.approx([1.0, 2.0, 4.0, 5.0, 5.0, 3.0])


def test_the_bridge_summary_gives_rates_in_sim_time_and_the_clock_last():
    text = pacing.summary(20.0, 10.0, 0.5, {'/clock': 1000, 'tracker/scan': 800, 'a': 20})
    lines = text.splitlines()
    assert 'real-time factor 2.00' in lines[0] and '0.50 s held' in lines[0]
    assert [ln.split()[0] for ln in lines[1:]] == ['a', 'tracker/scan', '/clock']
    assert '40.0 Hz' in lines[2] and '50.0 Hz' in lines[3]


def test_the_input_gate_holds_only_for_inputs_not_yet_answered():
    g = pacing.InputGate([('pose', 'scan')], silence=0.5)
    g.sent('scan', 1.000)
    assert g.lagging(0.0) == []                 # no answer heard yet: the start holds nothing
    g.heard('pose', 1.000, 0.0)
    g.sent('imu', 1.010)                        # not an input of any pair: no effect
    assert g.lagging(0.1) == []                 # the gap until the next scan holds nothing
    g.sent('scan', 1.025)
    assert g.lagging(0.1) == ['pose']           # a scan not answered yet holds
    assert g.lagging(0.6) == []                 # ... unless its answerer fell silent
    g.heard('pose', 1.025, 0.62)
    assert g.lagging(0.63) == []


def test_the_lag_gate_holds_for_a_stream_behind_and_names_one_never_heard():
    g = pacing.LagGate(0.05, silence=0.5)
    assert g.lagging(1.0, 0.0) == [] and g.unheard(['/a', '/b']) == ['/a', '/b']
    g.heard('/a', 1.00, 0.0)
    assert g.lagging(1.04, 0.1) == []           # 40 ms behind: within max_lag
    assert g.lagging(1.06, 0.1) == ['/a']       # 60 ms behind: holds
    assert g.lagging(1.06, 0.6) == []           # silent 0.6 s (its node died): holds nothing
    assert g.unheard(['/a', '/b']) == ['/b']
    # the warning tells a wrong name from a publisher with nothing to say yet
    assert 'is the name right' in pacing.unheard('/b', 0)
    quiet = pacing.unheard('/b', 1)
    assert '1 publisher(s) connected' in quiet and 'name' not in quiet


def test_the_hold_waits_while_something_lags_at_most_max_hold():
    now = [0.0]
    clock = lambda: now[0]                                  # noqa: E731
    def sleep(s):
        now[0] += s
    answered_at = 0.01
    held = pacing.hold(lambda: ['pose'] if now[0] < answered_at else [], 0.05, sleep, clock,
                       period=0.001)
    assert abs(held - answered_at) < 0.0015                 # released when the answer came
    now[0] = 0.0
    held = pacing.hold(lambda: ['pose'], 0.05, sleep, clock, period=0.001)
    assert 0.05 <= held < 0.052                             # never longer than max_hold
    assert pacing.hold(lambda: [], 0.05, sleep, clock) == 0.0
