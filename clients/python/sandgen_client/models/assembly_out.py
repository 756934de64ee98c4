from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.assembly_out_status import AssemblyOutStatus
from ..types import UNSET, Unset
from typing import cast
import datetime

if TYPE_CHECKING:
  from ..models.assembly_out_metrics_type_0 import AssemblyOutMetricsType0
  from ..models.assembly_out_params import AssemblyOutParams





T = TypeVar("T", bound="AssemblyOut")



@_attrs_define
class AssemblyOut:
    """ An assembly: status (queued, waiting_for_grains, running, done, failed, cancelled), progress 0..1, metrics.

        Attributes:
            created_at (datetime.datetime):
            id (str):
            params (AssemblyOutParams):
            progress (float):
            status (AssemblyOutStatus):
            updated_at (datetime.datetime):
            url (str):
            bundle_url (None | str | Unset):
            error (None | str | Unset):
            generation_job_id (None | str | Unset):
            metrics (AssemblyOutMetricsType0 | None | Unset):
     """

    created_at: datetime.datetime
    id: str
    params: AssemblyOutParams
    progress: float
    status: AssemblyOutStatus
    updated_at: datetime.datetime
    url: str
    bundle_url: None | str | Unset = UNSET
    error: None | str | Unset = UNSET
    generation_job_id: None | str | Unset = UNSET
    metrics: AssemblyOutMetricsType0 | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.assembly_out_metrics_type_0 import AssemblyOutMetricsType0 # noqa: PLC0415
        from ..models.assembly_out_params import AssemblyOutParams # noqa: PLC0415
        created_at = self.created_at.isoformat()

        id = self.id

        params = self.params.to_dict()

        progress = self.progress

        status = self.status.value

        updated_at = self.updated_at.isoformat()

        url = self.url

        bundle_url: None | str | Unset
        if isinstance(self.bundle_url, Unset):
            bundle_url = UNSET
        else:
            bundle_url = self.bundle_url

        error: None | str | Unset
        if isinstance(self.error, Unset):
            error = UNSET
        else:
            error = self.error

        generation_job_id: None | str | Unset
        if isinstance(self.generation_job_id, Unset):
            generation_job_id = UNSET
        else:
            generation_job_id = self.generation_job_id

        metrics: dict[str, Any] | None | Unset
        if isinstance(self.metrics, Unset):
            metrics = UNSET
        elif isinstance(self.metrics, AssemblyOutMetricsType0):
            metrics = self.metrics.to_dict()
        else:
            metrics = self.metrics


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "created_at": created_at,
            "id": id,
            "params": params,
            "progress": progress,
            "status": status,
            "updated_at": updated_at,
            "url": url,
        })
        if bundle_url is not UNSET:
            field_dict["bundle_url"] = bundle_url
        if error is not UNSET:
            field_dict["error"] = error
        if generation_job_id is not UNSET:
            field_dict["generation_job_id"] = generation_job_id
        if metrics is not UNSET:
            field_dict["metrics"] = metrics

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.assembly_out_metrics_type_0 import AssemblyOutMetricsType0 # noqa: PLC0415
        from ..models.assembly_out_params import AssemblyOutParams # noqa: PLC0415
        d = dict(src_dict)
        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))




        id = d.pop("id")

        params = AssemblyOutParams.from_dict(d.pop("params"))




        progress = d.pop("progress")

        status = AssemblyOutStatus(d.pop("status"))




        updated_at = datetime.datetime.fromisoformat(d.pop("updated_at"))




        url = d.pop("url")

        def _parse_bundle_url(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        bundle_url = _parse_bundle_url(d.pop("bundle_url", UNSET))


        def _parse_error(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        error = _parse_error(d.pop("error", UNSET))


        def _parse_generation_job_id(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        generation_job_id = _parse_generation_job_id(d.pop("generation_job_id", UNSET))


        def _parse_metrics(data: object) -> AssemblyOutMetricsType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                metrics_type_0 = AssemblyOutMetricsType0.from_dict(data)



                return metrics_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(AssemblyOutMetricsType0 | None | Unset, data)

        metrics = _parse_metrics(d.pop("metrics", UNSET))


        assembly_out = cls(
            created_at=created_at,
            id=id,
            params=params,
            progress=progress,
            status=status,
            updated_at=updated_at,
            url=url,
            bundle_url=bundle_url,
            error=error,
            generation_job_id=generation_job_id,
            metrics=metrics,
        )


        assembly_out.additional_properties = d
        return assembly_out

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
