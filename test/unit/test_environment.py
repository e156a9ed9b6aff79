"""The environment's checks (vision_tracking.environment): a library installed twice is
found, a part of one copy is not a second copy, a pybullet that cannot import beside numpy
gives a clear error; and the Python 3.8 tier's static check (tools/api_check.py) finds a
name a library lacks."""
import importlib
import os
import subprocess
import sys

import pytest

from vision_tracking import environment as env

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))


def package(base, name, init=True, files=('core.py',)):
    d = base / name
    d.mkdir(parents=True)
    if init:
        (d / '__init__.py').write_text('')
    for f in files:
        (d / f).write_text('')
    return d


def test_a_library_in_two_folders_is_found_twice(tmp_path):
    a, b = tmp_path / 'dist', tmp_path / 'venv'
    package(a, 'matplotlib')
    (a / 'matplotlib-3.6.3.egg-info').mkdir()
    package(b, 'matplotlib')
    (b / 'matplotlib-3.9.2.dist-info').mkdir()
    path = [str(a), str(b)]
    assert env.copies('matplotlib', path) == [str(a), str(b)]
    dups = env.duplicates(['matplotlib', 'numpy'], path)
    assert dups == {'matplotlib': [str(a), str(b)]}
    text = env.describe(dups)
    assert 'matplotlib is installed 2 times' in text and '(3.6.3)' in text and '(3.9.2)' in text


def test_a_namespace_portion_counts_when_its_distribution_installed_it(tmp_path):
    """pip's Matplotlib ships mpl_toolkits as a namespace portion: beside the
    distribution's regular package it is a second copy (the case that broke Axes3D)."""
    dist, venv = tmp_path / 'dist', tmp_path / 'venv'
    package(dist, 'mpl_toolkits')
    mt = package(venv, 'mpl_toolkits', init=False, files=())
    package(mt, 'mplot3d')
    (venv / 'matplotlib-3.9.2.dist-info').mkdir()
    assert env.copies('mpl_toolkits', [str(dist), str(venv)]) == [str(dist), str(venv)]


def test_a_part_of_one_copy_is_not_a_second_one(tmp_path):
    """Debian's python3-numpy puts numpy/core/<one .so> in another folder, with no
    metadata: not a copy. Headers alone are no code either."""
    main, arch = tmp_path / 'python3', tmp_path / 'python3.11'
    package(main, 'numpy')
    (main / 'numpy-1.24.2.egg-info').mkdir()
    core = package(arch, 'numpy', init=False, files=())
    package(core, 'core', init=False, files=('_multiarray_umath.cpython-311.so',))
    package(tmp_path / 'headers', 'numpy', init=False, files=('arrayobject.h',))
    assert env.copies('numpy', [str(main), str(arch), str(tmp_path / 'headers')]) == [
        str(main)]


def test_a_module_file_and_a_compiled_one_count(tmp_path):
    a, b = tmp_path / 'a', tmp_path / 'b'
    a.mkdir()
    b.mkdir()
    (a / 'cv2.cpython-311-x86_64-linux-gnu.so').write_text('')
    package(b, 'cv2')
    assert env.copies('cv2', [str(a), str(b), str(a)]) == [str(a), str(b)]
    assert env.copies('cv2', [str(tmp_path / 'missing')]) == []


def test_this_environment_is_one():
    """The environment the tests run in (the make path's venv, or the Python 3.8 tier's)
    holds one copy of each library."""
    assert env.duplicates() == {}
    env.check()


def test_a_pybullet_built_for_another_numpy_is_named(tmp_path, monkeypatch):
    fake = tmp_path / 'fake'
    fake.mkdir()
    (fake / 'pybullet.py').write_text(
        'raise ImportError("numpy.core.multiarray failed to import")\n')
    monkeypatch.syspath_prepend(str(fake))
    monkeypatch.delitem(sys.modules, 'pybullet', raising=False)
    importlib.invalidate_caches()
    with pytest.raises(env.EnvironmentProblem) as e:
        env.pybullet()
    assert 'built against a newer numpy' in str(e.value)
    assert 'pybullet==%s' % env.PYBULLET_FOR_OLD_NUMPY in str(e.value)
    monkeypatch.delitem(sys.modules, 'pybullet', raising=False)


def test_the_api_check_finds_a_name_a_library_lacks(tmp_path):
    src = tmp_path / 'mod.py'
    src.write_text('import cv2\nimport sys\nimport numpy as np\n'
                   'cv2.connectedComponentsWithStats\nnp.linalg.norm\n'
                   'cv2.NO_SUCH_NAME_IN_OPENCV\nsys.no_such_name\n'
                   'from numpy import no_such_function\n')
    out = subprocess.run([sys.executable, os.path.join(ROOT, 'tools', 'api_check.py'),
                          str(src)], capture_output=True, text=True)
    assert out.returncode == 1, out.stdout + out.stderr
    assert 'cv2 has no NO_SUCH_NAME_IN_OPENCV' in out.stdout
    assert 'sys has no no_such_name' in out.stdout
    assert 'numpy has no no_such_function' in out.stdout
    assert '3 missing' in out.stdout
    src.write_text('import cv2\ncv2.CCL_GRANA\ncv2.connectedComponentsWithStatsWithAlgorithm\n')
    out = subprocess.run([sys.executable, os.path.join(ROOT, 'tools', 'api_check.py'),
                          str(src)], capture_output=True, text=True)
    assert out.returncode == 0 and '0 missing' in out.stdout, out.stdout
