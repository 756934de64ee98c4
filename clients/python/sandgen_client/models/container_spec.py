from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset






T = TypeVar("T", bound="ContainerSpec")



@_attrs_define
class ContainerSpec:
    """ Closed-bottom cylinder, mm (the paper's defaults).

        Attributes:
            diameter_mm (float | Unset):  Default: 1.4.
            height_mm (float | Unset):  Default: 2.5.
     """

    diameter_mm: float | Unset = 1.4
    height_mm: float | Unset = 2.5





    def to_dict(self) -> dict[str, Any]:
        diameter_mm = self.diameter_mm

        height_mm = self.height_mm


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if diameter_mm is not UNSET:
            field_dict["diameter_mm"] = diameter_mm
        if height_mm is not UNSET:
            field_dict["height_mm"] = height_mm

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        diameter_mm = d.pop("diameter_mm", UNSET)

        height_mm = d.pop("height_mm", UNSET)

        container_spec = cls(
            diameter_mm=diameter_mm,
            height_mm=height_mm,
        )

        return container_spec

