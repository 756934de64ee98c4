"""Seeds of a job's batches: independent 32-bit seeds derived from the job's seed."""

from __future__ import annotations

import numpy as np


def batch_seed(job_seed: int, batch_index: int) -> int:
    """The seed of batch `batch_index` of a job seeded `job_seed`: a 32-bit integer, independent per batch."""
    if job_seed < 0 or batch_index < 0:
        raise ValueError("job_seed and batch_index must be >= 0")
    return int(np.random.SeedSequence([int(job_seed), int(batch_index)]).generate_state(1)[0])
