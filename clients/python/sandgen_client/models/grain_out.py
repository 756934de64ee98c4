from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast
import datetime






T = TypeVar("T", bound="GrainOut")



@_attrs_define
class GrainOut:
    """ One catalogued grain: size D (mm, minimum bounding sphere diameter), shape C/F/E, provenance.

        Attributes:
            c (float): Compactness f3/f1.
            d_mm (float): Grain size D, mm (the key carries the unit; `D` would collide in generated clients).
            e (float): Elongation (f2-f3)/f1.
            f (float): Flatness (f1-f2)/f1.
            area (float): mm^2
            batch_index (int):
            created_at (datetime.datetime):
            id (str):
            job_id (None | str):
            mesh_url (str):
            model_version (str):
            n_vertices (int):
            sample_index (int):
            seed (int):
            volume (float): mm^3
            watertight (bool):
     """

    c: float
    d_mm: float
    e: float
    f: float
    area: float
    batch_index: int
    created_at: datetime.datetime
    id: str
    job_id: None | str
    mesh_url: str
    model_version: str
    n_vertices: int
    sample_index: int
    seed: int
    volume: float
    watertight: bool
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        c = self.c

        d_mm = self.d_mm

        e = self.e

        f = self.f

        area = self.area

        batch_index = self.batch_index

        created_at = self.created_at.isoformat()

        id = self.id

        job_id: None | str
        job_id = self.job_id

        mesh_url = self.mesh_url

        model_version = self.model_version

        n_vertices = self.n_vertices

        sample_index = self.sample_index

        seed = self.seed

        volume = self.volume

        watertight = self.watertight


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "C": c,
            "D_mm": d_mm,
            "E": e,
            "F": f,
            "area": area,
            "batch_index": batch_index,
            "created_at": created_at,
            "id": id,
            "job_id": job_id,
            "mesh_url": mesh_url,
            "model_version": model_version,
            "n_vertices": n_vertices,
            "sample_index": sample_index,
            "seed": seed,
            "volume": volume,
            "watertight": watertight,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        c = d.pop("C")

        d_mm = d.pop("D_mm")

        e = d.pop("E")

        f = d.pop("F")

        area = d.pop("area")

        batch_index = d.pop("batch_index")

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))




        id = d.pop("id")

        def _parse_job_id(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        job_id = _parse_job_id(d.pop("job_id"))


        mesh_url = d.pop("mesh_url")

        model_version = d.pop("model_version")

        n_vertices = d.pop("n_vertices")

        sample_index = d.pop("sample_index")

        seed = d.pop("seed")

        volume = d.pop("volume")

        watertight = d.pop("watertight")

        grain_out = cls(
            c=c,
            d_mm=d_mm,
            e=e,
            f=f,
            area=area,
            batch_index=batch_index,
            created_at=created_at,
            id=id,
            job_id=job_id,
            mesh_url=mesh_url,
            model_version=model_version,
            n_vertices=n_vertices,
            sample_index=sample_index,
            seed=seed,
            volume=volume,
            watertight=watertight,
        )


        grain_out.additional_properties = d
        return grain_out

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
