"""The parameter schemas: checking, naming, and agreement with the README, config/ and the
launch files (no master)."""
import os
import re
import xml.etree.ElementTree as ET

import pytest
import yaml

from vision_tracking import constants
from vision_tracking import params as P
from vision_tracking.config import ConfigError

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))

SCHEMA = P.Schema('demo', [
    P.pos('rate', 20.0, 'a rate', 'Hz'),
    P.integer('n', 3, lo=1, doc='a count'),
    P.choice('mode', 'a', ('a', 'b'), 'a choice'),
    P.vector('xyz', (1.0, 2.0, 3.0), 3, 'a point', 'm'),
    P.pos('cam/rate', 10.0, 'a nested rate', 'Hz'),
])


def test_defaults_and_overrides():
    p = SCHEMA.resolve({'rate': 5, 'cam': {'rate': 2.5}})
    assert p.rate == 5.0 and isinstance(p.rate, float) and p['cam/rate'] == 2.5
    assert p.n == 3 and p.mode == 'a' and p.xyz == (1.0, 2.0, 3.0)
    assert SCHEMA.resolve({'cam/rate': 4.0})['cam/rate'] == 4.0     # flat or nested


@pytest.mark.parametrize('given, name', [
    ({'rate': 0}, '~rate'), ({'rate': 'fast'}, '~rate'), ({'rate': float('nan')}, '~rate'),
    ({'n': 1.5}, '~n'), ({'n': 0}, '~n'), ({'n': True}, '~n'), ({'mode': 'c'}, '~mode'),
    ({'xyz': [1, 2]}, '~xyz'), ({'xyz': [1, 2, 'x']}, '~xyz[2]'), ({'cam': {'rate': -1}},
                                                                   '~cam/rate'),
    ({'colour': 'red'}, '~colour'), ({'cam': {'fps': 3}}, '~cam/fps'),
])
def test_a_bad_value_is_named(given, name):
    with pytest.raises(ConfigError) as e:
        SCHEMA.resolve(given)
    assert name in str(e.value)


def test_a_composed_schema_names_the_node_param():
    node = P.Schema('node', SCHEMA.prefixed('sub_'))
    with pytest.raises(ConfigError) as e:
        node.resolve({'sub_rate': -1})
    assert '~sub_rate' in str(e.value)
    p = node.resolve({'sub_n': 7})
    sub = p.section('sub_')
    assert sub.n == 7 and sub.label('n') == '~sub_n'
    assert SCHEMA.resolve(sub).n == 7               # a checked section passes through


def test_a_schema_default_must_be_valid():
    with pytest.raises(ConfigError):
        P.pos('rate', -1.0, 'a bad default')


def test_markdown_table():
    table = SCHEMA.markdown().split('\n')
    assert table[0] == '| param | default | unit | range | meaning |'
    assert '| `~rate` | 20 | Hz | > 0 | a rate |' in table
    assert '| `~mode` | a |  | a \\| b | a choice |' in table
    assert len(table) == 2 + len(SCHEMA.params)


# -- agreement with the rest of the package -----------------------------------------------
@pytest.mark.needs_tf2
def test_the_doc_tables_are_the_schemas():
    from tools import doc_params
    from vision_tracking.ros.schemas import NODES
    texts = doc_params.docs()
    found = [n for t in texts.values() for n in doc_params.blocks(t)]
    assert sorted(found) == sorted(NODES), 'a node has no table in doc/, or two'
    for path, text in texts.items():
        assert doc_params.render(text) == text, \
            '%s: parameter tables disagree with the schemas: run tools/doc_params.py' % path


@pytest.mark.needs_tf2
def test_every_config_file_fits_its_schema():
    from vision_tracking.ros.schemas import CONFIGS, NODES
    files = sorted(f for f in os.listdir(os.path.join(ROOT, 'config')) if f.endswith('.yaml'))
    assert sorted(CONFIGS) == files, 'a config file is not tied to a node'
    for name, target in CONFIGS.items():
        data = yaml.safe_load(open(os.path.join(ROOT, 'config', name))) or {}
        sections = {None: target} if isinstance(target, str) else target
        for section, node in sections.items():
            values = data if section is None else data[section]
            NODES[node].resolve(values)              # raises ConfigError naming the key
        if not isinstance(target, str):
            assert sorted(data) == sorted(target), name


@pytest.mark.needs_tf2
def test_no_config_file_repeats_a_default():
    """Every default is written once, in its schema: a config value equal to it says
    nothing and goes stale when the default changes (tools/config_defaults.py --drop)."""
    from tools import config_defaults
    from vision_tracking.ros.schemas import CONFIGS
    for name in CONFIGS:
        data = yaml.safe_load(open(os.path.join(ROOT, 'config', name))) or {}
        assert config_defaults.redundant(name, data) == [], name


def _launch_args(name):
    root = ET.parse(os.path.join(ROOT, 'launch', name)).getroot()
    return {a.get('name'): a.get('default') for a in root.findall('arg')}


def test_launch_defaults_are_the_constants():
    x, y, z, yaw = constants.PAPER_START
    for name, keys in (('sim.launch', ('tracker_x', 'tracker_y', 'tracker_z', 'tracker_yaw')),
                       ('demo.launch', ('tracker_x', 'tracker_y', 'tracker_z', 'tracker_yaw')),
                       ('localization.launch', ('x', 'y', 'z', 'yaw'))):
        args = _launch_args(name)
        assert [float(args[k]) for k in keys] == pytest.approx([x, y, z, yaw], abs=1e-4), name
    sim = _launch_args('sim.launch')
    assert [float(sim[k]) for k in ('target_x', 'target_y', 'target_z', 'target_yaw')] == \
        pytest.approx(constants.TARGET_START)
    pos = yaml.safe_load(_launch_args('perception.launch')['initial_position'])
    assert pos == pytest.approx(constants.PAPER_START_POSITION)


def test_the_readme_layout_is_the_tree():
    text = open(os.path.join(ROOT, 'README.md')).read()
    layout = text[text.index('## Layout'):]
    layout = layout[layout.index('```') + 3:]
    layout = layout[:layout.index('```')]
    src = os.path.join(ROOT, 'src', 'vision_tracking')
    named = set(re.findall(r'[\w.*-]+/?', layout))
    for entry in sorted(os.listdir(src)):
        if entry.startswith('__'):
            continue
        shown = entry + '/' if os.path.isdir(os.path.join(src, entry)) else entry
        assert shown in named, '%s is not in the README layout' % shown
    import glob
    files = {os.path.basename(f) for top in ('src', 'tools', 'bench', 'scripts', 'test')
             for f in glob.glob(os.path.join(ROOT, top, '**', '*'), recursive=True)}
    files |= set(os.listdir(ROOT))
    for word in named:
        if word.endswith('.py') and '*' not in word:
            assert word in files, '%s in the README layout does not exist' % word


@pytest.mark.needs_tf2
def test_the_dynamic_reconfigure_description_is_the_schema():
    """ros/reconfigure builds dynamic_reconfigure's config type from a schema: types,
    defaults (the node's values), bounds and docs are the schema's; dynamic_reconfigure
    encodes it."""
    from dynamic_reconfigure.encoding import encode_description
    from vision_tracking.control.live import LiveController
    from vision_tracking.ros.reconfigure import config_type
    from vision_tracking.nodes.trajectory_follower import SCHEMA
    names = ['live/' + n for n in LiveController.TUNABLE]
    values = {n: v for n, v in SCHEMA.defaults().items() if n in names}
    values['live/kp'] = 2.5
    t = config_type(SCHEMA, names, values)
    assert t.defaults['live/kp'] == 2.5 and t.type['live/kp'] == 'double'
    assert t.min['live/kp'] == 0.0 and t.max['live/kp'] == float('inf')
    msg = encode_description(t)
    assert sorted(p.name for p in msg.groups[0].parameters) == sorted(names)
    kp = [p for p in msg.groups[0].parameters if p.name == 'live/kp'][0]
    doc = [p for p in SCHEMA if p.name == 'live/kp'][0].doc
    assert kp.type == 'double' and kp.description.startswith(doc)


def test_an_old_name_is_taken_for_the_new_and_listed_as_deprecated():
    from vision_tracking.control.tracker import SCHEMA       # trajectory_follower's renames
    p = SCHEMA.resolve({'live_kp': 2.0, 'live': {'ki': 0.1}, 'live_target_model': 'velocity'})
    assert p['live/kp'] == 2.0 and p['live/ki'] == 0.1 and p['live/target/model'] == 'velocity'
    assert sorted(p.deprecated) == [('live_kp', 'live/kp'),
                                    ('live_target_model', 'live/target/model')]
    assert SCHEMA.resolve({'live': {'kp': 2.0}}).deprecated == []
    with pytest.raises(ConfigError) as e:           # both: which one would win?
        SCHEMA.resolve({'live_kp': 2.0, 'live/kp': 1.0})
    assert '~live_kp' in str(e.value) and '~live/kp' in str(e.value)
    with pytest.raises(ConfigError):                # an old name's value is checked too
        SCHEMA.resolve({'live_kp': -1.0})
    with pytest.raises(ValueError):                 # a rename to what is not declared
        P.Schema('x', [P.num('a/b', 1.0, 'b')], renamed={'a_c': 'a/c'})
