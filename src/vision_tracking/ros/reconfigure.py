"""dynamic_reconfigure for what people tune while a node runs, with the parameter schemas as
the source: no .cfg file, no generated code. The server's description (type, default,
range, doc and unit) is built from the schema's Params; a change is checked by the same
schema as a start-up value, and one that fails is refused (the old configuration stays,
the reason is logged) instead of reaching the node.

    Reconfigure(schema, names, values, apply)

serves ``names`` (params of ``schema``, private to the node) on the node's
``~set_parameters`` / ``~parameter_descriptions`` / ``~parameter_updates``, as
dynamic_reconfigure does; ``apply(changes)`` is called with the checked values that changed
(a dict); it may raise ConfigError (values that are fine alone but not together), and the
change is refused. rqt_reconfigure and dynamic_reconfigure's Client (the
``reconfigure`` script) use it.
"""
import math
import types

import rospy

from vision_tracking.config import ConfigError

#: schema kinds -> dynamic_reconfigure types
_TYPES = {'float': 'double', 'int': 'int', 'bool': 'bool', 'str': 'str'}
_INT_MIN, _INT_MAX = -2 ** 31, 2 ** 31 - 1


def _bounds(p, kind):
    if kind == 'double':
        return (float(p.lo) if p.lo is not None else -math.inf,
                float(p.hi) if p.hi is not None else math.inf)
    if kind == 'int':
        return (int(p.lo) if p.lo is not None else _INT_MIN,
                int(p.hi) if p.hi is not None else _INT_MAX)
    if kind == 'bool':
        return False, True
    return '', ''


def _typed(kind, v):
    return float(v) if kind == 'double' else int(v) if kind == 'int' else \
        bool(v) if kind == 'bool' else str(v)


def config_type(schema, names, values):
    """A dynamic_reconfigure config type (what a .cfg file generates) for the params
    ``names`` of ``schema``, their defaults ``values`` (dict, the node's start values)."""
    params = []
    for n in names:
        p = schema.by_name[n]
        kind = _TYPES[p.kind]
        lo, hi = _bounds(p, kind)
        edit = ''
        if p.choices is not None:
            edit = repr({'enum': [{'name': str(c), 'type': kind, 'value': c, 'srcline': 0,
                                   'srcfile': '', 'description': str(c), 'ctype': kind,
                                   'cconsttype': 'const ' + kind}
                                  for c in p.choices], 'enum_description': p.doc})
        params.append({'name': n, 'type': kind, 'default': _typed(kind, values[n]),
                       'level': 1, 'description': p.doc + (' [%s]' % p.unit if p.unit else ''),
                       'min': lo, 'max': hi, 'srcline': 0, 'srcfile': '', 'edit_method': edit,
                       'ctype': kind, 'cconsttype': 'const ' + kind})
    group = {'name': 'Default', 'type': '', 'state': True, 'cstate': 'true', 'id': 0,
             'parent': 0, 'parameters': params, 'groups': [], 'srcline': 0, 'srcfile': '',
             'class': 'DEFAULT', 'parentclass': '', 'parentname': 'Default',
             'field': 'default', 'upper': 'DEFAULT', 'lower': 'groups'}
    t = types.SimpleNamespace(config_description=group, min={}, max={}, defaults={},
                              level={}, type={}, all_level=1)
    for q in params:
        t.min[q['name']], t.max[q['name']] = q['min'], q['max']
        t.defaults[q['name']], t.level[q['name']] = q['default'], q['level']
        t.type[q['name']] = q['type']
    return t


class Reconfigure(object):
    """A dynamic_reconfigure server for the ``names`` of ``schema`` (see the module)."""

    def __init__(self, schema, names, values, apply):
        from dynamic_reconfigure.server import Server
        self.schema, self.names, self.apply = schema, list(names), apply
        self.type = config_type(schema, self.names, values)
        self.current = {n: self.type.defaults[n] for n in self.names}
        self.server = Server(self.type, self.on_request)

    def on_request(self, config, level):
        changes = {}
        try:
            for n in self.names:
                v = self.schema.by_name[n].check(config[n])
                if v != self.current[n]:
                    changes[n] = v
            if changes:
                self.apply(dict(changes))
        except ConfigError as e:
            rospy.logwarn('%s: reconfigure refused: %s' % (rospy.get_name(), e))
            for n in self.names:
                config[n] = self.current[n]
            return config
        if changes:
            self.current.update(changes)
            rospy.loginfo('%s: reconfigured %s' % (
                rospy.get_name(), ', '.join('%s = %s' % kv for kv in sorted(changes.items()))))
        return config


def main(argv=None):
    """``rosrun vision_tracking reconfigure NODE [NAME=VALUE ...]``: set params of a running
    node's dynamic_reconfigure server (Debian ships no dynparam), then print its
    configuration; without NAME=VALUE, print it. Values are YAML (2.5, true, rank)."""
    import argparse
    import sys
    import yaml
    ap = argparse.ArgumentParser(prog='reconfigure', description=main.__doc__)
    ap.add_argument('node', help='the node, e.g. /tracker/trajectory_follower')
    ap.add_argument('changes', nargs='*', metavar='NAME=VALUE')
    ap.add_argument('--timeout', type=float, default=10.0, help='s to wait for the node')
    args = ap.parse_args(rospy.myargv(argv if argv is not None else sys.argv)[1:])
    changes = {}
    for c in args.changes:
        if '=' not in c:
            ap.error('%r is not NAME=VALUE' % c)
        k, v = c.split('=', 1)
        changes[k] = yaml.safe_load(v)
    from dynamic_reconfigure.client import Client
    rospy.init_node('reconfigure', anonymous=True, disable_signals=True)
    client = Client(args.node, timeout=args.timeout)
    config = client.update_configuration(changes) if changes else client.get_configuration()
    for k in sorted(config):
        if k != 'groups':
            print('%s: %s' % (k, config[k]))
    refused = {k: v for k, v in changes.items() if config.get(k) != v}
    if refused:
        print('refused (see the node\'s log): %s' % ', '.join(sorted(refused)), file=sys.stderr)
        sys.exit(1)
