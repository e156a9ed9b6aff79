"""The mutation check's own parts (tools/mutants.py): every mutant of test/mutants.yaml
applies to this checkout, a match survives reformatting, and a mutant that no longer
applies is an error with its name."""
import os

import pytest

from tools import mutants as mt

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def test_every_mutant_applies_and_changes_its_file():
    ms = mt.load()
    assert len(ms) >= 24
    assert {m['component'] for m in ms} >= {'perception', 'estimation', 'control',
                                           'evaluation', 'nodes', 'launch'}
    for m in ms:
        path, text, new = mt.mutate(ROOT, m)
        assert new != text, m['name']
        for t in m['tests']:
            f = t[len('rostest:'):] if t.startswith('rostest:') else t.split('::')[0]
            where = os.path.join(ROOT, 'test', 'rostest', f) if t.startswith('rostest:') \
                else os.path.join(ROOT, f)
            assert os.path.isfile(where), (m['name'], t)


SRC = '''def f(a, b):
    """doc"""
    x = a + b   # a comment
    if x > 3:
        return x * 2
    return -x


class C(object):
    def g(self, v):
        return [v[0] * 2.0, -v[1] * 2.0]
'''

REFORMATTED = '''def f(a, b):
    """doc"""
    x = (a +
         b)
    if (x >
            3):
        return x*2
    return -x


class C(object):
    def g(self, v):
        return [v[0]*2.0,
                -v[1] * 2.0]   # reformatted
'''


@pytest.mark.parametrize('src', [SRC, REFORMATTED])
def test_a_match_is_on_the_syntax_tree_not_the_text(src):
    m = {'name': 'flip', 'file': 'x.py', 'scope': 'C.g', 'find': '[v[0] * 2.0, -v[1] * 2.0]',
         'replace': '[v[0] * 2.0, v[1] * 2.0]'}
    out = mt.mutate_python(src, m)
    ns = {}
    exec(compile(out, 'x.py', 'exec'), ns)
    assert ns['C']().g([1.0, 1.0]) == [2.0, 2.0]
    stmt = {'name': 'cond', 'file': 'x.py', 'scope': 'f', 'find': 'x > 3', 'replace': 'x > 30'}
    ns = {}
    exec(compile(mt.mutate_python(src, stmt), 'x.py', 'exec'), ns)
    assert ns['f'](2, 2) == -4


@pytest.mark.parametrize('m, why', [
    ({'find': 'x = a - b', 'replace': 'pass'}, 'found 0 times'),
    ({'find': 'return x * 2', 'replace': 'return x * 2'}, 'leaves'),
    ({'find': 'x > 3', 'replace': 'x >'}, 'does not compile'),
    ({'scope': 'nope', 'find': 'x > 3', 'replace': 'x > 4'}, 'scope'),
])
def test_a_mutant_that_no_longer_applies_is_an_error_with_its_name(m, why):
    m = dict({'name': 'gone', 'file': 'x.py', 'scope': 'f'}, **m)
    with pytest.raises(mt.MutantError) as e:
        mt.mutate_python(SRC, m)
    assert 'gone' in str(e.value) and why in str(e.value)


LAUNCH = '''<launch>
  <node pkg="p" type="a" name="a">
    <param name="mode"
           value="live"/>
  </node>
  <node name="b" pkg="p" type="b"><param value="x" name="mode"/></node>
</launch>
'''


def test_a_launch_element_is_found_by_its_attributes_inside_its_node():
    m = {'name': 'drop', 'file': 'x.launch', 'within': {'tag': 'node', 'attrs': {'name': 'b'}},
         'element': {'tag': 'param', 'attrs': {'name': 'mode'}}, 'delete': True}
    out = mt.mutate_xml(LAUNCH, m)
    assert 'value="x"' not in out and 'value="live"' in out
    m['within'] = None
    with pytest.raises(mt.MutantError, match='drop.*found 2 times'):
        mt.mutate_xml(LAUNCH, m)
    s = dict(m, within={'tag': 'node', 'attrs': {'name': 'a'}}, delete=False,
             set={'value': 'paper'})
    assert 'value="paper"' in mt.mutate_xml(LAUNCH, s)
