"""Parameter validation shared by the core and the nodes.

A bad value raises :class:`ConfigError` whose message names the parameter, so a
node can stop at start-up with a message a user can act on.
"""
import math
import os


class ConfigError(ValueError):
    """A parameter has a bad value; the message names the parameter."""


def _number(name, value):
    """``value`` as a finite float, or ConfigError naming ``name`` (a bool is no number)."""
    if isinstance(value, bool):
        raise ConfigError('%s must be a number, got %r' % (name, value))
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ConfigError('%s must be a number, got %r' % (name, value))
    if not math.isfinite(v):
        raise ConfigError('%s must be finite, got %r' % (name, value))
    return v


def positive(name, value):
    """Return ``value`` as a float if it is finite and > 0, else raise ConfigError."""
    v = _number(name, value)
    if v <= 0.0:
        raise ConfigError('%s must be a finite number > 0, got %r' % (name, value))
    return v


def non_negative(name, value):
    """Return ``value`` as a float if it is finite and >= 0, else raise ConfigError."""
    v = _number(name, value)
    if v < 0.0:
        raise ConfigError('%s must be a finite number >= 0, got %r' % (name, value))
    return v


def finite(name, value):
    """Return ``value`` as a float if it is finite, else raise ConfigError."""
    return _number(name, value)


def vector(name, value, length):
    """Return ``value`` as a tuple of ``length`` finite floats, else raise ConfigError."""
    try:
        items = list(value)
    except TypeError:
        raise ConfigError('%s must be a list of %d numbers, got %r' % (name, length, value))
    if len(items) != length:
        raise ConfigError('%s must be a list of %d numbers, got %r' % (name, length, value))
    return tuple(finite('%s[%d]' % (name, i), x) for i, x in enumerate(items))


def existing_file(name, path):
    """Return ``path`` if it names a readable file, else raise ConfigError."""
    if not isinstance(path, str) or not os.path.isfile(path):
        raise ConfigError('%s: no such file: %r' % (name, path))
    return path
