from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.descriptor_stats import DescriptorStats
  from ..models.shape_stats import ShapeStats
  from ..models.size_stats import SizeStats





T = TypeVar("T", bound="StatsOut")



@_attrs_define
class StatsOut:
    """ The paper's size and shape table and the Sand Atlas descriptor table for the filtered grains
    (size and shape null when count is 0; descriptors null when no matching grain has them measured).

        Attributes:
            count (int):
            shape (None | ShapeStats):
            size (None | SizeStats):
            descriptors (DescriptorStats | None | Unset):
     """

    count: int
    shape: None | ShapeStats
    size: None | SizeStats
    descriptors: DescriptorStats | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.descriptor_stats import DescriptorStats # noqa: PLC0415
        from ..models.shape_stats import ShapeStats # noqa: PLC0415
        from ..models.size_stats import SizeStats # noqa: PLC0415
        count = self.count

        shape: dict[str, Any] | None
        if isinstance(self.shape, ShapeStats):
            shape = self.shape.to_dict()
        else:
            shape = self.shape

        size: dict[str, Any] | None
        if isinstance(self.size, SizeStats):
            size = self.size.to_dict()
        else:
            size = self.size

        descriptors: dict[str, Any] | None | Unset
        if isinstance(self.descriptors, Unset):
            descriptors = UNSET
        elif isinstance(self.descriptors, DescriptorStats):
            descriptors = self.descriptors.to_dict()
        else:
            descriptors = self.descriptors


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "count": count,
            "shape": shape,
            "size": size,
        })
        if descriptors is not UNSET:
            field_dict["descriptors"] = descriptors

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.descriptor_stats import DescriptorStats # noqa: PLC0415
        from ..models.shape_stats import ShapeStats # noqa: PLC0415
        from ..models.size_stats import SizeStats # noqa: PLC0415
        d = dict(src_dict)
        count = d.pop("count")

        def _parse_shape(data: object) -> None | ShapeStats:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                shape_type_0 = ShapeStats.from_dict(data)



                return shape_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ShapeStats, data)

        shape = _parse_shape(d.pop("shape"))


        def _parse_size(data: object) -> None | SizeStats:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                size_type_0 = SizeStats.from_dict(data)



                return size_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SizeStats, data)

        size = _parse_size(d.pop("size"))


        def _parse_descriptors(data: object) -> DescriptorStats | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                descriptors_type_0 = DescriptorStats.from_dict(data)



                return descriptors_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DescriptorStats | None | Unset, data)

        descriptors = _parse_descriptors(d.pop("descriptors", UNSET))


        stats_out = cls(
            count=count,
            shape=shape,
            size=size,
            descriptors=descriptors,
        )


        stats_out.additional_properties = d
        return stats_out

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
