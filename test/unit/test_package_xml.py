"""package.xml as a ROS toolchain reads it: every rosdep key resolves in rosdistro's
database (test/rosdep/, as `rosdep install` would on Ubuntu focal with ROS Noetic and on
Debian bookworm), every import of the package's code declared, every script executable
in git."""
import ast
import filecmp
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest
import rosdep_db

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
#: the project's shared reference, where a copy lies beside the checkout
SHARED = os.path.join(ROOT, '..', 'shared', 'reference', 'rosdep')
#: Python modules imported under another name than their rosdep key
MODULE_KEYS = {
    'yaml': 'python3-yaml', 'numpy': 'python3-numpy', 'cv2': 'python3-opencv',
    'scipy': 'python3-scipy', 'matplotlib': 'python3-matplotlib', 'rospkg': 'python3-rospkg',
    'pybullet': 'python3-pybullet-pip', 'pytest': 'python3-pytest', 'Xlib': 'python3-xlib',
    'psutil': 'python3-psutil',
}
#: modules of a feature's own pip requirements (no rosdep key): module -> the file
FEATURE_REQUIREMENTS = {'dask': 'requirements-sweep.txt', 'distributed': 'requirements-sweep.txt'}


@pytest.fixture(scope='module')
def db():
    """(system keys, Noetic's ROS packages)."""
    return rosdep_db.system_keys(), rosdep_db.ros_packages()


def depends(path=os.path.join(ROOT, 'package.xml')):
    """{tag: set of keys} of package.xml (depend counts as build, exec and test)."""
    root = ET.parse(path).getroot()
    out = {}
    for e in root:
        if e.tag.endswith('depend'):
            out.setdefault(e.tag, set()).add(e.text.strip())
    return out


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
    return MODULE_KEYS.get(module, module)


def undeclared(folders, declared):
    """The imports of ``folders`` that are not the package itself, the standard library, a
    local test helper (or the checkout's tools and bench packages) or a key in ``declared``:
    {module: key}."""
    local = {os.path.splitext(f)[0] for d in ('test/unit', 'test/node', 'test/rostest', 'test',
                                                'tools')
             for f in os.listdir(os.path.join(ROOT, d))} | {'tools', 'bench'}   # packages
    out = {}
    for folder in folders:
        for m in imports(folder):
            if stdlib(m) or m == 'vision_tracking' or m in local:
                continue
            if m in FEATURE_REQUIREMENTS and module_required(m, FEATURE_REQUIREMENTS[m]):
                continue
            if key_of(m) not in declared:
                out[m] = key_of(m)
    return out


def test_every_rosdep_key_resolves_on_focal_and_bookworm(db):
    """In test/rosdep/, which is the project's shared reference where a copy of it lies
    beside the checkout (as in CI)."""
    if os.path.isdir(SHARED):
        names = ('base.yaml', 'python.yaml', 'noetic-distribution.yaml')
        _, mismatch, errors = filecmp.cmpfiles(SHARED, rosdep_db.DB, names, shallow=False)
        assert not mismatch and not errors, 'test/rosdep/ differs from %s: %s' % (
            SHARED, mismatch + errors)
    system, ros = db
    keys = set().union(*depends().values())
    assert len(keys) > 20
    bad = rosdep_db.unresolved(keys, system, ros)
    assert not bad, 'package.xml keys that rosdep cannot resolve (test/rosdep/): %s' % bad


def test_an_unknown_key_fails(db, tmp_path):
    """The check is shown to fail: package.xml with python3-dask (no rosdep key) and a
    Python module's name instead of its key."""
    system, ros = db
    xml = open(os.path.join(ROOT, 'package.xml')).read().replace(
        '</package>', '<exec_depend>python3-dask</exec_depend>'
        '<exec_depend>rospkg</exec_depend><exec_depend>hector_mapping</exec_depend>'
        '</package>')
    (tmp_path / 'package.xml').write_text(xml)
    bad = rosdep_db.unresolved(set().union(*depends(str(tmp_path / 'package.xml')).values()),
                               system, ros)
    assert bad == {'python3-dask': ['ubuntu focal', 'debian bookworm'],
                   'rospkg': ['ubuntu focal', 'debian bookworm']}
    # hector_mapping is a Noetic package: it resolves
    assert 'hector_mapping' in ros and 'tf2_ros' in ros and 'rospy' in ros


def rosdep_env(tmp_path):
    """An environment in which rosdep itself reads test/rosdep/ (file:// sources and a
    rosdistro index of Noetic alone), its cache in ``tmp_path``: rosdep updated."""
    sources = tmp_path / 'sources.list.d'
    sources.mkdir()
    (sources / '20-default.list').write_text(''.join(
        'yaml file://%s\n' % os.path.join(rosdep_db.DB, f) for f in ('base.yaml', 'python.yaml')))
    (tmp_path / 'index.yaml').write_text(
        'distributions:\n  noetic:\n    distribution: [file://%s]\n'
        '    distribution_status: end-of-life\n    distribution_type: ros1\n'
        '    python_version: 3\ntype: index\nversion: 4\n'
        % os.path.join(rosdep_db.DB, 'noetic-distribution.yaml'))
    env = dict(os.environ, ROSDEP_SOURCE_PATH=str(sources), ROS_HOME=str(tmp_path / 'home'),
               ROSDISTRO_INDEX_URL='file://%s' % (tmp_path / 'index.yaml'),
               ROS_DISTRO='noetic', ROS_PYTHON_VERSION='3')
    rosdep = shutil.which('rosdep')
    assert rosdep, 'rosdep is not installed (make test installs it: tools/setup.sh test-deps)'
    r = subprocess.run([rosdep, 'update', '--include-eol-distros'], env=env,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    return rosdep, env


def test_rosdep_itself_resolves_the_package_on_focal_and_bookworm(tmp_path):
    """rosdep's own resolution (not ours) on the same database: `rosdep install
    --simulate` for Ubuntu focal with Noetic, every system key for Debian bookworm; and
    package.xml with python3-dask (as it was) fails so."""
    rosdep, env = rosdep_env(tmp_path)
    focal = ['--os=ubuntu:focal', '--rosdistro', 'noetic']
    r = subprocess.run([rosdep, 'install', '--simulate', '--from-paths', ROOT, '--ignore-src']
                       + focal, env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and 'Cannot locate' not in r.stdout + r.stderr, \
        r.stdout + r.stderr
    ros = rosdep_db.ros_packages()
    keys = sorted(k for k in set().union(*depends().values()) if k not in ros)
    assert 'python3-pybullet-pip' in keys and len(keys) >= 8
    r = subprocess.run([rosdep, 'resolve'] + keys + ['--os=debian:bookworm'], env=env,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    assert '#pip\npybullet' in r.stdout and '#apt\npython3-matplotlib' in r.stdout, r.stdout
    old = tmp_path / 'old' / 'vision_tracking'
    old.mkdir(parents=True)
    (old / 'package.xml').write_text(open(os.path.join(ROOT, 'package.xml')).read().replace(
        '</package>', '<exec_depend>python3-dask</exec_depend></package>'))
    r = subprocess.run([rosdep, 'install', '--simulate', '--from-paths', str(old.parent),
                        '--ignore-src'] + focal, env=env, capture_output=True, text=True,
                       timeout=120)
    assert r.returncode != 0 and 'Cannot locate rosdep definition for [python3-dask]' in \
        r.stdout + r.stderr, r.stdout + r.stderr


def test_the_resolution_reads_rosdeps_forms(db):
    """A list, an installer dict, releases with a '*' and a null."""
    system, _ = db
    assert rosdep_db.resolve('python3-numpy', system['python3-numpy'], 'ubuntu', 'focal') \
        == ('apt', ['python3-numpy'])
    assert rosdep_db.resolve('python3-pybullet-pip', system['python3-pybullet-pip'],
                             'debian', 'bookworm') == ('pip', ['pybullet'])
    assert rosdep_db.resolve('python3-catkin-lint', system['python3-catkin-lint'], 'debian',
                             'bookworm') == ('apt', ['catkin-lint'])
    assert rosdep_db.resolve('python3-catkin-lint', system['python3-catkin-lint'], 'debian',
                             'stretch') is None
    assert rosdep_db.resolve('x', {'ubuntu': ['a']}, 'debian', 'bookworm') is None


def test_every_import_is_declared():
    d = depends()
    run = d.get('exec_depend', set()) | d.get('depend', set())
    test = run | d.get('test_depend', set())
    missing = undeclared(['src', 'scripts'], run)
    assert not missing, 'imported by the package but not exec_depend in package.xml: %s' \
        % missing
    missing = undeclared(['test'], test)
    assert not missing, 'imported by the tests but not declared in package.xml: %s' % missing


def stdlib(module):
    """Whether ``module`` is of the standard library (Python 3.8 has no
    sys.stdlib_module_names: there, its import path decides)."""
    names = getattr(sys, 'stdlib_module_names', None)
    if names is not None:
        return module in names
    if module in sys.builtin_module_names:
        return True
    import importlib.util
    import sysconfig
    try:
        spec = importlib.util.find_spec(module)
    except (ImportError, ValueError):
        return False
    if spec is None or not spec.origin or spec.origin in ('built-in', 'frozen'):
        return spec is not None
    lib = os.path.realpath(sysconfig.get_paths()['stdlib'])
    origin = os.path.realpath(spec.origin)
    return origin.startswith(lib + os.sep) and 'site-packages' not in origin and \
        'dist-packages' not in origin


def module_required(module, requirements):
    """Whether the pip requirements file ``requirements`` names ``module``."""
    with open(os.path.join(ROOT, requirements)) as f:
        return any(line.split('#')[0].strip().lower().startswith(module.lower())
                   for line in f)


def test_an_undeclared_import_is_found(tmp_path):
    assert undeclared(['src'], set()) and 'tf2_msgs' in undeclared(['src'], set()).values()
    assert key_of('cv2') == 'python3-opencv'
    assert stdlib('json') and stdlib('os') and stdlib('sys') and not stdlib('numpy')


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
