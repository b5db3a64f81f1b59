# The fitness a worker measured for (part of) a batch.

string worker
uint64 batch_id
# Individual indices, as in the batch's tasks.
uint32[] indices
# fitness[i] belongs to indices[i].
float64[] fitness
# Empty on success; otherwise why the batch could not be evaluated (fitness is then empty).
string error
