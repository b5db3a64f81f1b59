# A batch of episodes handed to one simulation worker.

# Name of the worker the batch is for.
string worker
uint64 batch_id
# generalist, dropper or collector.
string behaviour
uint32 team_size
# Physics sub-steps per control tick.
uint32 substeps
# Control ticks of each episode (600 for 60 s).
uint32 ticks
# Control ticks per simulated second (10).
uint32 ticks_per_second
# Genomes, concatenated, 506 values each; tasks[i] uses genome i.
float64[] genomes
foraging_msgs/EpisodeTask[] tasks
