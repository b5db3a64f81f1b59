# The fitness a worker measured for a batch.

# error_kind: why there is no fitness.
uint8 ERROR_NONE=0
# The batch was refused before any episode ran (malformed, or beyond the worker's limits).
uint8 ERROR_BAD_REQUEST=1
# An individual's genome is not a network's.
uint8 ERROR_BAD_GENOME=2
# An episode could not be simulated.
uint8 ERROR_EPISODE_FAILED=3

string worker
uint64 batch_id
# Individual indices: every one of the batch's tasks, once.
uint32[] indices
# fitness[i] belongs to indices[i].
float64[] fitness
# Empty on success; otherwise why the batch could not be evaluated (fitness is then empty).
string error
# One of the ERROR_* constants; ERROR_NONE exactly when error is empty.
uint8 error_kind
