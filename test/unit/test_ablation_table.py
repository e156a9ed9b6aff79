"""tools/ablation_table.py: each capability off against its case on."""

import pytest

from tools import ablation_table


def row(case, success, rmse, frac=0.9, status='ok'):
    return {'case': case, 'success': str(success), 'tracking_rmse_m': str(rmse),
            'tracked_fraction': str(frac), 'status': status}


def test_on_against_off_per_capability():
    realism = [row('delay', True, 0.05), row('delay', True, 0.07), row('ideal', True, 0.02)]
    ablation = [row('delay_no_compensation', False, 0.9, 0.0),
                row('delay_no_compensation', False, 1.1, 0.0)]
    lines, problems = ablation_table.table(realism, ablation)
    assert not problems and len(lines) == 3
    assert lines[2].startswith('| delay | compensation | 2 / 2 | 1.00 / 0.00 | 0.060 / 1.000 |')
    _, problems = ablation_table.table(realism, [row('wind_no_x', True, 0.1),
                                                 row('oddly_named', True, 0.1)])
    assert problems == ['wind_no_x: no runs of wind in the realism sweep',
                        'oddly_named: not <case>_no_<capability> or <case>_with_<capability>']
    # with_: the ablation has it on, the realism sweep off
    lines, problems = ablation_table.table(realism, [row('delay_with_gate', False, 0.3)])
    assert not problems
    assert lines[2].startswith('| delay | gate (off in live.yaml) | 1 / 2 | 0.00 / 1.00 | '
                               '0.300 / 0.060 |'), lines[2]


def test_figures_leave_failed_runs_out_of_the_errors():
    runs, rate, p10, med, p90, frac = ablation_table.figures(
        [row('a', True, 0.05), row('a', False, '', status='failed')])
    assert runs == 2 and rate == 0.5 and med == pytest.approx(0.05)
