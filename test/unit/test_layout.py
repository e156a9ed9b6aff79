"""The package's layering, read from its imports (AST, every import in a module, also
inside functions): the core is ROS-free (rospy and tf2_ros only in nodes/, ros/ and cli/),
the simulator stands alone (sim/ imports none of control/, evaluation/, nodes/, ros/),
nodes/ holds nodes only, and one module reaches into rospy's private API."""
import ast
import glob
import os
import re

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
PKG = os.path.join(ROOT, 'src', 'vision_tracking')
#: the ROS side: the nodes, what they share (ros/), the command-line programs (cli/)
ROS_SIDE = ('nodes', 'ros', 'cli')


def imported(path):
    """Every module ``path`` imports, dotted ('vision_tracking.control.paths', 'rospy')."""
    with open(path) as f:
        tree = ast.parse(f.read(), path)
    out = set()
    for n in ast.walk(tree):
        if isinstance(n, ast.Import):
            out.update(a.name for a in n.names)
        elif isinstance(n, ast.ImportFrom) and n.module and n.level == 0:
            out.add(n.module)
            out.update('%s.%s' % (n.module, a.name) for a in n.names)
    return out


def modules(sub=''):
    return sorted(glob.glob(os.path.join(PKG, sub, '**', '*.py'), recursive=True))


def offenders(paths, banned):
    """{module path: sorted banned imports} of ``paths``; ``banned`` dotted prefixes."""
    out = {}
    for p in paths:
        bad = sorted(m for m in imported(p)
                     if any(m == b or m.startswith(b + '.') for b in banned))
        if bad:
            out[os.path.relpath(p, ROOT)] = bad
    return out


def core_modules():
    return [p for p in modules()
            if not any(os.sep + d + os.sep in p for d in ROS_SIDE)]


def test_the_core_imports_no_rospy():
    core = core_modules()
    assert len(core) > 20
    # (rosbag is allowed: reading a bag needs no master, offline.py does it)
    assert offenders(core, ('rospy', 'tf2_ros', 'vision_tracking.nodes',
                            'vision_tracking.ros', 'vision_tracking.cli')) == {}


def test_the_simulator_imports_no_control_evaluation_or_node():
    sim = modules('sim')
    assert len(sim) > 5
    assert offenders(sim, ('vision_tracking.control', 'vision_tracking.evaluation',
                           'vision_tracking.nodes', 'vision_tracking.ros', 'rospy')) == {}


def test_nodes_holds_nodes_only():
    """Every module of nodes/ is a node: a main() that a scripts/ entry runs."""
    nodes = [p for p in modules('nodes') if not p.endswith('__init__.py')]
    assert len(nodes) >= 10
    entries = {}
    for s in glob.glob(os.path.join(ROOT, 'scripts', '*')):
        with open(s) as f:
            text = f.read()
        entries.update((m, os.path.basename(s)) for m in imported_from(text))
    not_nodes = []
    for p in nodes:
        name = os.path.splitext(os.path.basename(p))[0]
        with open(p) as f:
            tree = ast.parse(f.read(), p)
        has_main = any(isinstance(n, ast.FunctionDef) and n.name == 'main' for n in tree.body)
        if not has_main or 'vision_tracking.nodes.%s' % name not in entries:
            not_nodes.append(name)
    assert not_nodes == []


def imported_from(text):
    """The modules a script's text imports from ('from M import main')."""
    return [n.module for n in ast.walk(ast.parse(text))
            if isinstance(n, ast.ImportFrom) and n.module]


def test_one_module_reaches_into_rospy_s_private_api():
    """rospy.impl only in ros/reconnect.py, whose behaviour test/node/test_reconnect.py pins
    (it fails when rospy's registration changes)."""
    users = []
    for p in modules():
        with open(p) as f:
            if 'rospy.impl' in f.read():
                users.append(os.path.relpath(p, PKG))
    assert users == [os.path.join('ros', 'reconnect.py')]


def test_a_banned_import_is_found(tmp_path):
    """The check itself: an import inside a function counts too."""
    p = tmp_path / 'm.py'
    p.write_text('import numpy\n\ndef f():\n    from vision_tracking.control.paths import Path2D\n')
    assert offenders([str(p)], ('vision_tracking.control',)) == {
        os.path.relpath(str(p), ROOT): ['vision_tracking.control.paths',
                                        'vision_tracking.control.paths.Path2D']}


#: core keywords whose default equals a node param's of the same name, and why that is
#: no restatement
NEUTRAL = {
    ('sim/sensors.py', 'exposure'): 'the ideal camera, as the simulator schema starts',
    ('sim/sensors.py', 'brightness_std'): 'the ideal camera',
    ('sim/sensors.py', 'noise_std'): 'the ideal camera',
    ('scripted_flights.py', 'settle'): "a scripted flight's hover, not the evaluator's ~settle",
    ('evaluation/metrics.py', 'offset'): "no shift (the target's own path), not a "
        "tracker's ~live/offset",
    ('scripted_flights.py', 'speed'):
        "a scripted flight's speed, not a look-alike's ~crossing/speed",
}


def restated(paths, schemas):
    """[(module, function, keyword, value)]: keyword defaults in ``paths`` equal to the
    default of a param of the same (last path component's) name in ``schemas``."""
    defaults = {}
    for schema in schemas:
        for p in schema:
            d = p.default
            defaults.setdefault(p.name.split('/')[-1], []).append(
                tuple(d) if isinstance(d, (list, tuple)) else d)
    out = []
    for path in paths:
        rel = os.path.relpath(path, PKG)
        with open(path) as f:
            tree = ast.parse(f.read(), path)
        for fn in ast.walk(tree):
            if not isinstance(fn, ast.FunctionDef):
                continue
            a = fn.args
            pos = a.posonlyargs + a.args
            pairs = list(zip(pos[len(pos) - len(a.defaults):], a.defaults)) + \
                [(k, d) for k, d in zip(a.kwonlyargs, a.kw_defaults) if d is not None]
            for arg, node in pairs:
                if arg.arg not in defaults or (rel, arg.arg) in NEUTRAL:
                    continue
                try:
                    value = ast.literal_eval(node)
                except ValueError:
                    continue                   # a name (a constant of the module)
                value = tuple(value) if isinstance(value, list) else value
                if value is not None and any(value == d and type(value) is type(d)
                                             for d in defaults[arg.arg]):
                    out.append((rel, fn.name, arg.arg, value))
    return out


@pytest.mark.needs_tf2
def test_no_core_signature_restates_a_node_param_default():
    """A tunable's default lives in its schema only: a core constructor or function takes
    it as an argument, or None for the schema's (STYLE: declared once)."""
    from vision_tracking.ros.schemas import NODES
    core = core_modules()
    assert restated(core, NODES.values()) == []


def test_a_restated_default_is_found(tmp_path):
    from vision_tracking import params as P
    p = tmp_path / 'm.py'
    p.write_text('def f(x, level=0.5, rank=3, name="a"):\n    pass\n')
    schema = P.Schema('s', [P.num('level', 0.5, 'doc'), P.integer('rank', 2, 'doc')])
    assert [r[1:] for r in restated([str(p)], [schema])] == [('f', 'level', 0.5)]




#: the longest line a launch file may have (#38: launch files without arithmetic)
MAX_LAUNCH_LINE = 150


def long_lines(paths, limit=MAX_LAUNCH_LINE):
    """[(path, line number, length)] of the lines of ``paths`` longer than ``limit``."""
    out = []
    for p in paths:
        with open(p) as f:
            for i, line in enumerate(f, 1):
                if len(line.rstrip('\n')) > limit:
                    out.append((os.path.relpath(p, ROOT), i, len(line.rstrip('\n'))))
    return out


def launch_files():
    return sorted(glob.glob(os.path.join(ROOT, 'launch', '*.launch')) +
                  glob.glob(os.path.join(ROOT, 'test', 'rostest', '*.test')))


def test_no_launch_line_is_longer_than_150_and_none_counts_subscribers():
    assert launch_files()
    assert long_lines(launch_files()) == []
    # the simulator's start-up is a handshake: no launch file lists whom it waits for
    counted = [os.path.relpath(p, ROOT) for p in launch_files()
               if '<arg name="wait_for" value=' in open(p).read()]
    assert counted == []


def test_a_long_launch_line_is_found(tmp_path):
    p = tmp_path / 'x.launch'
    p.write_text('<launch>\n  <arg name="a" value="%s"/>\n</launch>\n' % ('x' * 140))
    assert long_lines([str(p)]) == [(os.path.relpath(str(p), ROOT), 2, 166)]


def test_no_follower_state_is_retyped_as_text():
    """The follower's states are control.states.FollowerState everywhere in the package:
    no comparison with a state's bare text."""
    import re
    pat = re.compile(r"state\s*(?:==|!=|in|not in)\s*\(?\s*'(capturing|following|holding|"
                     r"searching|stopped|live)'")
    found = []
    for p in modules():
        with open(p) as f:
            for i, line in enumerate(f, 1):
                if pat.search(line):
                    found.append('%s:%d' % (os.path.relpath(p, PKG), i))
    assert found == []
    assert pat.search("if c.state in ('holding', 'stopped'):")


def unwritten_keys(schemas, source):
    """[(schema, key)]: keys of ``schemas`` that ``source`` (the package's text) does not
    spell as a user types them: neither quoted whole (``'camera/rate'``) nor a group's
    namespace composed by ``prefixed('live/')`` followed by the rest written so (``'kp'``).
    """
    prefixes = set(re.findall(r"prefixed\('([^']*/)'", source))

    def written(key):
        if "'%s'" % key in source or '"%s"' % key in source:
            return True
        return any(key.startswith(p) and written(key[len(p):]) for p in prefixes)
    return [(s.name, p.name) for s in schemas for p in s.params if not written(p.name)]


@pytest.mark.needs_tf2
def test_every_param_key_is_written_as_a_user_types_it():
    """A key such as ~live/kp is found by searching for it: written whole, or as its
    namespace ('live/', where the group is composed) and its name ('kp', where the group
    declares it); no group is spliced in under a flat prefix (``live_``), which spells no
    key as it is typed."""
    from vision_tracking.ros.schemas import NODES
    source = ''
    for path in glob.glob(os.path.join(PKG, '**', '*.py'), recursive=True):
        with open(path) as f:
            source += f.read()
    assert unwritten_keys(NODES.values(), source) == []
    assert re.findall(r"prefixed\('([^'/]+)'", source) == []      # live_, target_, ...


def test_an_unwritten_key_is_found():
    from vision_tracking import params as P
    s = P.Schema('x', [P.num('live/kp', 1.0, 'k'), P.num('live_ki', 1.0, 'k'),
                       P.num('rate', 1.0, 'r')])
    source = "P.num('kp', ...) ... SCHEMA.prefixed('live/') ... P.num('rate', ...)"
    assert unwritten_keys([s], source) == [('x', 'live_ki')]
    assert unwritten_keys([s], source.replace("'live/'", "'live_'")) == \
        [('x', 'live/kp'), ('x', 'live_ki')]


@pytest.mark.needs_tf2
def test_a_node_with_more_than_40_parameters_is_explained_in_the_docs():
    """doc/nodes.md names each node with more than ~40 parameters, with its count."""
    from vision_tracking.ros.schemas import NODES
    with open(os.path.join(ROOT, 'doc', 'nodes.md')) as f:
        doc = f.read()
    section = doc.split('## Parameters: names, groups', 1)[1].split('\n## ', 1)[0]
    explained = dict((n, int(c)) for n, c in
                     re.findall(r'^- `(\w+)` \((\d+) parameters\)', section, re.M))
    big = {n: len(s.params) for n, s in NODES.items() if len(s.params) > 40}
    assert explained == big
