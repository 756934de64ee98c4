from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.job_out_status import JobOutStatus
from typing import cast
import datetime

if TYPE_CHECKING:
  from ..models.batch_counts import BatchCounts
  from ..models.job_out_params import JobOutParams





T = TypeVar("T", bound="JobOut")



@_attrs_define
class JobOut:
    """ A generation job: status, progress (grains done / requested), counts, error; for a targeted job
    (a box) also the grains sampled, the hits inside the box and the yield.

        Attributes:
            attempts (int | None): Targeted job: grains sampled by its finished batches (null: untargeted job).
            batches (BatchCounts):
            created_at (datetime.datetime):
            error (None | str):
            finished_at (datetime.datetime | None):
            grains_url (str): URL of the job's grains.
            hits (int | None): Targeted job: sampled grains that fell inside the box; n_done counts those stored, at most n
                per batch (null: untargeted job).
            id (str):
            kind (str):
            model_version (str):
            n_done (int):
            n_requested (int):
            params (JobOutParams): The request as stored: n, seed, steps, sampler, backend, model, and for a targeted job
                `box`, its bounds (d_min ... convexity_max, cfe expanded).
            progress (float): Grains done / grains requested, 0 to 1.
            started_at (datetime.datetime | None):
            status (JobOutStatus):
            url (str): This job's URL.
            yield_ (float | None): Targeted job: hits / attempts (null: untargeted job, or nothing sampled yet).
     """

    attempts: int | None
    batches: BatchCounts
    created_at: datetime.datetime
    error: None | str
    finished_at: datetime.datetime | None
    grains_url: str
    hits: int | None
    id: str
    kind: str
    model_version: str
    n_done: int
    n_requested: int
    params: JobOutParams
    progress: float
    started_at: datetime.datetime | None
    status: JobOutStatus
    url: str
    yield_: float | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.batch_counts import BatchCounts # noqa: PLC0415
        from ..models.job_out_params import JobOutParams # noqa: PLC0415
        attempts: int | None
        attempts = self.attempts

        batches = self.batches.to_dict()

        created_at = self.created_at.isoformat()

        error: None | str
        error = self.error

        finished_at: None | str
        if isinstance(self.finished_at, datetime.datetime):
            finished_at = self.finished_at.isoformat()
        else:
            finished_at = self.finished_at

        grains_url = self.grains_url

        hits: int | None
        hits = self.hits

        id = self.id

        kind = self.kind

        model_version = self.model_version

        n_done = self.n_done

        n_requested = self.n_requested

        params = self.params.to_dict()

        progress = self.progress

        started_at: None | str
        if isinstance(self.started_at, datetime.datetime):
            started_at = self.started_at.isoformat()
        else:
            started_at = self.started_at

        status = self.status.value

        url = self.url

        yield_: float | None
        yield_ = self.yield_


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "attempts": attempts,
            "batches": batches,
            "created_at": created_at,
            "error": error,
            "finished_at": finished_at,
            "grains_url": grains_url,
            "hits": hits,
            "id": id,
            "kind": kind,
            "model_version": model_version,
            "n_done": n_done,
            "n_requested": n_requested,
            "params": params,
            "progress": progress,
            "started_at": started_at,
            "status": status,
            "url": url,
            "yield": yield_,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.batch_counts import BatchCounts # noqa: PLC0415
        from ..models.job_out_params import JobOutParams # noqa: PLC0415
        d = dict(src_dict)
        def _parse_attempts(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        attempts = _parse_attempts(d.pop("attempts"))


        batches = BatchCounts.from_dict(d.pop("batches"))




        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))




        def _parse_error(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        error = _parse_error(d.pop("error"))


        def _parse_finished_at(data: object) -> datetime.datetime | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                finished_at_type_0 = datetime.datetime.fromisoformat(data)



                return finished_at_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.datetime | None, data)

        finished_at = _parse_finished_at(d.pop("finished_at"))


        grains_url = d.pop("grains_url")

        def _parse_hits(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        hits = _parse_hits(d.pop("hits"))


        id = d.pop("id")

        kind = d.pop("kind")

        model_version = d.pop("model_version")

        n_done = d.pop("n_done")

        n_requested = d.pop("n_requested")

        params = JobOutParams.from_dict(d.pop("params"))




        progress = d.pop("progress")

        def _parse_started_at(data: object) -> datetime.datetime | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                started_at_type_0 = datetime.datetime.fromisoformat(data)



                return started_at_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.datetime | None, data)

        started_at = _parse_started_at(d.pop("started_at"))


        status = JobOutStatus(d.pop("status"))




        url = d.pop("url")

        def _parse_yield_(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        yield_ = _parse_yield_(d.pop("yield"))


        job_out = cls(
            attempts=attempts,
            batches=batches,
            created_at=created_at,
            error=error,
            finished_at=finished_at,
            grains_url=grains_url,
            hits=hits,
            id=id,
            kind=kind,
            model_version=model_version,
            n_done=n_done,
            n_requested=n_requested,
            params=params,
            progress=progress,
            started_at=started_at,
            status=status,
            url=url,
            yield_=yield_,
        )


        job_out.additional_properties = d
        return job_out

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
