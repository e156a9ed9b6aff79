"""The rostests' bound margins (test/rostest/demo_metrics.py): a bound passed by under 10 %
is a test to look at again, and make test lists them."""
import os
import sys

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))


@pytest.mark.needs_tf2
def test_a_thin_margin_is_told_from_a_bound_at_its_ceiling():
    """The rostests' margins (test/rostest/demo_metrics.py): how far a value passes its
    bound, as a share of it; a share at 1 or an exact count cannot pass by more."""
    sys.path.insert(0, os.path.join(ROOT, 'test', 'rostest'))
    try:
        import demo_metrics as dm
    finally:
        sys.path.pop(0)
    assert dm.margin(0.02, 0.12, 'max') == pytest.approx(0.8333, abs=1e-4)
    thin = dm.margin(0.115, 0.12, 'max')
    assert thin == pytest.approx(0.0417, abs=1e-4) and thin < dm.THIN
    assert dm.margin(0.13, 0.12, 'max') < 0                      # it fails the bound
    assert dm.margin(0.96, 0.95, 'min') == pytest.approx(0.0105, abs=1e-4)
    assert dm.margin(1.0, 0.95, 'min') is None                   # a fraction at 1
    assert dm.margin(22, 22, 'min') is None                      # an exact count
