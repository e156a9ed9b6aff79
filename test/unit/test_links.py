"""The testbed's sensor links (vision_tracking.sim.links): the statistics of each model with
a seed (the delay's range and mean, first in first out; the drop rate; the bursts'
lengths; the freezes; the lidar's blackouts), nothing by default, the same seed the same
decisions, and the clock's wait measured against what the pipeline was given."""
import numpy as np
import pytest

from vision_tracking import params as P
from vision_tracking.sim import links as L

NS = 1000000000


def link(period=0.05, seed=0, **given):
    p = dict(delay=0.0, delay_jitter=0.0, drop_rate=0.0, burst_rate=0.0, burst_frames=1,
             freeze_rate=0.0, freeze_duration=1.0, blackout_rate=0.0, blackout_duration=0.5)
    p.update(given)
    return L.Link(period, np.random.default_rng(seed), **p)


def run(lk, frames, period=0.05):
    """Offer ``frames`` readings (data: their index) and step the clock to the end and
    1 s beyond: the deliveries, in the order they came."""
    out = []
    step = int(period * NS)
    for k in range(frames + int(1.0 / period)):
        now = k * step
        if k < frames:
            lk.offer(now, k)
        out += lk.due(now)
    return out


def test_nothing_by_default():
    params = L.SCHEMA.defaults()
    assert L.links(params, [('tracker', 'camera'), ('tracker', 'lidar'), ('tracker', 'imu')],
                   {'camera': 20.0, 'lidar': 40.0}, 0) == {}
    lk = link()
    assert not lk.active
    got = run(lk, 10)
    assert [d.data for d in got] == list(range(10))
    assert all(d.at_ns == d.stamp_ns for d in got)


@pytest.mark.parametrize('seed', [0, 3])
def test_delay_and_jitter(seed):
    """0.2 s plus uniform jitter in [0, 0.1] s: every delay in [0.2, 0.3] s but for the
    wait behind an earlier frame (first in, first out), the mean 0.25 s within 5 ms, the
    capture stamps kept, nothing lost."""
    lk = link(seed=seed, delay=0.2, delay_jitter=0.1)
    got = run(lk, 4000)
    assert len(got) == 4000 and [d.data for d in got] == list(range(4000))
    lag = np.array([d.at_ns - d.stamp_ns for d in got]) / NS
    assert lag.min() >= 0.2 - 1e-9 and lag.max() <= 0.3 + 1e-9
    assert abs(lag.mean() - 0.25) < 0.005, lag.mean()
    at = [d.at_ns for d in got]
    assert at == sorted(at)
    assert lk.max_delay == pytest.approx(0.3)


@pytest.mark.parametrize('seed', [0, 1])
def test_independent_drops(seed):
    """10 % of 20 000 frames lost, within 3 sigma; the others delivered in order."""
    lk = link(seed=seed, drop_rate=0.1)
    got = run(lk, 20000)
    lost = 20000 - len(got)
    sigma = np.sqrt(20000 * 0.1 * 0.9)
    assert abs(lost - 2000) < 3 * sigma, lost
    assert lk.counts == {'offered': 20000, 'delivered': len(got), 'dropped': lost, 'frozen': 0}


def test_bursts_lose_runs_of_frames():
    """0.5 bursts per second of 6 frames at 20 Hz: the runs of lost frames are 6 long
    (two may join), about 0.5 a second start, and 0.5 * 6 / 20 of the frames are lost."""
    lk = link(seed=2, burst_rate=0.5, burst_frames=6)
    got = run(lk, 20000)                         # 1000 s
    kept = np.zeros(20000, bool)
    kept[[d.data for d in got]] = True
    runs, n = [], 0
    for k in kept:
        if not k:
            n += 1
        elif n:
            runs.append(n)
            n = 0
    runs = np.array(runs)
    assert np.all(runs % 6 == 0), set(runs.tolist())
    bursts = (runs // 6).sum()
    assert abs(bursts - 500) < 3 * np.sqrt(500), bursts
    assert abs((~kept).mean() - bursts * 6 / 20000.0) < 1e-9


def test_a_frozen_camera_repeats_its_last_frame():
    """0.1 freezes per second of 2 s: the frames of a freeze carry the data of the frame
    before it with their own stamps, for 2 s (40 frames at 20 Hz); about 0.1 a second."""
    lk = link(seed=4, freeze_rate=0.1, freeze_duration=2.0)
    got = run(lk, 20000)
    assert len(got) == 20000
    frozen = [d for d in got if d.kind == 'frozen']
    assert frozen and all(d.data < d.stamp_ns // int(0.05 * NS) for d in frozen)
    spans = []                  # the lengths of the runs of frames with the same frozen data
    last = None
    for d in frozen:
        if d.data != last:
            spans.append(0)
            last = d.data
        spans[-1] += 1
    assert np.median(spans) == 40, spans[:10]
    assert abs(len(spans) - 100) < 3 * np.sqrt(100) + 10, len(spans)


def test_lidar_blackouts():
    """0.2 blackouts per second of 0.5 s at 40 Hz: gaps of 20 scans, about 0.2 a second."""
    lk = link(period=0.025, seed=5, blackout_rate=0.2, blackout_duration=0.5)
    got = run(lk, 40000, period=0.025)           # 1000 s
    k = np.array([d.data for d in got])
    gaps = np.diff(k)[np.diff(k) > 1] - 1
    assert np.median(gaps) == 20, gaps[:10]
    assert abs(len(gaps) - 200) < 3 * np.sqrt(200) + 10, len(gaps)


def test_the_same_seed_gives_the_same_decisions():
    a = run(link(seed=7, delay=0.1, delay_jitter=0.05, drop_rate=0.2, burst_rate=0.3,
                 burst_frames=3), 2000)
    b = run(link(seed=7, delay=0.1, delay_jitter=0.05, drop_rate=0.2, burst_rate=0.3,
                 burst_frames=3), 2000)
    c = run(link(seed=8, delay=0.1, delay_jitter=0.05, drop_rate=0.2, burst_rate=0.3,
                 burst_frames=3), 2000)
    assert a == b and a != c


def test_links_for_the_vehicles_and_what_each_lag_topic_answers():
    """A lag topic whose first stamp is a delivered image's follows the camera's link (it
    lags behind what the link delivered); one with another stamp follows the clock."""
    params = P.Params(dict(L.SCHEMA.defaults(), **{'camera/delay': 0.2, 'lidar/delay': 0.01}))
    got = L.links(params, [('tracker', 'camera'), ('tracker', 'lidar'), ('tracker', 'imu'),
                           ('tracker2', 'camera')], {'camera': 20.0, 'lidar': 40.0}, 0)
    assert sorted(got) == [('tracker', 'camera'), ('tracker', 'lidar'), ('tracker2', 'camera')]
    cam = got['tracker', 'camera']
    answers = L.Answers(got, timeout=0.5, silence=0.5, topics=[])
    cam.offer(1 * NS, 'a')
    cam.offer(int(1.05 * NS), 'b')
    assert cam.due(int(1.1 * NS)) == []
    assert [d.data for d in cam.due(int(1.2 * NS))] == ['a']
    answers.heard('tracker/target_detection', 1 * NS)
    answers.heard('tracker/slam_out_pose', int(1.225 * NS))
    assert answers.refs() == {'tracker/target_detection': pytest.approx(1.0)}
    assert [d.data for d in cam.due(int(1.25 * NS))] == ['b']
    assert answers.refs() == {'tracker/target_detection': pytest.approx(1.05)}
    # the clock's gate: the detection lags behind the image, the pose behind the clock
    from vision_tracking.sim.pacing import LagGate
    gate = LagGate(0.05, 10.0)
    gate.heard('tracker/target_detection', 1.05, 0.0)    # it answered 'b'
    gate.heard('tracker/slam_out_pose', 1.0, 0.0)
    assert gate.lagging(1.26, 0.0, answers.refs()) == ['tracker/slam_out_pose']
    assert sorted(gate.lagging(1.26, 0.0)) == ['tracker/slam_out_pose',
                                                'tracker/target_detection']


def test_commands_take_their_delay():
    c = L.Commands(0.1)
    c.put(1.0, 'tracker', (1.0, 0.0, 0.0, 0.0))
    c.put(1.02, 'tracker', (2.0, 0.0, 0.0, 0.0))
    c.put(1.03, 'target', (0.5, 0.0, 0.0, 0.0))
    assert c.due(1.09) == []
    assert c.due(1.1) == [('tracker', (1.0, 0.0, 0.0, 0.0))]
    assert c.due(1.2) == [('tracker', (2.0, 0.0, 0.0, 0.0)), ('target', (0.5, 0.0, 0.0, 0.0))]
    assert c.due(5.0) == []


def test_each_delivery_is_owed_its_answers_before_the_clock_goes_on():
    """After a delivered image the clock waits for its detection (found or not), and when it
    found the target for the follower's reference stamped with that image (a tick stamped
    with the follower's own time answers nothing); the lidar's pose answers every scan; a
    delivery nobody answers is owed nothing after the timeout, a silent topic nothing."""
    params = P.Params(dict(L.SCHEMA.defaults(), **{'camera/delay': 0.2, 'lidar/delay': 0.01}))
    got = L.links(params, [('tracker', 'camera'), ('tracker', 'lidar')],
                  {'camera': 20.0, 'lidar': 40.0}, 0)
    cam, lidar = got['tracker', 'camera'], got['tracker', 'lidar']
    answers = L.Answers(got, timeout=0.5, silence=2.0, topics=[])
    det, ref, pose = 'det', 'ref', 'pose'

    def deliver(link, stamp_s, wall):
        link.offer(int(stamp_s * NS), 'x')
        for d in link.due(int((stamp_s + 1.0) * NS)):
            answers.delivered(link, d.stamp_ns, wall)

    # the first answers teach which topic follows which link
    deliver(cam, 1.0, 0.0)
    deliver(lidar, 1.0125, 0.0)
    assert answers.owed(0.0) == []                 # nothing known to follow either link yet
    answers.heard(det, 1 * NS, 0.01, found=True)
    answers.heard(ref, 1 * NS, 0.01)
    answers.heard(pose, int(1.0125 * NS), 0.01)
    assert answers.owed(0.02) == []
    # an image found: its detection, then its reference
    deliver(cam, 1.05, 0.1)
    assert answers.owed(0.1) == [det]
    answers.heard(det, int(1.05 * NS), 0.11, found=True)
    assert answers.owed(0.11) == [ref]
    answers.heard(ref, int(1.25 * NS), 0.12)       # a tick at the follower's clock
    assert answers.owed(0.12) == [ref]
    answers.heard(ref, int(1.05 * NS) - 1, 0.13)   # stamped through a float: 1 ns off
    assert answers.owed(0.13) == ['tracker/cmd_vel']  # its command, sent before it, to come
    answers.command('tracker')
    assert answers.owed(0.13) == []
    # an image without the target: its detection is all it is owed
    deliver(cam, 1.1, 0.2)
    answers.heard(det, int(1.1 * NS), 0.21, found=False)
    assert answers.owed(0.21) == []
    # a scan: its pose
    deliver(lidar, 1.0375, 0.3)
    assert answers.owed(0.3) == [pose]
    answers.heard(pose, int(1.0375 * NS), 0.31)
    assert answers.owed(0.31) == []
    # the reference never comes (the localizer dropped it): owed until the timeout only
    deliver(cam, 1.15, 1.0)
    answers.heard(det, int(1.15 * NS), 1.01, found=True)
    assert answers.owed(1.4) == [ref]
    assert answers.owed(1.51) == [] and answers.missed == {ref: 1}
    # ... and is not waited for again until it answers an image again
    deliver(cam, 1.16, 1.6)
    answers.heard(det, int(1.16 * NS), 1.61, found=True)
    assert answers.owed(1.62) == []
    answers.heard(ref, int(1.16 * NS), 1.63)
    deliver(cam, 1.17, 1.7)
    answers.heard(det, int(1.17 * NS), 1.71, found=True)
    answers.command('tracker')
    assert answers.owed(1.72) == [ref]
    answers.heard(ref, int(1.17 * NS), 1.73)
    assert answers.owed(1.73) == []
    # a topic silent for the silence (its node died) is owed nothing
    deliver(cam, 1.2, 4.0)
    assert answers.owed(4.0) == []


def test_a_lag_topic_not_heard_yet_is_owed_by_the_first_image_that_found_the_target():
    """Which link a topic follows is learnt from its first message: the follower's first
    reference (its first estimate followed) was owed nothing, and its command came whenever
    it came. A lag topic not heard yet is owed by an image whose detection found the target,
    until it answers or the timeout (then not again until it is heard)."""
    params = P.Params(dict(L.SCHEMA.defaults(), **{'camera/delay': 0.2}))
    got = L.links(params, [('tracker', 'camera')], {'camera': 20.0}, 0)
    cam = got['tracker', 'camera']
    answers = L.Answers(got, timeout=0.5, silence=2.0, topics=['det', 'ref'])

    def deliver(stamp_s, wall):
        cam.offer(int(stamp_s * NS), 'x')
        for d in cam.due(int((stamp_s + 1.0) * NS)):
            answers.delivered(cam, d.stamp_ns, wall)

    deliver(1.0, 0.0)
    answers.heard('det', 1 * NS, 0.01, found=False)
    assert answers.owed(0.02) == []                # no target: nothing else owed
    deliver(1.05, 0.1)
    answers.heard('det', int(1.05 * NS), 0.11, found=True)
    assert answers.owed(0.11) == ['ref']           # never heard, and now owed
    answers.heard('ref', int(1.05 * NS), 0.12)
    assert answers.owed(0.12) == ['tracker/cmd_vel']
    answers.command('tracker')
    assert answers.owed(0.13) == []
    # one that never answers: owed until the timeout once, then not waited for
    late = L.Answers(got, timeout=0.5, silence=2.0, topics=['det', 'ref'])
    answers = late
    deliver(1.1, 1.0)
    late.heard('det', int(1.1 * NS), 1.01, found=True)
    assert late.owed(1.4) == ['ref'] and late.owed(1.51) == []
    deliver(1.15, 2.0)
    late.heard('det', int(1.15 * NS), 2.01, found=True)
    assert late.owed(2.02) == []


def test_a_detection_s_found_flag_is_read_without_deserializing():
    from io import BytesIO
    from vision_tracking import conversions as conv
    from vision_tracking.msg import TargetDetection
    for found in (True, False):
        m = TargetDetection()
        m.header.frame_id = 'tracker/downward_cam_optical_frame'
        m.header.stamp.secs, m.header.stamp.nsecs = 3, 250
        m.found, m.u = found, 12.5
        b = BytesIO()
        m.serialize(b)
        assert conv.raw_after_header(b.getvalue(), '<?d') == (found, 12.5)
        assert conv.raw_header_secs_nsecs(b.getvalue()) == (3, 250)
    assert conv.raw_after_header(b'\0' * 15, '<?') is None
    assert conv.raw_after_header(b.getvalue()[:20], '<?d') is None


def test_with_any_link_on_every_camera_and_lidar_has_one():
    """One active link (the camera's delay) brings a link that changes nothing to the
    others (the lidar's: each scan delivered at its capture, to be answered too); none
    active, none at all."""
    sensors = [('tracker', 'camera'), ('tracker', 'lidar'), ('tracker', 'imu')]
    rates = {'camera': 20.0, 'lidar': 40.0}
    params = P.Params(dict(L.SCHEMA.defaults(), **{'camera/delay': 0.2}))
    got = L.links(params, sensors, rates, 0)
    assert sorted(got) == [('tracker', 'camera'), ('tracker', 'lidar')]
    lidar = got['tracker', 'lidar']
    assert got['tracker', 'camera'].active and not lidar.active
    for k in range(10):
        lidar.offer(k * 25000000, k)
    assert [d.data for d in lidar.due(9 * 25000000)] == list(range(10))
    assert L.links(P.Params(L.SCHEMA.defaults()), sensors, rates, 0) == {}


def test_lockstep_gives_every_camera_and_lidar_a_link_with_none_on():
    """~lockstep: with no link active, every camera and lidar still has one that changes
    nothing (each reading delivered at its capture, and answered); without it, none."""
    sensors = [('tracker', 'camera'), ('tracker', 'lidar'), ('tracker', 'imu'),
               ('target', 'camera')]
    rates = {'camera': 20.0, 'lidar': 40.0}
    got = L.links(P.Params(dict(L.SCHEMA.defaults(), lockstep=True)), sensors, rates, 0)
    assert sorted(got) == [('target', 'camera'), ('tracker', 'camera'), ('tracker', 'lidar')]
    assert not any(link.active for link in got.values())
    cam = got['tracker', 'camera']
    for k in range(5):
        cam.offer(k * 50000000, k)
        assert [(d.stamp_ns, d.data) for d in cam.due(k * 50000000)] == [(k * 50000000, k)]
    assert L.links(P.Params(dict(L.SCHEMA.defaults(), lockstep=False)), sensors, rates, 0) == {}


def test_a_tick_holds_until_its_node_announces_the_next_and_its_commands_came():
    from vision_tracking.sim.pacing import Ticks
    ms = 1000000
    ticks = Ticks(timeout=0.5)
    assert ticks.owed(100 * ms, 0.0, {'/f/pose'}, {'/f/pose': 100 * ms}) == []   # not heard
    ticks.heard('/f/tick', 50 * ms, '/f', 0, '/f/pose')
    # a pipeline's pose (stamps heard): due once the pose of the tick's instant is out
    assert ticks.owed(60 * ms, 0.0, (), {'/f/pose': 25 * ms}) == []
    assert ticks.owed(60 * ms, 0.0, (), {'/f/pose': 50 * ms}) == ['/f/tick']
    ticks.heard('/f/tick', 100 * ms, '/f', 1, '/f/pose')     # done, one cmd_vel sent ...
    assert ticks.owed(60 * ms, 0.01, (), {'/f/pose': 50 * ms}) == ['/f/tick']   # ... not come
    ticks.command('/g')                              # another node's command
    assert ticks.owed(60 * ms, 0.02, (), {'/f/pose': 50 * ms}) == ['/f/tick']
    ticks.command('/f')
    assert ticks.owed(60 * ms, 0.03, (), {'/f/pose': 50 * ms}) == []


def test_a_tick_on_a_simulator_topic_is_due_once_its_message_of_that_instant_is_out():
    from vision_tracking.sim.pacing import Ticks
    ms = 1000000
    ticks = Ticks(timeout=0.5)
    ticks.heard('/d/tick', 20 * ms, '/d', 0, '/d/pose')
    assert ticks.owed(20 * ms, 0.0) == []            # before the instant's readings
    assert ticks.owed(20 * ms, 0.0, {'/other'}) == []
    assert ticks.owed(10 * ms, 0.0, {'/d/pose'}) == []     # a pose before the tick
    assert ticks.owed(20 * ms, 0.0, {'/d/pose'}) == ['/d/tick']
    ticks.heard('/d/tick', 40 * ms, '/d', 0, '/d/pose')
    assert ticks.owed(30 * ms, 0.0, {'/d/pose'}) == []


def test_a_tick_not_answered_is_let_go_at_the_timeout_until_its_node_answers_again():
    from vision_tracking.sim.pacing import Ticks
    ms = 1000000
    ticks = Ticks(timeout=0.5)
    ticks.heard('/f/tick', 50 * ms, '/f', 0, '/p')
    assert ticks.owed(50 * ms, 10.0, {'/p'}) == ['/f/tick']
    assert ticks.owed(50 * ms, 10.4, {'/p'}) == ['/f/tick']
    assert ticks.owed(50 * ms, 10.6, {'/p'}) == [] and ticks.missed == 1    # its node died
    assert ticks.owed(100 * ms, 20.0, {'/p'}) == []  # not waited for again ...
    ticks.heard('/f/tick', 150 * ms, '/f', 0, '/p')  # ... until it answers
    assert ticks.owed(150 * ms, 30.0, {'/p'}) == ['/f/tick']


def test_tick_topics_name_their_pose_topic_or_not():
    from vision_tracking.config import ConfigError
    from vision_tracking.sim.pacing import parse_tick_topics
    assert parse_tick_topics(['a/tick:a/pose', 'b/tick'], lambda n: '/' + n) == {
        '/a/tick': '/a/pose', '/b/tick': ''}
    for bad in ('a/tick', [':a/pose']):
        with pytest.raises(ConfigError, match='tick_topics'):
            parse_tick_topics(bad)
