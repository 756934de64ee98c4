from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="SizeRange")



@_attrs_define
class SizeRange:
    """ 
        Attributes:
            d_max (float | None | Unset): Largest D, mm (inclusive).
            d_min (float | None | Unset): Smallest D, mm (inclusive).
     """

    d_max: float | None | Unset = UNSET
    d_min: float | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        d_max: float | None | Unset
        if isinstance(self.d_max, Unset):
            d_max = UNSET
        else:
            d_max = self.d_max

        d_min: float | None | Unset
        if isinstance(self.d_min, Unset):
            d_min = UNSET
        else:
            d_min = self.d_min


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if d_max is not UNSET:
            field_dict["d_max"] = d_max
        if d_min is not UNSET:
            field_dict["d_min"] = d_min

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_d_max(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        d_max = _parse_d_max(d.pop("d_max", UNSET))


        def _parse_d_min(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        d_min = _parse_d_min(d.pop("d_min", UNSET))


        size_range = cls(
            d_max=d_max,
            d_min=d_min,
        )

        return size_range

