from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.headline import Headline





T = TypeVar("T", bound="ModelSummary")



@_attrs_define
class ModelSummary:
    """ 
        Attributes:
            conditional (bool): Aims at a requested box (D, C/F/E, convexity).
            default (bool): The model a request without `model` gets.
            default_sampler (str):
            grains (int | None): Training grains.
            has_report (bool):
            headline (Headline | None): The report card's figures; null without a report card.
            name (str): The model's name: what `model` says in a request.
            sand (None | str): The sand it was fitted on (the card's, else its source folder's name).
            source (None | str): The grains it was fitted from, as recorded.
            version (None | str): The card's version: what its grains' model_version say.
     """

    conditional: bool
    default: bool
    default_sampler: str
    grains: int | None
    has_report: bool
    headline: Headline | None
    name: str
    sand: None | str
    source: None | str
    version: None | str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.headline import Headline # noqa: PLC0415
        conditional = self.conditional

        default = self.default

        default_sampler = self.default_sampler

        grains: int | None
        grains = self.grains

        has_report = self.has_report

        headline: dict[str, Any] | None
        if isinstance(self.headline, Headline):
            headline = self.headline.to_dict()
        else:
            headline = self.headline

        name = self.name

        sand: None | str
        sand = self.sand

        source: None | str
        source = self.source

        version: None | str
        version = self.version


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "conditional": conditional,
            "default": default,
            "default_sampler": default_sampler,
            "grains": grains,
            "has_report": has_report,
            "headline": headline,
            "name": name,
            "sand": sand,
            "source": source,
            "version": version,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.headline import Headline # noqa: PLC0415
        d = dict(src_dict)
        conditional = d.pop("conditional")

        default = d.pop("default")

        default_sampler = d.pop("default_sampler")

        def _parse_grains(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        grains = _parse_grains(d.pop("grains"))


        has_report = d.pop("has_report")

        def _parse_headline(data: object) -> Headline | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                headline_type_0 = Headline.from_dict(data)



                return headline_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Headline | None, data)

        headline = _parse_headline(d.pop("headline"))


        name = d.pop("name")

        def _parse_sand(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        sand = _parse_sand(d.pop("sand"))


        def _parse_source(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        source = _parse_source(d.pop("source"))


        def _parse_version(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        version = _parse_version(d.pop("version"))


        model_summary = cls(
            conditional=conditional,
            default=default,
            default_sampler=default_sampler,
            grains=grains,
            has_report=has_report,
            headline=headline,
            name=name,
            sand=sand,
            source=source,
            version=version,
        )


        model_summary.additional_properties = d
        return model_summary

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
