"""rosdep's resolution of a package.xml key, read from rosdistro's files (test/rosdep/):
the system keys of rosdep/base.yaml and rosdep/python.yaml, the ROS packages of a
distribution.yaml. No rosdep and no network needed.

A system key's entry maps an OS to: a list of packages (the OS's default installer), null
(not available), a dict of installers (``pip: {packages: [...]}``), or a dict of releases
(codename or ``'*'``) whose values are again one of these. An OS ``'*'`` stands for any."""
import os

import yaml

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
DB = os.path.join(ROOT, 'test', 'rosdep')
#: the installers rosdep knows (a dict keyed by one of these is not a dict of releases)
INSTALLERS = {'apt', 'pip', 'source', 'homebrew', 'macports', 'dnf', 'yum', 'pacman',
              'portage', 'zypper', 'apk', 'pkg', 'nix', 'opkg', 'gem', 'npm', 'conda'}
#: the platforms the package is released for: (os, codename, default installer)
PLATFORMS = (('ubuntu', 'focal', 'apt'), ('debian', 'bookworm', 'apt'))

_LOADER = getattr(yaml, 'CSafeLoader', yaml.SafeLoader)


def load(name, folder=DB):
    with open(os.path.join(folder, name)) as f:
        return yaml.load(f, Loader=_LOADER)


def system_keys(folder=DB):
    """{key: entry} of base.yaml and python.yaml."""
    keys = dict(load('base.yaml', folder))
    keys.update(load('python.yaml', folder))
    return keys


def ros_packages(folder=DB, distribution='noetic-distribution.yaml'):
    """The ROS package names released in ``distribution`` (a repository's ``release:
    packages:``, or the repository's own name where it lists none)."""
    out = set()
    for name, repo in (load(distribution, folder).get('repositories') or {}).items():
        release = (repo or {}).get('release')
        if not release:
            continue
        out.update(release.get('packages') or [name])
    return out


def _installer_packages(value, default):
    """(installer, [packages]) of an OS's or a release's value, or None (not available)."""
    if value is None:
        return None
    if isinstance(value, list):
        return default, list(value)
    if isinstance(value, dict):
        found = [k for k in value if k in INSTALLERS]
        if not found:
            return 'release-dict'
        inst = found[0]
        spec = value[inst]
        pkgs = spec.get('packages', []) if isinstance(spec, dict) else (spec or [])
        return inst, list(pkgs)
    return None


def resolve(key, entry, os_name, codename, default='apt'):
    """What rosdep installs for system key ``key`` (its ``entry``) on ``os_name``
    ``codename``: (installer, [packages]), or None when the key has no rule there."""
    if not isinstance(entry, dict):
        return None
    value = entry[os_name] if os_name in entry else entry.get('*')
    if os_name not in entry and '*' not in entry:
        return None
    got = _installer_packages(value, default)
    if got == 'release-dict':
        if codename in value:
            got = _installer_packages(value[codename], default)
        elif '*' in value:
            got = _installer_packages(value['*'], default)
        else:
            return None
        if got == 'release-dict':
            return None
    return got


def unresolved(keys, system, ros):
    """{key: [platform, ...]} of the ``keys`` that rosdep cannot resolve on one of
    PLATFORMS: neither a ROS package of ``ros`` nor a system key of ``system`` with a rule
    for that platform."""
    out = {}
    for key in sorted(keys):
        if key in ros:
            continue
        for os_name, codename, default in PLATFORMS:
            if key not in system or resolve(key, system[key], os_name, codename,
                                            default) is None:
                out.setdefault(key, []).append('%s %s' % (os_name, codename))
    return out
