"""The simulator's start-up and pacing, ROS-free: which of the nodes it waits for are
still missing, when /clock is due, and how long to wait to keep a real-time factor.

Times: sim time in integer ns or s, wall time in s.
"""
import time

from vision_tracking import params as P
from vision_tracking.config import ConfigError

#: the clock's ~params (the sim_bridge node's): its rate and cap, its hold for the pipeline's
#: lag, the nodes it waits for before it starts
SCHEMA = P.Schema('pacing', [
    P.nonneg('max_rtf', 0.0, 'cap on the real-time factor (0: as fast as possible)', '-'),
    P.nonneg('max_catch_up', 0.1, 'wall time the clock may make up at most after it fell '
             'behind ~max_rtf (a slow step, a hold): the rest is forgiven, so the cap holds '
             'over any stretch. Made up in full, 5 s behind after a slow start ran the next '
             'seconds at 1.7x: a node respawning then missed 1.7x as much sim time', 's'),
    P.nonneg('duration', 0.0, 'sim time after which the node exits (0: never)', 's'),
    P.pos('clock_rate', 50.0, 'rate of /clock (each message is a write to every node)', 'Hz'),
    P.items('lag_topics', [], 'stamped outputs of the pipeline (e.g. tracker/slam_out_pose, '
            'tracker/target_detection) that the clock waits for: it holds while the latest '
            'one is more than ~max_lag behind (as fast as possible, never faster than the '
            'nodes keep up)'),
    P.items('tick_topics', [], "the ~tick topics of the nodes that command on ticks of "
            "their pose (vision_tracking/Tick: the follower's, the target drivers'), each "
            "'topic' or 'topic:input', input the stamped topic the clock sees that pose on "
            "(the follower's pose from tf: the localization's ~lag_topics pose; default: the "
            "Tick's own): with the sensors' links on (~lockstep), once that pose of a tick is "
            'out the clock waits until the tick is done and its cmd_vel is in, so that such a '
            'command is made on the same inputs and applied at the same instant on a loaded '
            'machine as on an idle one (Ticks; at most ~answer_timeout a tick)'),
    P.nonneg('max_lag', 0.05, 'sim time a ~lag_topics stream may fall behind the clock', 's'),
    P.pos('max_hold', 0.05, 'wall time the clock holds for the pipeline at most per step '
          '(per message played: replay_player)', 's'),
    P.pos('answer_timeout', 0.5, "with the sensors' links on: wall time the clock waits at "
          'most, after a link delivered a reading, for the answers to it of the ~lag_topics '
          "that follow that link (an image's detection, and when it found the target the "
          "follower's reference; a scan's pose): the pipeline's compute time is free in sim "
          'time, and a delayed estimate reaches the follower at its delivery\'s clock on a '
          'loaded machine as on an idle one (sim.links.Answers)', 's'),
    P.pos('lag_silence', 0.5, 'an output the clock waits for (~lag_topics; replay_player: '
          '~answers) silent this long (wall) holds nothing (its node died)', 's'),
    P.flag('wait_for_launch', True, 'hold the clock at 0 until every node of the roslaunch '
           'that started this one is up (the start-up handshake): a node of this package '
           'once it says it is ready (its ~ready), another once it has registered a topic; '
           "and every node at the other end of the simulator's own topics connected"),
    P.items('wait_for_nodes', [], 'more nodes (names, relative to this node\'s namespace) that '
            'the clock waits for until they say they are ready (~ready): nodes that another '
            "launch starts, such as a rostest's test node"),
    P.items('wait_for', [], "topics ('topic' or 'topic:n') whose nodes must be up before the "
            "clock starts (n live connections for the sim's own topics, /tf_static included, and "
            'every node registered at their other end connected; for the others n nodes): '
            'for nodes outside the handshake'),
    P.nonneg('wait_timeout', 60.0, 'wall time to wait for them at most', 's'),
])


def parse_wait_for(items, resolve=lambda name: name):
    """[(resolved topic, n)] from ``items`` ['topic' | 'topic:n', ...] (n >= 0, default 1;
    0: no count, only the registered nodes connected);
    ``resolve`` turns a relative name into a global one (rospy.resolve_name)."""
    if not isinstance(items, (list, tuple)):
        raise ConfigError('~wait_for must be a list of "topic" or "topic:n", got %r' % (items,))
    out = []
    for it in items:
        name, _, n = str(it).partition(':')
        try:
            n = int(n) if n else 1
        except ValueError:
            raise ConfigError('~wait_for: bad entry %r (want "topic" or "topic:n")' % it)
        if not name or n < 0:
            raise ConfigError('~wait_for: bad entry %r (want "topic" or "topic:n")' % it)
        out.append((resolve(name), n))
    return out


def parse_tick_topics(items, resolve=lambda name: name):
    """{resolved tick topic: resolved input topic, or '' (the Tick's own)} from ``items``
    ['topic' | 'topic:input', ...] (~tick_topics)."""
    if not isinstance(items, (list, tuple)):
        raise ConfigError('~tick_topics must be a list of "topic" or "topic:input", got %r'
                          % (items,))
    out = {}
    for it in items:
        name, _, input = str(it).partition(':')
        if not name:
            raise ConfigError('~tick_topics: bad entry %r (want "topic" or "topic:input")' % it)
        out[resolve(name)] = resolve(input) if input else ''
    return out


#: a node's ~ready while it sets itself up (ros.lifecycle.init), before its URI (ready)
STARTING = 'starting'
#: topics every rospy node registers at init, before its own
INIT_TOPICS = ('/rosout', '/clock')


def node_of_process(process):
    """The node name of a roslaunch process name ('tracker/target_detector-3' ->
    '/tracker/target_detector')."""
    return '/' + process.rsplit('-', 1)[0].lstrip('/')


def expected_nodes(processes, me, named=()):
    """The nodes the clock waits for: {node name: must say it is ready} from ``processes``
    (the process names of the roslaunch that started ``me``, this node, which is left out,
    as are processes that are not nodes: 'master') and the ``named`` nodes (resolved
    names, which must say it)."""
    out = {}
    for name in processes:
        head, _, counter = name.rpartition('-')
        node = node_of_process(name)
        if head and counter.isdigit() and node != me:   # not roslaunch's 'master'
            out[node] = False
    for node in named:
        out[node] = True
    return out


def not_ready(expected, uris, ready, topics):
    """The sorted (node, why) of ``expected`` ({node: must say it is ready},
    expected_nodes') that are not ready:

    - 'not registered': ``uris`` ({node: URI} of the nodes the master knows) has none;
    - 'not ready': a node that says when it is ready (``ready``, {node: its ~ready}: this
      package's nodes set it to STARTING at init and to their URI once set up) has not
      said its URI (a value an earlier run left is another URI), or a node that must say
      it has said nothing;
    - 'no topic': another node (no ~ready) has registered none of its own topics yet
      (``topics``, {node: its topics but INIT_TOPICS})."""
    out = []
    for node, must in sorted(expected.items()):
        uri = uris.get(node)
        if not uri:
            out.append((node, 'not registered'))
        elif node in ready or must:
            if ready.get(node) != uri:
                out.append((node, 'not ready'))
        elif not topics.get(node):
            out.append((node, 'no topic'))
    return out


def missing(wait_for, connected, registered, peers=None):
    """The (topic, n, absent) of ``wait_for`` that are not ready yet, ``absent`` the sorted
    names of the nodes still missing (empty when only the count is short).

    For the simulator's own topics, ``connected`` (topic -> its live connections: the set
    of the node names at their other ends, or only their count) must hold n, and every node
    of ``peers`` (topic -> the other nodes registered with the master at the other end:
    the subscribers of what it publishes, the publishers of what it subscribes to) must be
    connected: a node registers before it connects, and one that is registered but not
    yet connected would miss the start (with only a count, a node connected twice, or the
    simulator's own subscription to its /clock, stands in for it). For the other topics,
    ``registered`` (topic -> the set of other nodes publishing or subscribing) must hold
    n."""
    peers = peers or {}
    out = []
    for t, n in wait_for:
        want = set(peers.get(t, ()))
        if t in connected:
            have = connected[t]
            if isinstance(have, int):
                absent = []
                ready = have >= max(n, len(want))
            else:
                absent = sorted(want - set(have))
                ready = len(have) >= n and not absent
        else:
            absent = []
            ready = len(registered.get(t, ())) >= n
        if not ready:
            out.append((t, n, absent))
    return out


class Pacer(object):
    """/clock every 1/``clock_rate`` s of sim time, and the wall time to sleep so that the
    real-time factor stays at most ``max_rtf`` (0: as fast as possible) over any stretch:
    behind by more than ``max_catch_up`` s of wall time, the rest is forgiven (the run goes
    on at ``max_rtf`` from there, it does not race to make it up)."""

    def __init__(self, clock_rate, max_rtf, min_sleep=0.002, max_catch_up=float('inf')):
        self.period_ns = int(1e9 / clock_rate)
        self.max_rtf = float(max_rtf)
        self.min_sleep = min_sleep
        self.max_catch_up = float(max_catch_up)
        self.forgiven = 0.0              # wall s the pace was behind and will not make up
        self.last_ns = -self.period_ns

    def clock_due(self, now_ns, force=False):
        """True (and noted) when a /clock message is due at ``now_ns``; ``force``: whenever
        none went out at ``now_ns`` yet (a link's delivery)."""
        if now_ns - self.last_ns >= self.period_ns or (force and now_ns != self.last_ns):
            self.last_ns = now_ns
            return True
        return False

    def sleep_for(self, sim_s, wall_elapsed_s):
        """Wall seconds to sleep now (0: none) at ``sim_s`` after ``wall_elapsed_s``."""
        if self.max_rtf <= 0:
            return 0.0
        ahead = sim_s / self.max_rtf + self.forgiven - wall_elapsed_s
        if ahead < -self.max_catch_up:
            self.forgiven += -self.max_catch_up - ahead
            ahead = -self.max_catch_up
        return ahead if ahead > self.min_sleep else 0.0


class LagGate(object):
    """Holds the simulator while the pipeline lags: for each followed topic the stamp
    (sim s) of its latest message and when it came (wall s). ``lagging(sim_s, wall_s)``
    names the topics whose latest stamp is more than ``max_lag`` s of sim time behind
    ``sim_s``; a topic silent for ``silence`` s of wall time (its node died, or it never
    publishes in this run) holds nothing."""

    def __init__(self, max_lag, silence):
        self.max_lag = float(max_lag)
        self.silence = float(silence)
        self.latest = {}

    def heard(self, topic, stamp_s, wall_s):
        self.latest[topic] = (stamp_s, wall_s)

    def lagging(self, sim_s, wall_s, refs=None):
        """``refs``: {topic: sim s} that a topic lags behind instead of ``sim_s`` (a topic
        made from a delayed sensor's readings: sim.links.Answers)."""
        refs = refs or {}
        # heard() runs in the subscribers' threads: a topic's first message adds a key
        # while the simulator's thread reads them (a copy, made under the GIL)
        return [t for t, (s, w) in list(self.latest.items())
                if wall_s - w < self.silence and refs.get(t, sim_s) - s > self.max_lag]

    def unheard(self, topics):
        """The ``topics`` never heard (a wrong name holds nothing, silently)."""
        return [t for t in topics if t not in self.latest]


def unheard(topic, publishers):
    """The warning for a ~lag_topics ``topic`` nothing was heard on in the first 10 s,
    ``publishers``: how many this node is connected to (none: the name is likely wrong;
    some: they have nothing to say yet, as the follower before it sees a target)."""
    why = ('%d publisher(s) connected, nothing sent yet' % publishers if publishers else
           'nobody publishes it: is the name right?')
    return ('~lag_topics %s: nothing heard in 10 s (%s); the clock waits for it from its '
            'first message' % (topic, why))


def hold(lagging, max_hold, sleep, clock=time.perf_counter, period=0.0005):
    """Wait while ``lagging()`` (a list, empty when nothing lags) names something, at
    most ``max_hold`` s of ``clock`` (wall s), polling every ``period`` s with
    ``sleep(s)``; returns the wall s held."""
    t0 = clock()
    while lagging() and clock() - t0 < max_hold:
        sleep(period)
    return clock() - t0


def summary(sim_s, wall_s, held_s, counts):
    """The run's summary (text): ``sim_s`` simulated in ``wall_s`` (s), ``held_s`` wall s
    the clock held for the pipeline, ``counts`` {topic: messages} (/clock last)."""
    lines = ['%.2f s simulated in %.2f s wall (real-time factor %.2f; %.2f s held for the '
             'pipeline)' % (sim_s, wall_s, sim_s / max(wall_s, 1e-9), held_s)]
    for topic in sorted(counts, key=lambda k: (k == '/clock', k)):
        n = counts[topic]
        lines.append('  %-44s %6d msgs  %6.1f Hz (sim)' % (topic, n, n / max(sim_s, 1e-9)))
    return '\n'.join(lines)


def in_stamp_order(messages, window):
    """The ``messages`` (an iterable of (key, item), keys in s: a message's header stamp,
    or its time in the bag when it has none) in the order of their keys, each held back
    until a message ``window`` s later has come or the input ends (0: the input's order).
    A bag's order is that of the recorder's arrivals, and a recorder starved on a loaded
    machine wrote the IMU up to 0.47 s after scans of the same instant (replayed in that
    order, the scan matcher levelled those scans with an old attitude: slam_ate_m 10.8 mm
    against the live run's 1.1). Equal keys keep the input's order. Yields the items."""
    import heapq
    heap, n = [], 0
    for key, item in messages:
        heapq.heappush(heap, (key, n, item))
        n += 1
        while heap and heap[0][0] <= key - window:
            yield heapq.heappop(heap)[2]
    while heap:
        yield heapq.heappop(heap)[2]


class InputGate(object):
    """Holds a player while the pipeline has not yet answered what it was given: for each
    (output, input) pair (the scan matcher's slam_out_pose answers each scan with the
    scan's stamp) ``lagging(wall_s)`` names the outputs whose latest stamp is before the
    latest input stamp ``sent`` (s of sim time). Unlike :class:`LagGate` it does not hold
    for the gap between two inputs. An output silent for ``silence`` s of wall time while
    its inputs go out (its node died, or it never answers in this run) holds nothing; one
    not heard yet holds nothing either (the start)."""

    def __init__(self, pairs, silence):
        self.pairs = dict(pairs)                      # output -> input
        self.inputs = {i: o for o, i in self.pairs.items()}
        self.silence = float(silence)
        self.sent_ = {}                               # input -> latest stamp sent
        self.latest = {}                              # output -> (stamp, wall s)

    def sent(self, topic, stamp_s):
        if topic in self.inputs:
            self.sent_[topic] = stamp_s

    def heard(self, topic, stamp_s, wall_s):
        self.latest[topic] = (stamp_s, wall_s)

    def lagging(self, wall_s):
        return [o for o, (s, w) in list(self.latest.items())   # see LagGate.lagging
                if wall_s - w < self.silence and s < self.sent_.get(self.pairs[o], s) - 1e-6]


class Ticks(object):
    """The periodic nodes' ticks the clock waits for (the ~tick_topics, each a node's
    vision_tracking/Tick): a node that commands on ticks of its pose (the follower, a
    target driver) makes each on the same inputs, and its command is applied at the same
    instant, on a loaded machine as on an idle one, not whenever its messages arrive.

    A node announces its next tick (:meth:`heard`: when it is due, the topic whose message
    makes it, how many cmd_vel the node has published so far). The tick is due once a
    message of that input stamped at or after it is out: one of the simulator's own topics
    published at this instant (``published``), or a pipeline's output the clock follows
    with a stamp (``stamps``: the pose answering a scan). A due tick holds the clock
    (:meth:`owed`) until the node has announced a later one and every cmd_vel it says it
    published has come (:meth:`command`, counted by the publishing node: the commands come
    on another connection). A topic that does not answer within ``timeout`` s (wall) is let
    go for that tick and not waited for again until it answers (a node that died); one
    never heard holds nothing (the start). (No silence rule: a node between its ticks is
    silent by design.) Times: sim ns, wall s.
    """

    def __init__(self, timeout):
        self.timeout = float(timeout)
        self.next = {}                   # topic -> (next tick ns, caller, commands, input)
        self.since = {}                  # topic -> wall s its owed tick started being owed
        self.commands = {}               # caller -> cmd_vel messages heard from it
        self.quiet = set()               # topics let go: not waited for until they answer
        self.missed = 0                  # ticks let go at the timeout

    def heard(self, topic, next_ns, caller, commands, input):
        """``topic``'s node ``caller`` announced its next tick at ``next_ns``, made by a
        message of topic ``input``, having published ``commands`` cmd_vel so far."""
        self.next[topic] = (int(next_ns), caller, int(commands), input)
        self.since.pop(topic, None)
        self.quiet.discard(topic)

    def command(self, caller):
        """A cmd_vel from node ``caller`` came."""
        self.commands[caller] = self.commands.get(caller, 0) + 1

    def owed(self, now_ns, wall_s, published=(), stamps=None):
        """The topics (sorted) whose due tick is not done yet (no later tick announced, or
        its commands not all in), at ``now_ns``: ``published`` the topics whose messages of
        this instant are out, ``stamps`` {topic: the latest stamp (ns) heard on it}."""
        stamps = stamps or {}
        out = []
        for topic, (n, caller, commands, input) in list(self.next.items()):
            if topic in self.quiet:
                continue
            due = (input in published and n <= now_ns) or stamps.get(input, -1) >= n
            if due or self.commands.get(caller, 0) < commands:
                since = self.since.setdefault(topic, wall_s)
                if wall_s - since > self.timeout:
                    self.missed += 1
                    self.quiet.add(topic)
                    continue
                out.append(topic)
        return sorted(out)
