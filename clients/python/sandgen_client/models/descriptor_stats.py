from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="DescriptorStats")



@_attrs_define
class DescriptorStats:
    """ Median, mean and std of the Sand Atlas descriptors over the grains that have them measured.

        Attributes:
            convexity_mean (float):
            convexity_median (float):
            convexity_std (float):
            elongation_mean (float):
            elongation_median (float):
            elongation_std (float):
            flatness_mean (float):
            flatness_median (float):
            flatness_std (float):
            sphericity_mean (float):
            sphericity_median (float):
            sphericity_std (float):
            undefined (int): Descriptor values left out as undefined (degenerate meshes).
     """

    convexity_mean: float
    convexity_median: float
    convexity_std: float
    elongation_mean: float
    elongation_median: float
    elongation_std: float
    flatness_mean: float
    flatness_median: float
    flatness_std: float
    sphericity_mean: float
    sphericity_median: float
    sphericity_std: float
    undefined: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        convexity_mean = self.convexity_mean

        convexity_median = self.convexity_median

        convexity_std = self.convexity_std

        elongation_mean = self.elongation_mean

        elongation_median = self.elongation_median

        elongation_std = self.elongation_std

        flatness_mean = self.flatness_mean

        flatness_median = self.flatness_median

        flatness_std = self.flatness_std

        sphericity_mean = self.sphericity_mean

        sphericity_median = self.sphericity_median

        sphericity_std = self.sphericity_std

        undefined = self.undefined


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "convexity_mean": convexity_mean,
            "convexity_median": convexity_median,
            "convexity_std": convexity_std,
            "elongation_mean": elongation_mean,
            "elongation_median": elongation_median,
            "elongation_std": elongation_std,
            "flatness_mean": flatness_mean,
            "flatness_median": flatness_median,
            "flatness_std": flatness_std,
            "sphericity_mean": sphericity_mean,
            "sphericity_median": sphericity_median,
            "sphericity_std": sphericity_std,
            "undefined": undefined,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        convexity_mean = d.pop("convexity_mean")

        convexity_median = d.pop("convexity_median")

        convexity_std = d.pop("convexity_std")

        elongation_mean = d.pop("elongation_mean")

        elongation_median = d.pop("elongation_median")

        elongation_std = d.pop("elongation_std")

        flatness_mean = d.pop("flatness_mean")

        flatness_median = d.pop("flatness_median")

        flatness_std = d.pop("flatness_std")

        sphericity_mean = d.pop("sphericity_mean")

        sphericity_median = d.pop("sphericity_median")

        sphericity_std = d.pop("sphericity_std")

        undefined = d.pop("undefined")

        descriptor_stats = cls(
            convexity_mean=convexity_mean,
            convexity_median=convexity_median,
            convexity_std=convexity_std,
            elongation_mean=elongation_mean,
            elongation_median=elongation_median,
            elongation_std=elongation_std,
            flatness_mean=flatness_mean,
            flatness_median=flatness_median,
            flatness_std=flatness_std,
            sphericity_mean=sphericity_mean,
            sphericity_median=sphericity_median,
            sphericity_std=sphericity_std,
            undefined=undefined,
        )


        descriptor_stats.additional_properties = d
        return descriptor_stats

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
