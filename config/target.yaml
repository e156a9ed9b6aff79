# target_driver: the target's path (the paper's rectangle at constant speed); the schema's
# defaults hold (doc/nodes.md): only what differs goes here.
