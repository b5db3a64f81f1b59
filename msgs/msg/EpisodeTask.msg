# One episode of an evaluation batch.

# Index of the individual in the population.
uint32 index
# Seed of the episode (fixed by its identity).
uint64 seed
