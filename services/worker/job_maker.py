"""Generation jobs of a model: the job rows a request or an assembly's deficit makes, and whether the
model can aim a job at a box (a conditional model with training grains inside it).

Reading the model's card and its batch seeding belongs here, with the worker, not in the catalog.
"""

from __future__ import annotations

from pathlib import Path

from sqlalchemy.orm import Session

from sandgen.catalog import jobs
from sandgen.catalog.models import Job
from sandgen.catalog.queries import GrainFilter
from sandgen.model.card import read_card
from sandgen.model.condition import ConditionSpace, load_space, reference_in_box
from sandgen.runtime.seeding import batch_seed


class UnconditionalModel(ValueError):
    """A box asked of a model that cannot aim at one (its denoiser takes no condition)."""


def condition_space(model_dir: Path) -> ConditionSpace | None:
    """The model's condition space (sandgen.model.condition), None for an unconditional model."""
    return load_space(model_dir, read_card(model_dir))


def check_box(model_dir: Path, box: GrainFilter) -> None:
    """Refuse a box the model cannot aim at.

    Raises
    ------
    UnconditionalModel for an unconditional model; sandgen.model.condition.UnreachableBox (its
    `ranges` the descriptor ranges the model knows) when no training grain lies in the box.
    """
    space = condition_space(model_dir)
    if space is None:
        version = read_card(model_dir).get("version", Path(model_dir).name)
        raise UnconditionalModel(f"model {version} is unconditional: it cannot aim at a size and shape box "
                                 "(leave out the D, C/F/E and convexity bounds, or use a conditional model)")
    reference_in_box(space, box)


def create_model_generation_job(
    session: Session, n: int, params: dict, seed: int, model_dir: Path, batch_size: int
) -> Job:
    """A generation job of n grains from the model in `model_dir`, batch i seeded batch_seed(seed, i).

    `params["box"]` (GrainFilter.as_params of the bounds), when present, makes the job targeted: each
    batch keeps only grains inside the box. The job records the model's version from its card, and
    `params["model"]` names the model (its directory's name, the default model's when the request named
    none), so that its batches are sampled from that model even if the default changes before they run;
    flushed, not committed, not submitted.
    """
    card = read_card(model_dir)
    seeds = [batch_seed(seed, i) for i in range(len(jobs.batch_sizes(n, batch_size)))]
    params = params | {"model": Path(model_dir).name}
    return jobs.create_generation_job(session, n, params, str(card.get("version", Path(model_dir).name)), batch_size, seeds)
