from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.headline import Headline
  from ..models.model_detail_card import ModelDetailCard
  from ..models.model_detail_plots import ModelDetailPlots
  from ..models.model_detail_report_type_0 import ModelDetailReportType0





T = TypeVar("T", bound="ModelDetail")



@_attrs_define
class ModelDetail:
    """ 
        Attributes:
            card (ModelDetailCard): The model card (model.json).
            conditional (bool): Aims at a requested box (D, C/F/E, convexity).
            default (bool): The model a request without `model` gets.
            default_sampler (str):
            grains (int | None): Training grains.
            has_report (bool):
            headline (Headline | None): The report card's figures; null without a report card.
            name (str): The model's name: what `model` says in a request.
            plots (ModelDetailPlots): Plot name -> URL of its PNG.
            report (ModelDetailReportType0 | None): The whole report card (report.json); null without one.
            report_md (None | str): The report card as Markdown (report.md); its images are plots/FILE.
            sand (None | str): The sand it was fitted on (the card's, else its source folder's name).
            source (None | str): The grains it was fitted from, as recorded.
            version (None | str): The card's version: what its grains' model_version say.
     """

    card: ModelDetailCard
    conditional: bool
    default: bool
    default_sampler: str
    grains: int | None
    has_report: bool
    headline: Headline | None
    name: str
    plots: ModelDetailPlots
    report: ModelDetailReportType0 | None
    report_md: None | str
    sand: None | str
    source: None | str
    version: None | str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.headline import Headline # noqa: PLC0415
        from ..models.model_detail_card import ModelDetailCard # noqa: PLC0415
        from ..models.model_detail_plots import ModelDetailPlots # noqa: PLC0415
        from ..models.model_detail_report_type_0 import ModelDetailReportType0 # noqa: PLC0415
        card = self.card.to_dict()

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

        plots = self.plots.to_dict()

        report: dict[str, Any] | None
        if isinstance(self.report, ModelDetailReportType0):
            report = self.report.to_dict()
        else:
            report = self.report

        report_md: None | str
        report_md = self.report_md

        sand: None | str
        sand = self.sand

        source: None | str
        source = self.source

        version: None | str
        version = self.version


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "card": card,
            "conditional": conditional,
            "default": default,
            "default_sampler": default_sampler,
            "grains": grains,
            "has_report": has_report,
            "headline": headline,
            "name": name,
            "plots": plots,
            "report": report,
            "report_md": report_md,
            "sand": sand,
            "source": source,
            "version": version,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.headline import Headline # noqa: PLC0415
        from ..models.model_detail_card import ModelDetailCard # noqa: PLC0415
        from ..models.model_detail_plots import ModelDetailPlots # noqa: PLC0415
        from ..models.model_detail_report_type_0 import ModelDetailReportType0 # noqa: PLC0415
        d = dict(src_dict)
        card = ModelDetailCard.from_dict(d.pop("card"))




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

        plots = ModelDetailPlots.from_dict(d.pop("plots"))




        def _parse_report(data: object) -> ModelDetailReportType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                report_type_0 = ModelDetailReportType0.from_dict(data)



                return report_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ModelDetailReportType0 | None, data)

        report = _parse_report(d.pop("report"))


        def _parse_report_md(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        report_md = _parse_report_md(d.pop("report_md"))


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


        model_detail = cls(
            card=card,
            conditional=conditional,
            default=default,
            default_sampler=default_sampler,
            grains=grains,
            has_report=has_report,
            headline=headline,
            name=name,
            plots=plots,
            report=report,
            report_md=report_md,
            sand=sand,
            source=source,
            version=version,
        )


        model_detail.additional_properties = d
        return model_detail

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
