"""make bench's arithmetic (bench/bench.py) on numbers of our own: the sim_bridge summary it
reads, a measurement bracketed by the machine's calibration and measured again when the
machine's speed drifted, the demo's plumbing over its work and its floor."""
import pytest

from bench import bench


def test_the_real_time_factor_is_read_from_the_last_summary():
    out = ('[INFO] sim_bridge: 20.0 s simulated in 10.0 s wall (real-time factor 2.00)\n'
           '[INFO] sim_bridge: 60.0 s simulated in 12.5 s wall (real-time factor 4.80, ...)\n')
    assert bench.summary_rtf(out) == 4.8
    with pytest.raises(RuntimeError, match='no summary'):
        bench.summary_rtf('sim_bridge died\n')


def test_a_pair_is_measured_again_once_when_the_machine_drifted():
    calib = iter([1.0, 1.1, 1.0, 1.5, 1.0, 1.02, 1.0, 1.4])
    values = iter(['a', 'b', 'c', 'd'])
    # a drift of 10 %: kept
    assert bench.steady_pair(lambda: next(values), lambda: next(calib)) == \
        ('a', pytest.approx(0.1))
    # 50 %: measured again, the steadier (2 %) kept
    assert bench.steady_pair(lambda: next(values), lambda: next(calib)) == \
        ('c', pytest.approx(0.02))
    # both beyond MAX_DRIFT: the steadier of the two, not a third run
    calib = iter([1.0, 1.6, 1.0, 1.3])
    values = iter(['e', 'f', 'g'])
    assert bench.steady_pair(lambda: next(values), lambda: next(calib)) == \
        ('f', pytest.approx(0.3))


def test_plumbing_is_the_demo_s_cpu_beyond_its_work_over_that_work():
    work = {'sim_bridge': 0.4, 'tracker/scan_matcher': 0.1}
    runs = {'paper': {'demo': {'cpu_running': 1.5}}, 'live': {'demo': {'cpu_running': 1.0}}}
    assert bench.demo_plumbing(runs, work) == {'paper': pytest.approx(2.0),
                                               'live': pytest.approx(1.0)}


def test_the_demo_s_floor_adds_the_work_and_the_clock_into_each_node():
    from vision_tracking.sim import pacing
    hz = pacing.SCHEMA.resolve().clock_rate
    nodes = {n: 0.1 for n in ('/tracker/scan_matcher', '/tracker/target_detector',
                              '/evaluator', '/rosout', '/sim_bridge')}
    runs = {m: {'demo': {'nodes': nodes}, 'sim': {'cpu_running': 0.5}}
            for m in ('paper', 'live')}
    work = {'sim_bridge': 0.4, 'tracker/scan_matcher': 0.05, 'tracker/target_detector': 0.05}
    out = bench.demo_floor(runs, work, {'clock': 100.0})       # 100 us per /clock message
    assert out['nodes'] == 3 and out['clock_hz'] == hz
    extra = 0.1 + 3 * hz * 100e-6
    assert out['paper'] == pytest.approx(0.5 + extra)
    assert out['live_ratio'] == pytest.approx((0.5 + extra) / 0.5)
    assert out['paper_work_only_ratio'] == pytest.approx(0.6 / 0.5)
