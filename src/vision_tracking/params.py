"""One declarative parameter schema per component: name, type, default, unit, range, meaning.

A :class:`Schema` merges given values over its defaults, rejects unknown keys and checks
each value; a bad one raises :class:`~vision_tracking.config.ConfigError` naming the
``~param`` as the node knows it (a schema composed into a node's schema under a prefix
names ``~live/kp``, not ``~kp``). The docs' parameter tables are made from the schemas
(``tools/doc_params.py``, in doc/) and a test checks that they and ``config/*.yaml`` agree.

Nested names (``camera/rate``) stand for ROS's nested private params (``~camera/rate``);
:meth:`Schema.resolve` accepts them nested or flat. A schema's ``renamed`` (old name ->
new) takes a parameter's old name for one release: the value goes to the new name, and
the Params it resolves to lists the pair in ``deprecated`` (a node warns, naming both).
"""
from vision_tracking.config import ConfigError
from vision_tracking.config import finite as _number

KINDS = ('float', 'int', 'bool', 'str', 'vector', 'list')


class Param(object):
    """One parameter.

    kind: float | int | bool | str | vector (``length`` floats) | list (any YAML list).
    lo, hi: inclusive bounds (numbers); ``above`` excludes ``lo`` itself (> lo).
    choices: the values a str (or int) may take.
    """

    __slots__ = ('name', 'kind', 'default', 'doc', 'unit', 'lo', 'hi', 'above', 'choices',
                 'length')

    def __init__(self, name, kind, default, doc, unit='', lo=None, hi=None, above=False,
                 choices=None, length=None):
        if kind not in KINDS:
            raise ValueError('kind %r of %s is not one of %s' % (kind, name, KINDS))
        self.name, self.kind, self.default, self.doc = name, kind, default, doc
        self.unit, self.lo, self.hi, self.above = unit, lo, hi, above
        self.choices = tuple(choices) if choices is not None else None
        self.length = length
        self.check(default, '')          # a schema's own default must be valid

    def renamed(self, name):
        p = Param.__new__(Param)
        for s in Param.__slots__:
            setattr(p, s, getattr(self, s))
        p.name = name
        return p

    def check(self, value, prefix=''):
        """``value`` converted to the param's kind, or ConfigError naming ``~prefix+name``."""
        label = '~%s%s' % (prefix, self.name)
        k = self.kind
        if k == 'float':
            v = _number(label, value)
        elif k == 'int':
            if isinstance(value, bool) or not isinstance(value, int):
                if isinstance(value, float) and value.is_integer():  # novermin (float.is_integer)
                    value = int(value)
                else:
                    raise ConfigError('%s must be an integer, got %r' % (label, value))
            v = int(value)
        elif k == 'bool':
            if not isinstance(value, bool):
                raise ConfigError('%s must be true or false, got %r' % (label, value))
            v = value
        elif k == 'str':
            if not isinstance(value, str):
                raise ConfigError('%s must be a string, got %r' % (label, value))
            v = value
        elif k == 'vector':
            if isinstance(value, (str, bytes)) or not hasattr(value, '__len__') \
                    or len(value) != self.length:
                raise ConfigError('%s must be a list of %d numbers, got %r'
                                  % (label, self.length, value))
            v = tuple(_number('%s[%d]' % (label, i), x) for i, x in enumerate(value))
            for i, x in enumerate(v):
                self._bounds('%s[%d]' % (label, i), x, value)
            return v
        else:
            if not isinstance(value, (list, tuple)):
                raise ConfigError('%s must be a list, got %r' % (label, value))
            return list(value)
        if self.choices is not None and v not in self.choices:
            raise ConfigError('%s must be one of %s, got %r'
                              % (label, ', '.join(map(str, self.choices)), value))
        if k in ('float', 'int'):
            self._bounds(label, v, value)
        return v

    def _bounds(self, label, v, raw):
        if self.lo is not None and (v <= self.lo if self.above else v < self.lo):
            raise ConfigError('%s must be %s %g, got %r'
                              % (label, '>' if self.above else '>=', self.lo, raw))
        if self.hi is not None and v > self.hi:
            raise ConfigError('%s must be <= %g, got %r' % (label, self.hi, raw))

    def range_text(self):
        """The allowed values as doc text: ``> 0``, ``[0, 1]``, ``rank | nearest``."""
        if self.choices is not None:
            return ' \\| '.join(map(str, self.choices))
        lo = None if self.lo is None else '%g' % self.lo
        hi = None if self.hi is None else '%g' % self.hi
        if lo is not None and hi is not None and not self.above:
            return '[%s, %s]' % (lo, hi)
        parts = []
        if lo is not None:
            parts.append('%s %s' % ('>' if self.above else '>=', lo))
        if hi is not None:
            parts.append('<= %s' % hi)
        return ', '.join(parts)

    def default_text(self):
        d = self.default
        if isinstance(d, bool):
            return 'true' if d else 'false'
        if isinstance(d, str):
            return d if d else "''"
        if isinstance(d, (list, tuple)):
            return '[%s]' % ', '.join('%g' % x if isinstance(x, (int, float)) else str(x)
                                      for x in d)
        return '%g' % d


class Params(dict):
    """Checked values (a dict, also by attribute); ``label(name)`` is the ``~param`` as
    the node knows it, for errors that involve more than one value."""

    def __init__(self, values, prefix=''):
        dict.__init__(self, values)
        self.prefix = prefix
        self.deprecated = []             # [(old, new)] names: see Schema.renamed

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name)

    def label(self, name):
        return '~%s%s' % (self.prefix, name)

    def section(self, prefix):
        """The values whose names start with ``prefix``, without it (a sub-schema's)."""
        return Params({k[len(prefix):]: v for k, v in self.items() if k.startswith(prefix)},
                      self.prefix + prefix)


class Schema(object):
    """The parameters of one component (``name``), in order."""

    def __init__(self, name, params, renamed=None):
        self.name = name
        self.params = list(params)
        self.by_name = {p.name: p for p in self.params}
        if len(self.by_name) != len(self.params):
            raise ValueError('schema %s declares a parameter twice' % name)
        #: {old name: its new name}, taken with a deprecation for one release
        self.renamed = dict(renamed or {})
        wrong = [n for o, n in self.renamed.items() if n not in self.by_name or o in self.by_name]
        if wrong:
            raise ValueError('schema %s renames to what it does not declare, or from what it '
                             'does: %s' % (name, ', '.join(wrong)))

    def __iter__(self):
        return iter(self.params)

    def __contains__(self, name):
        return name in self.by_name

    def defaults(self):
        return {p.name: p.default for p in self.params}

    def prefixed(self, prefix, exclude=()):
        """This schema's params named ``prefix + name`` (for composing a node's schema)."""
        return [p.renamed(prefix + p.name) for p in self.params if p.name not in exclude]

    def renames(self, prefix, old_prefix, exclude=()):
        """{``old_prefix + name``: ``prefix + name``} of :meth:`prefixed`'s flat params (a
        group's old flat names, for a composing schema's ``renamed``), with this schema's
        own ``renamed`` carried over."""
        out = {old_prefix + p.name: prefix + p.name for p in self.params
               if p.name not in exclude and '/' not in p.name}
        out.update({old_prefix + o: prefix + n for o, n in self.renamed.items()})
        return {o: n for o, n in out.items() if o != n}

    def resolve(self, given=None, prefix=''):
        """Checked :class:`Params`: ``given`` (dict, nested or flat) over the defaults.

        An unknown key or a bad value raises ConfigError naming ``~prefix+key``.
        A :class:`Params` (already checked, e.g. against a node's schema that composes this
        one) gives its values for this schema's names; its other keys are not this
        component's business.
        """
        if isinstance(given, Params):
            if set(given) == set(self.by_name):
                return given
            given = {k: v for k, v in given.items() if k in self.by_name}
        flat = flatten(given or {})
        deprecated = []
        for old in sorted(set(flat) & set(self.renamed)):
            new = self.renamed[old]
            if new in flat:
                raise ConfigError('~%s%s and ~%s%s are both given: ~%s%s is the old name of '
                                  '~%s%s' % (prefix, old, prefix, new, prefix, old, prefix, new))
            flat[new] = flat.pop(old)
            deprecated.append((prefix + old, prefix + new))
        for k, v in list(flat.items()):
            if v == {} and any(n.startswith(k + '/') for n in self.by_name):
                del flat[k]                 # an empty section (quadrotor: {}): nothing given
            elif k not in self.by_name:
                raise ConfigError('~%s%s is not a parameter of %s (known: %s)'
                                  % (prefix, k, self.name, ', '.join(sorted(self.by_name))))
        out = {}
        for p in self.params:
            out[p.name] = p.check(flat[p.name], prefix) if p.name in flat else \
                (tuple(p.default) if p.kind == 'vector' else
                 list(p.default) if p.kind == 'list' else p.default)
        out = Params(out, prefix)
        out.deprecated = deprecated      # [(~old, ~new)] of the old names given
        return out

    def markdown(self):
        """The docs' table of these params."""
        rows = ['| param | default | unit | range | meaning |', '| --- | --- | --- | --- | --- |']
        for p in self.params:
            rows.append('| `~%s` | %s | %s | %s | %s |' % (
                p.name, p.default_text(), p.unit, p.range_text(), p.doc.replace('|', '\\|')))
        return '\n'.join(rows)


def flatten(d, prefix=''):
    """{'camera': {'rate': 20}} -> {'camera/rate': 20}; flat keys stay as they are."""
    out = {}
    for k, v in d.items():
        key = prefix + str(k)
        if isinstance(v, dict) and v:
            out.update(flatten(v, key + '/'))
        else:
            out[key] = v
    return out


def configure(schema, params, overrides):
    """``schema.resolve`` of ``params`` (dict or Params) with keyword ``overrides``: how a
    component takes its parameters (``Component(params, **overrides)``)."""
    prefix = getattr(params, 'prefix', '')
    if overrides:
        merged = dict(params or {})
        merged.update(overrides)
        return schema.resolve(merged, prefix)
    return schema.resolve(params, prefix)


# -- shorthands for declaring ---------------------------------------------------------
def num(name, default, doc, unit='', lo=None, hi=None, above=False):
    return Param(name, 'float', default, doc, unit, lo, hi, above)


def pos(name, default, doc, unit=''):
    """A finite float > 0."""
    return Param(name, 'float', default, doc, unit, lo=0.0, above=True)


def nonneg(name, default, doc, unit=''):
    """A finite float >= 0."""
    return Param(name, 'float', default, doc, unit, lo=0.0)


def integer(name, default, doc, unit='', lo=None, hi=None, choices=None):
    return Param(name, 'int', default, doc, unit, lo, hi, choices=choices)


def choice(name, default, choices, doc):
    return Param(name, 'str', default, doc, choices=choices)


def text(name, default, doc):
    return Param(name, 'str', default, doc)


def flag(name, default, doc):
    return Param(name, 'bool', default, doc)


def vector(name, default, length, doc, unit=''):
    return Param(name, 'vector', list(default), doc, unit, length=length)


def items(name, default, doc):
    return Param(name, 'list', list(default), doc)
