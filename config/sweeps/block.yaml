description: Length of the bootstrap's blocks of time (the pooled primary endpoints use a t interval over units and do not read it; a domain of one unit does).
parameters:
  bootstrap.block_s: [0.5, 1.0, 2.0]
