from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="SizeStats")



@_attrs_define
class SizeStats:
    """ Gradation of the set (mm; Cu, Cc dimensionless), keys as the paper's table.

        Attributes:
            cc (float):
            cu (float):
            d10 (float):
            d30 (float):
            d60 (float):
            max_ (float):
            mean (float):
            median (float):
            min_ (float):
            std (float):
     """

    cc: float
    cu: float
    d10: float
    d30: float
    d60: float
    max_: float
    mean: float
    median: float
    min_: float
    std: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        cc = self.cc

        cu = self.cu

        d10 = self.d10

        d30 = self.d30

        d60 = self.d60

        max_ = self.max_

        mean = self.mean

        median = self.median

        min_ = self.min_

        std = self.std


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "Cc": cc,
            "Cu": cu,
            "D10": d10,
            "D30": d30,
            "D60": d60,
            "max": max_,
            "mean": mean,
            "median": median,
            "min": min_,
            "std": std,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        cc = d.pop("Cc")

        cu = d.pop("Cu")

        d10 = d.pop("D10")

        d30 = d.pop("D30")

        d60 = d.pop("D60")

        max_ = d.pop("max")

        mean = d.pop("mean")

        median = d.pop("median")

        min_ = d.pop("min")

        std = d.pop("std")

        size_stats = cls(
            cc=cc,
            cu=cu,
            d10=d10,
            d30=d30,
            d60=d60,
            max_=max_,
            mean=mean,
            median=median,
            min_=min_,
            std=std,
        )


        size_stats.additional_properties = d
        return size_stats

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
