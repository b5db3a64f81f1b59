# A simulation worker's announcement of itself.

uint8 STATE_IDLE=0
uint8 STATE_BUSY=1
uint8 STATE_LEAVING=2

string worker
# One of the STATE_* constants.
uint8 state
# Batch being evaluated (meaningful when busy).
uint64 batch_id
# Episodes the worker runs in parallel.
uint32 threads
