# A tick on a node's pose done (its ~tick, latched), for a simulator that waits for each
# tick once its pose is out (sim_bridge ~tick_topics, doc/testbed.md "Lockstep").
Header header        # the tick's time (sim), or the node's start before its first tick
time next            # when the node's next tick is due (sim)
uint32 commands      # cmd_vel messages the node has published so far
string input         # what makes the ticks: the topic (or, for a pose from tf, 'tf <map>
                     # -> <base>') whose message stamped at or after `next` makes the next
                     # tick (sim_bridge ~tick_topics maps a tf pose to a topic it sees)
