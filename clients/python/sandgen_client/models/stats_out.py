from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.stats_out_method import StatsOutMethod
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.descriptor_stats import DescriptorStats
  from ..models.shape_stats import ShapeStats
  from ..models.size_stats import SizeStats
  from ..models.stats_bounds import StatsBounds





T = TypeVar("T", bound="StatsOut")



@_attrs_define
class StatsOut:
    """ The paper's size and shape table and the Sand Atlas descriptor table for the filtered grains
    (size and shape null when count is 0; descriptors null when no matching grain has them measured).

    `method` is `exact` up to 10,000 matching grains; above, `sampled`: the figures are estimated from
    a uniform random sample (`sample_fraction` of the matching grains, `sample_size` of them) and
    `bounds` gives each size and shape figure's interval at `confidence`; min and max are exact; the
    descriptor table is then the sample's.

        Attributes:
            count (int):
            shape (None | ShapeStats):
            size (None | SizeStats):
            bounds (None | StatsBounds | Unset):
            confidence (float | None | Unset):
            descriptors (DescriptorStats | None | Unset):
            method (StatsOutMethod | Unset):  Default: StatsOutMethod.EXACT.
            sample_fraction (float | None | Unset):
            sample_size (int | None | Unset):
     """

    count: int
    shape: None | ShapeStats
    size: None | SizeStats
    bounds: None | StatsBounds | Unset = UNSET
    confidence: float | None | Unset = UNSET
    descriptors: DescriptorStats | None | Unset = UNSET
    method: StatsOutMethod | Unset = StatsOutMethod.EXACT
    sample_fraction: float | None | Unset = UNSET
    sample_size: int | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.descriptor_stats import DescriptorStats # noqa: PLC0415
        from ..models.shape_stats import ShapeStats # noqa: PLC0415
        from ..models.size_stats import SizeStats # noqa: PLC0415
        from ..models.stats_bounds import StatsBounds # noqa: PLC0415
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

        bounds: dict[str, Any] | None | Unset
        if isinstance(self.bounds, Unset):
            bounds = UNSET
        elif isinstance(self.bounds, StatsBounds):
            bounds = self.bounds.to_dict()
        else:
            bounds = self.bounds

        confidence: float | None | Unset
        if isinstance(self.confidence, Unset):
            confidence = UNSET
        else:
            confidence = self.confidence

        descriptors: dict[str, Any] | None | Unset
        if isinstance(self.descriptors, Unset):
            descriptors = UNSET
        elif isinstance(self.descriptors, DescriptorStats):
            descriptors = self.descriptors.to_dict()
        else:
            descriptors = self.descriptors

        method: str | Unset = UNSET
        if not isinstance(self.method, Unset):
            method = self.method.value


        sample_fraction: float | None | Unset
        if isinstance(self.sample_fraction, Unset):
            sample_fraction = UNSET
        else:
            sample_fraction = self.sample_fraction

        sample_size: int | None | Unset
        if isinstance(self.sample_size, Unset):
            sample_size = UNSET
        else:
            sample_size = self.sample_size


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "count": count,
            "shape": shape,
            "size": size,
        })
        if bounds is not UNSET:
            field_dict["bounds"] = bounds
        if confidence is not UNSET:
            field_dict["confidence"] = confidence
        if descriptors is not UNSET:
            field_dict["descriptors"] = descriptors
        if method is not UNSET:
            field_dict["method"] = method
        if sample_fraction is not UNSET:
            field_dict["sample_fraction"] = sample_fraction
        if sample_size is not UNSET:
            field_dict["sample_size"] = sample_size

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.descriptor_stats import DescriptorStats # noqa: PLC0415
        from ..models.shape_stats import ShapeStats # noqa: PLC0415
        from ..models.size_stats import SizeStats # noqa: PLC0415
        from ..models.stats_bounds import StatsBounds # noqa: PLC0415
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


        def _parse_bounds(data: object) -> None | StatsBounds | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                bounds_type_0 = StatsBounds.from_dict(data)



                return bounds_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | StatsBounds | Unset, data)

        bounds = _parse_bounds(d.pop("bounds", UNSET))


        def _parse_confidence(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        confidence = _parse_confidence(d.pop("confidence", UNSET))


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


        _method = d.pop("method", UNSET)
        method: StatsOutMethod | Unset
        if isinstance(_method,  Unset):
            method = UNSET
        else:
            method = StatsOutMethod(_method)




        def _parse_sample_fraction(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        sample_fraction = _parse_sample_fraction(d.pop("sample_fraction", UNSET))


        def _parse_sample_size(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        sample_size = _parse_sample_size(d.pop("sample_size", UNSET))


        stats_out = cls(
            count=count,
            shape=shape,
            size=size,
            bounds=bounds,
            confidence=confidence,
            descriptors=descriptors,
            method=method,
            sample_fraction=sample_fraction,
            sample_size=sample_size,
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
