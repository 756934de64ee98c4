from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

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
            convexity (float | None): Convexity V / V(convex hull) (depends on mesh resolution).
            created_at (datetime.datetime):
            elongation (float | None): Sand Atlas elongation: middle / major axis of the inertia ellipsoid.
            flatness (float | None): Sand Atlas flatness: minor / middle axis of the inertia ellipsoid (null: not measured).
            id (str):
            job_id (None | str):
            mesh_url (str):
            model_version (str):
            n_vertices (int):
            sample_index (int):
            seed (int):
            sphericity (float | None): True sphericity pi^(1/3) (6 V)^(2/3) / A (depends on mesh resolution).
            volume (float): mm^3
            watertight (bool):
            model_name (None | str | Unset): The model that made it, by name (e.g. `f50-cpu`; null for grains stored before
                names were kept).
     """

    c: float
    d_mm: float
    e: float
    f: float
    area: float
    batch_index: int
    convexity: float | None
    created_at: datetime.datetime
    elongation: float | None
    flatness: float | None
    id: str
    job_id: None | str
    mesh_url: str
    model_version: str
    n_vertices: int
    sample_index: int
    seed: int
    sphericity: float | None
    volume: float
    watertight: bool
    model_name: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        c = self.c

        d_mm = self.d_mm

        e = self.e

        f = self.f

        area = self.area

        batch_index = self.batch_index

        convexity: float | None
        convexity = self.convexity

        created_at = self.created_at.isoformat()

        elongation: float | None
        elongation = self.elongation

        flatness: float | None
        flatness = self.flatness

        id = self.id

        job_id: None | str
        job_id = self.job_id

        mesh_url = self.mesh_url

        model_version = self.model_version

        n_vertices = self.n_vertices

        sample_index = self.sample_index

        seed = self.seed

        sphericity: float | None
        sphericity = self.sphericity

        volume = self.volume

        watertight = self.watertight

        model_name: None | str | Unset
        if isinstance(self.model_name, Unset):
            model_name = UNSET
        else:
            model_name = self.model_name


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "C": c,
            "D_mm": d_mm,
            "E": e,
            "F": f,
            "area": area,
            "batch_index": batch_index,
            "convexity": convexity,
            "created_at": created_at,
            "elongation": elongation,
            "flatness": flatness,
            "id": id,
            "job_id": job_id,
            "mesh_url": mesh_url,
            "model_version": model_version,
            "n_vertices": n_vertices,
            "sample_index": sample_index,
            "seed": seed,
            "sphericity": sphericity,
            "volume": volume,
            "watertight": watertight,
        })
        if model_name is not UNSET:
            field_dict["model_name"] = model_name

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

        def _parse_convexity(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        convexity = _parse_convexity(d.pop("convexity"))


        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))




        def _parse_elongation(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        elongation = _parse_elongation(d.pop("elongation"))


        def _parse_flatness(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        flatness = _parse_flatness(d.pop("flatness"))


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

        def _parse_sphericity(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        sphericity = _parse_sphericity(d.pop("sphericity"))


        volume = d.pop("volume")

        watertight = d.pop("watertight")

        def _parse_model_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        model_name = _parse_model_name(d.pop("model_name", UNSET))


        grain_out = cls(
            c=c,
            d_mm=d_mm,
            e=e,
            f=f,
            area=area,
            batch_index=batch_index,
            convexity=convexity,
            created_at=created_at,
            elongation=elongation,
            flatness=flatness,
            id=id,
            job_id=job_id,
            mesh_url=mesh_url,
            model_version=model_version,
            n_vertices=n_vertices,
            sample_index=sample_index,
            seed=seed,
            sphericity=sphericity,
            volume=volume,
            watertight=watertight,
            model_name=model_name,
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
