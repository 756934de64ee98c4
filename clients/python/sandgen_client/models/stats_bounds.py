from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.stats_bounds_shape import StatsBoundsShape
  from ..models.stats_bounds_size import StatsBoundsSize





T = TypeVar("T", bound="StatsBounds")



@_attrs_define
class StatsBounds:
    """ Interval [lo, hi] of each figure that holds its exact value at the stated confidence.

        Attributes:
            count (list[int]):
            shape (StatsBoundsShape):
            size (StatsBoundsSize):
     """

    count: list[int]
    shape: StatsBoundsShape
    size: StatsBoundsSize
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.stats_bounds_shape import StatsBoundsShape # noqa: PLC0415
        from ..models.stats_bounds_size import StatsBoundsSize # noqa: PLC0415
        count = self.count



        shape = self.shape.to_dict()

        size = self.size.to_dict()


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "count": count,
            "shape": shape,
            "size": size,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.stats_bounds_shape import StatsBoundsShape # noqa: PLC0415
        from ..models.stats_bounds_size import StatsBoundsSize # noqa: PLC0415
        d = dict(src_dict)
        count = cast(list[int], d.pop("count"))


        shape = StatsBoundsShape.from_dict(d.pop("shape"))




        size = StatsBoundsSize.from_dict(d.pop("size"))




        stats_bounds = cls(
            count=count,
            shape=shape,
            size=size,
        )


        stats_bounds.additional_properties = d
        return stats_bounds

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
