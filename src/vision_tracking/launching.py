"""roslaunch from Python, one way for every caller (the node tests, the rostests that launch
again, make bench, the soak, sweeps): a free port, an environment whose master is on it,
the command line, and a run that tries another port when the one it took was taken
meanwhile (roslaunch binds its master's port itself). No ROS import: subprocess only."""
import os
import socket
import subprocess

PACKAGE = 'vision_tracking'
#: what roslaunch prints when its master's port is taken
PORT_TAKEN = 'Address already in use'


def free_port():
    """A port that was free a moment ago: whoever binds it must retry if it is taken."""
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


def master_env(port, env=None, **extra):
    """``env`` (default os.environ) with ROS_MASTER_URI on ``port`` and the ``extra``
    variables (e.g. ROS_HOME)."""
    out = dict(os.environ if env is None else env, **extra)
    out['ROS_MASTER_URI'] = 'http://127.0.0.1:%d' % port
    return out


def command(launch, port, args=(), package=PACKAGE):
    """roslaunch's command line: ``launch`` a file of ``package`` ('demo.launch') or a path
    (absolute: no package), its master on ``port``, ``args`` ['name:=value', ...]."""
    where = [str(launch)] if os.path.isabs(str(launch)) else [package, launch]
    return ['roslaunch', '-p', str(port)] + where + [str(a) for a in args]


def port_taken(output):
    """True when roslaunch's ``output`` (text) says its master's port was taken."""
    return PORT_TAKEN in output


def run(launch, args=(), env=None, timeout=None, tries=3, package=PACKAGE, **extra_env):
    """Run a roslaunch to its end on a free port (another one, up to ``tries``, when the
    port was taken): subprocess.CompletedProcess with ``stdout`` (text, stderr merged) and
    ``port``. subprocess.TimeoutExpired after ``timeout`` s (wall)."""
    for _ in range(tries):
        port = free_port()
        proc = subprocess.run(command(launch, port, args, package),
                              env=master_env(port, env, **extra_env), stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True, timeout=timeout)
        proc.port = port
        if not port_taken(proc.stdout):
            break
    return proc


def popen(launch, args=(), env=None, package=PACKAGE, port=None, **kwargs):
    """Start a roslaunch in the background on ``port`` (default a free one): its Popen,
    with ``port`` and ``env`` (the environment its master is in, for the caller's own
    clients). ``kwargs`` go to Popen (stdout, start_new_session, ...)."""
    port = free_port() if port is None else port
    env = master_env(port, env)
    proc = subprocess.Popen(command(launch, port, args, package), env=env, **kwargs)
    proc.port, proc.env = port, env
    return proc
