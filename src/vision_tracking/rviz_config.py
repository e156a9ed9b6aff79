"""rviz configs for any tracker namespace: ``rviz/tracking.rviz`` names the tracker's
topics relative (rviz run in the tracker's namespace resolves them there); for several
trackers in one rviz, :func:`for_namespaces` makes one config with each tracker's
displays under its namespace, its estimated trajectory in a colour of its own.

  rosrun vision_tracking rviz_namespaces tracker1 tracker2    # rviz showing both

ROS-free (YAML in, YAML out).
"""
import copy

#: each namespace's estimated trajectory (the scan matcher's ``trajectory``), RGB, in turn
COLOURS = ['0; 60; 255', '255; 0; 200', '0; 170; 90', '150; 90; 0']
#: the displays' topic keys
TOPIC_KEYS = ('Topic', 'Marker Topic', 'Image Topic')
#: the displays shared by every tracker (one copy, not per namespace)
SHARED = ('rviz/Grid', 'rviz/TF')


def for_namespaces(config, namespaces):
    """``config`` (the parsed tracking.rviz) with its tracker displays once per namespace
    (relative topics prefixed /<ns>/, names suffixed [<ns>]); absolute topics (the
    target's) and the shared displays once."""
    out = copy.deepcopy(config)
    displays = config['Visualization Manager']['Displays']
    new, seen_abs = [], set()
    for d in displays:
        if d.get('Class') in SHARED:
            new.append(copy.deepcopy(d))
    for i, ns in enumerate(namespaces):
        for d in displays:
            if d.get('Class') in SHARED:
                continue
            keys = [k for k in TOPIC_KEYS if k in d]
            if keys and all(str(d[k]).startswith('/') for k in keys):
                if d['Name'] not in seen_abs:          # the target's: once
                    seen_abs.add(d['Name'])
                    new.append(copy.deepcopy(d))
                continue
            c = copy.deepcopy(d)
            for k in keys:
                if not str(c[k]).startswith('/'):
                    c[k] = '/%s/%s' % (ns.strip('/'), c[k])
            c['Name'] = '%s [%s]' % (c['Name'], ns)
            if c.get('Class') == 'rviz/Path' and str(d.get(keys[0] if keys else '')) == \
                    'trajectory':
                c['Color'] = COLOURS[i % len(COLOURS)]
            new.append(c)
    out['Visualization Manager']['Displays'] = new
    for tool in out['Visualization Manager'].get('Tools', []):
        if tool.get('Class') == 'rviz/SetInitialPose' and namespaces:
            tool['Topic'] = '/%s/initialpose' % namespaces[0].strip('/')
    return out
