from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.c2_st_figure import C2StFigure
  from ..models.ks_figure import KsFigure
  from ..models.seed_result import SeedResult





T = TypeVar("T", bound="Headline")



@_attrs_define
class Headline:
    """ The report card's headline figures (report.json, written by `sandgen fit`).

        Attributes:
            per_seed (list[SeedResult]):
            seeds (int):
            seeds_passed (int):
            c2st (C2StFigure | None | Unset):
            decoder_passed (bool | None | Unset):
            n_generated (int | None | Unset): Grains generated per seed.
            n_reference (int | None | Unset): Training grains they were compared with.
            passed (bool | None | Unset): The acceptance on every seed.
            sampler (None | str | Unset):
            steps (int | None | Unset):
            worst_ks (KsFigure | None | Unset): The largest KS distance over descriptors and seeds.
     """

    per_seed: list[SeedResult]
    seeds: int
    seeds_passed: int
    c2st: C2StFigure | None | Unset = UNSET
    decoder_passed: bool | None | Unset = UNSET
    n_generated: int | None | Unset = UNSET
    n_reference: int | None | Unset = UNSET
    passed: bool | None | Unset = UNSET
    sampler: None | str | Unset = UNSET
    steps: int | None | Unset = UNSET
    worst_ks: KsFigure | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.c2_st_figure import C2StFigure # noqa: PLC0415
        from ..models.ks_figure import KsFigure # noqa: PLC0415
        from ..models.seed_result import SeedResult # noqa: PLC0415
        per_seed = []
        for per_seed_item_data in self.per_seed:
            per_seed_item = per_seed_item_data.to_dict()
            per_seed.append(per_seed_item)



        seeds = self.seeds

        seeds_passed = self.seeds_passed

        c2st: dict[str, Any] | None | Unset
        if isinstance(self.c2st, Unset):
            c2st = UNSET
        elif isinstance(self.c2st, C2StFigure):
            c2st = self.c2st.to_dict()
        else:
            c2st = self.c2st

        decoder_passed: bool | None | Unset
        if isinstance(self.decoder_passed, Unset):
            decoder_passed = UNSET
        else:
            decoder_passed = self.decoder_passed

        n_generated: int | None | Unset
        if isinstance(self.n_generated, Unset):
            n_generated = UNSET
        else:
            n_generated = self.n_generated

        n_reference: int | None | Unset
        if isinstance(self.n_reference, Unset):
            n_reference = UNSET
        else:
            n_reference = self.n_reference

        passed: bool | None | Unset
        if isinstance(self.passed, Unset):
            passed = UNSET
        else:
            passed = self.passed

        sampler: None | str | Unset
        if isinstance(self.sampler, Unset):
            sampler = UNSET
        else:
            sampler = self.sampler

        steps: int | None | Unset
        if isinstance(self.steps, Unset):
            steps = UNSET
        else:
            steps = self.steps

        worst_ks: dict[str, Any] | None | Unset
        if isinstance(self.worst_ks, Unset):
            worst_ks = UNSET
        elif isinstance(self.worst_ks, KsFigure):
            worst_ks = self.worst_ks.to_dict()
        else:
            worst_ks = self.worst_ks


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "per_seed": per_seed,
            "seeds": seeds,
            "seeds_passed": seeds_passed,
        })
        if c2st is not UNSET:
            field_dict["c2st"] = c2st
        if decoder_passed is not UNSET:
            field_dict["decoder_passed"] = decoder_passed
        if n_generated is not UNSET:
            field_dict["n_generated"] = n_generated
        if n_reference is not UNSET:
            field_dict["n_reference"] = n_reference
        if passed is not UNSET:
            field_dict["passed"] = passed
        if sampler is not UNSET:
            field_dict["sampler"] = sampler
        if steps is not UNSET:
            field_dict["steps"] = steps
        if worst_ks is not UNSET:
            field_dict["worst_ks"] = worst_ks

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.c2_st_figure import C2StFigure # noqa: PLC0415
        from ..models.ks_figure import KsFigure # noqa: PLC0415
        from ..models.seed_result import SeedResult # noqa: PLC0415
        d = dict(src_dict)
        per_seed = []
        _per_seed = d.pop("per_seed")
        for per_seed_item_data in (_per_seed):
            per_seed_item = SeedResult.from_dict(per_seed_item_data)



            per_seed.append(per_seed_item)


        seeds = d.pop("seeds")

        seeds_passed = d.pop("seeds_passed")

        def _parse_c2st(data: object) -> C2StFigure | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                c2st_type_0 = C2StFigure.from_dict(data)



                return c2st_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(C2StFigure | None | Unset, data)

        c2st = _parse_c2st(d.pop("c2st", UNSET))


        def _parse_decoder_passed(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        decoder_passed = _parse_decoder_passed(d.pop("decoder_passed", UNSET))


        def _parse_n_generated(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        n_generated = _parse_n_generated(d.pop("n_generated", UNSET))


        def _parse_n_reference(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        n_reference = _parse_n_reference(d.pop("n_reference", UNSET))


        def _parse_passed(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        passed = _parse_passed(d.pop("passed", UNSET))


        def _parse_sampler(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        sampler = _parse_sampler(d.pop("sampler", UNSET))


        def _parse_steps(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        steps = _parse_steps(d.pop("steps", UNSET))


        def _parse_worst_ks(data: object) -> KsFigure | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                worst_ks_type_0 = KsFigure.from_dict(data)



                return worst_ks_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(KsFigure | None | Unset, data)

        worst_ks = _parse_worst_ks(d.pop("worst_ks", UNSET))


        headline = cls(
            per_seed=per_seed,
            seeds=seeds,
            seeds_passed=seeds_passed,
            c2st=c2st,
            decoder_passed=decoder_passed,
            n_generated=n_generated,
            n_reference=n_reference,
            passed=passed,
            sampler=sampler,
            steps=steps,
            worst_ks=worst_ks,
        )


        headline.additional_properties = d
        return headline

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
