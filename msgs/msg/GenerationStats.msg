# The fitness of one generation of an evolutionary run.

std_msgs/Header header

# generalist, dropper or collector.
string behaviour
# Number of robots sharing the evolved genome (S*).
uint32 team_size
# Index of the independent evolutionary run.
uint32 run
# Generation number, 1 for the initial population.
uint32 generation
float64 best
float64 mean
float64 median
float64 std
# Fitness of every individual, in population order.
float64[] fitness
# Genome of the fittest individual (ties: lowest index).
float64[] best_genome
# Experiment seed.
uint64 seed
