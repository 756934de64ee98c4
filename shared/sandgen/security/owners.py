"""Who owns a job or an assembly (the key that queued it), and who may see or cancel it."""

from __future__ import annotations

from sqlalchemy.orm import Session

from sandgen.catalog.models import ApiKey, Assembly, AssemblyOwner, Job, JobOwner, is_row_id


def job_owner_id(session: Session, job_id: str) -> str | None:
    """Id of the key that queued a job (an assembly's deficit job: the assembly's key), None when none did."""
    row = session.get(JobOwner, job_id)
    return row.api_key_id if row is not None else None


def assembly_owner_id(session: Session, assembly_id: str) -> str | None:
    row = session.get(AssemblyOwner, assembly_id)
    return row.api_key_id if row is not None else None


def record_assembly_owner(session: Session, assembly_id: str, key: ApiKey | None) -> None:
    """Record the key that queued an assembly (nothing without a key); flushed in the caller's transaction."""
    if key is not None:
        session.add(AssemblyOwner(assembly_id=assembly_id, api_key_id=key.id))
        session.flush()


def visible(session: Session, model: type[Job] | type[Assembly], row_id: str, key: ApiKey | None,
            keys_required: bool) -> Job | Assembly | None:
    """The job or assembly `row_id` when `key` may see it (may_act_on), else None, as for a missing id
    (an id that is no row id is looked up nowhere)."""
    row = session.get(model, row_id) if is_row_id(row_id) else None
    owner = (job_owner_id if model is Job else assembly_owner_id)(session, row_id) if row is not None else None
    return row if row is not None and may_act_on(key, owner, keys_required) else None


def may_act_on(key: ApiKey | None, owner_id: str | None, keys_required: bool) -> bool:
    """True when `key` may see or cancel an object owned by `owner_id`: its owner, an `admin` key, or
    anyone when keys are not required (the embedded default on loopback). Objects made without a key
    are an admin's alone where keys are required."""
    if not keys_required:
        return True
    if key is None:
        return False
    return "admin" in key.scopes or (owner_id is not None and owner_id == key.id)
