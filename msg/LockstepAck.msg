# A lockstep participant's acknowledgement, on /world/lockstep (docs/world.md, "Lockstep").
# "My work for `stamp` is done": the message of `stream` stamped `stamp` is taken in, or,
# with an empty `stream`, the tick at `stamp` ran. Each one repeats the declaration.
string participant    # unique name: the node's or nodelet's name
time stamp            # sim time of the message or tick it finished
string stream         # topic of the message it took in; empty for a tick
time next_due         # when it runs next (timer, sleep); zero: nothing pending
string[] consumes     # every topic it takes part on: the world waits until it took them in
string[] produced     # topics it published on for this work, stamped `stamp`
bool leaving          # it stops taking part
string[] counted      # of consumes, those without stamps (a Twist): each ack of one counts one message
