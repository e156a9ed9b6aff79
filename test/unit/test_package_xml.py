"""package.xml as a ROS toolchain reads it: every rosdep key valid, every import of the
package's code declared, every script executable in git.

A key is valid when it is a ROS package that rospkg finds here, or in the project's own
list ``test/rosdep_keys.yaml`` (checked against rosdistro's rosdep files by hand:
catkin_lint has no rosdep database here)."""
import ast
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import yaml

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
KEYS = yaml.safe_load(open(os.path.join(ROOT, 'test', 'rosdep_keys.yaml')))


def depends():
    """{tag: set of keys} of package.xml (depend counts as build, exec and test)."""
    root = ET.parse(os.path.join(ROOT, 'package.xml')).getroot()
    out = {}
    for e in root:
        if e.tag.endswith('depend'):
            out.setdefault(e.tag, set()).add(e.text.strip())
    return out


def ros_packages():
    import rospkg
    return set(rospkg.RosPack().list())


def imports(folder):
    """Top-level modules imported by the Python files under ``folder`` (scripts too)."""
    mods = set()
    for base, _, files in os.walk(os.path.join(ROOT, folder)):
        for f in files:
            path = os.path.join(base, f)
            if not (f.endswith('.py') or folder == 'scripts'):
                continue
            tree = ast.parse(open(path).read(), path)
            for n in ast.walk(tree):
                if isinstance(n, ast.Import):
                    mods.update(a.name.split('.')[0] for a in n.names)
                elif isinstance(n, ast.ImportFrom) and n.level == 0 and n.module:
                    mods.add(n.module.split('.')[0])
    return mods


def key_of(module):
    return KEYS['modules'].get(module, module)


def undeclared(folders, declared):
    """The imports of ``folders`` that are not the package itself, the standard library, a
    local test helper or a key in ``declared``: {module: key}."""
    local = {os.path.splitext(f)[0] for d in ('test/unit', 'test/node', 'test/rostest', 'test',
                                                'tools')
             for f in os.listdir(os.path.join(ROOT, d))}
    out = {}
    for folder in folders:
        for m in imports(folder):
            if m in sys.stdlib_module_names or m == 'vision_tracking' or m in local:
                continue
            if key_of(m) not in declared:
                out[m] = key_of(m)
    return out


def test_every_rosdep_key_is_valid():
    valid = ros_packages() | set(KEYS['ros']) | set(KEYS['system'])
    bad = {tag: sorted(keys - valid) for tag, keys in depends().items() if keys - valid}
    assert not bad, 'unknown rosdep keys in package.xml (not a ROS package here, not in ' \
        'test/rosdep_keys.yaml): %s' % bad


def test_the_list_of_keys_catches_a_wrong_one():
    valid = ros_packages() | set(KEYS['ros']) | set(KEYS['system'])
    assert 'rospkg' not in valid          # the Python module's name, not its rosdep key
    assert 'python3-rospkg' in valid and 'tf2_msgs' in valid and 'rospy' in valid


def test_every_import_is_declared():
    d = depends()
    run = d.get('exec_depend', set()) | d.get('depend', set())
    test = run | d.get('test_depend', set())
    missing = undeclared(['src', 'scripts'], run)
    assert not missing, 'imported by the package but not exec_depend in package.xml: %s' \
        % missing
    missing = undeclared(['test'], test)
    assert not missing, 'imported by the tests but not declared in package.xml: %s' % missing


def test_an_undeclared_import_is_found(tmp_path):
    assert undeclared(['src'], set()) and 'tf2_msgs' in undeclared(['src'], set()).values()
    assert key_of('cv2') == 'python3-opencv'


def test_every_script_is_executable_in_git():
    out = subprocess.run(['git', 'ls-files', '-s', 'scripts'], cwd=ROOT, capture_output=True,
                         text=True)
    if out.returncode == 0:
        modes = dict((line.split()[3], line.split()[0]) for line in out.stdout.splitlines())
    else:                                # a copy of a checkout: the files' own modes
        modes = {'scripts/' + f: '100755' if os.access(os.path.join(ROOT, 'scripts', f),
                                                       os.X_OK) else '100644'
                 for f in os.listdir(os.path.join(ROOT, 'scripts'))}
    assert modes, 'no scripts in git'
    assert all(m == '100755' for m in modes.values()), \
        'not executable in git: %s' % sorted(k for k, m in modes.items() if m != '100755')
