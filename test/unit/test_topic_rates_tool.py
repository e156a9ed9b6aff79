"""tools/topic_rates.py's arithmetic: messages per simulated second between two snapshots
of the nodes' own counters."""
from tools import topic_rates


def test_rates_between_two_snapshots_most_messages_first():
    a = {('/clock', '/sim_bridge', '/follower'): (100, 1200),
         ('/scan', '/sim_bridge', '/matcher'): (80, 800000),
         ('/clock', '/sim_bridge', '/rosout'): (None, 600)}
    b = {('/clock', '/sim_bridge', '/follower'): (1100, 13200),
         ('/scan', '/sim_bridge', '/matcher'): (880, 8800000),
         ('/clock', '/sim_bridge', '/rosout'): (None, 6600),
         ('/tf', '/matcher', '/follower'): (400, 40000)}       # connected after the first
    rows = topic_rates.rates(a, b, 20.0)
    assert [r[:4] for r in rows] == [
        ('/clock', '/sim_bridge', '/follower', 50.0), ('/scan', '/sim_bridge', '/matcher', 40.0),
        ('/tf', '/matcher', '/follower', 20.0), ('/clock', '/sim_bridge', '/rosout', None)]
    assert rows[1][4] == 400.0                                  # kB per s
    text = topic_rates.table(rows, 20.0, ['mode:=live'])
    assert '| /follower | 70.0 |' in text and '| /matcher | 40.0 |' in text
    assert 'n/a (roscpp)' in text and 'total 110 messages per simulated second' in text
