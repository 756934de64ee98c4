"""Generation jobs of a model: the job rows a request or an assembly's deficit makes.

Reading the model's card and its batch seeding belongs here, with the worker, not in the catalog.
"""

from __future__ import annotations

from pathlib import Path

from sqlalchemy.orm import Session

from sandgen.catalog import jobs
from sandgen.catalog.models import Job
from sandgen.model.card import read_card
from sandgen.runtime.seeding import batch_seed


def create_model_generation_job(
    session: Session, n: int, params: dict, seed: int, model_dir: Path, batch_size: int
) -> Job:
    """A generation job of n grains from the model in `model_dir`, batch i seeded batch_seed(seed, i).

    The job records the model's version from its card; flushed, not committed, not submitted.
    """
    card = read_card(model_dir)
    seeds = [batch_seed(seed, i) for i in range(len(jobs.batch_sizes(n, batch_size)))]
    return jobs.create_generation_job(session, n, params, str(card.get("version", Path(model_dir).name)), batch_size, seeds)
