from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="ShapeStats")



@_attrs_define
class ShapeStats:
    """ 
        Attributes:
            c_mean (float):
            c_median (float):
            c_std (float):
            e_mean (float):
            e_median (float):
            e_std (float):
            f_mean (float):
            f_median (float):
            f_std (float):
     """

    c_mean: float
    c_median: float
    c_std: float
    e_mean: float
    e_median: float
    e_std: float
    f_mean: float
    f_median: float
    f_std: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        c_mean = self.c_mean

        c_median = self.c_median

        c_std = self.c_std

        e_mean = self.e_mean

        e_median = self.e_median

        e_std = self.e_std

        f_mean = self.f_mean

        f_median = self.f_median

        f_std = self.f_std


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "C_mean": c_mean,
            "C_median": c_median,
            "C_std": c_std,
            "E_mean": e_mean,
            "E_median": e_median,
            "E_std": e_std,
            "F_mean": f_mean,
            "F_median": f_median,
            "F_std": f_std,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        c_mean = d.pop("C_mean")

        c_median = d.pop("C_median")

        c_std = d.pop("C_std")

        e_mean = d.pop("E_mean")

        e_median = d.pop("E_median")

        e_std = d.pop("E_std")

        f_mean = d.pop("F_mean")

        f_median = d.pop("F_median")

        f_std = d.pop("F_std")

        shape_stats = cls(
            c_mean=c_mean,
            c_median=c_median,
            c_std=c_std,
            e_mean=e_mean,
            e_median=e_median,
            e_std=e_std,
            f_mean=f_mean,
            f_median=f_median,
            f_std=f_std,
        )


        shape_stats.additional_properties = d
        return shape_stats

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
