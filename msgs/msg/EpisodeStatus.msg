# Progress of one episode, published by the simulator.

uint8 STATE_RUNNING=0
uint8 STATE_FINISHED=1
uint8 STATE_ABORTED=2

std_msgs/Header header

# Control ticks done so far.
uint32 tick
# Control ticks of the whole episode.
uint32 ticks_total
# Objects delivered to the behaviour's goal area so far.
uint32 deliveries
# Seed of the episode.
uint64 seed
# One of the STATE_* constants.
uint8 state
# Why the episode was aborted; empty otherwise.
string message
