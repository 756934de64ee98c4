from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="SeedResult")



@_attrs_define
class SeedResult:
    """ 
        Attributes:
            c2st_accuracy (float | None | Unset):
            failing (list[str] | Unset):
            passed (bool | None | Unset):
            seed (int | None | Unset):
     """

    c2st_accuracy: float | None | Unset = UNSET
    failing: list[str] | Unset = UNSET
    passed: bool | None | Unset = UNSET
    seed: int | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        c2st_accuracy: float | None | Unset
        if isinstance(self.c2st_accuracy, Unset):
            c2st_accuracy = UNSET
        else:
            c2st_accuracy = self.c2st_accuracy

        failing: list[str] | Unset = UNSET
        if not isinstance(self.failing, Unset):
            failing = self.failing



        passed: bool | None | Unset
        if isinstance(self.passed, Unset):
            passed = UNSET
        else:
            passed = self.passed

        seed: int | None | Unset
        if isinstance(self.seed, Unset):
            seed = UNSET
        else:
            seed = self.seed


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
        })
        if c2st_accuracy is not UNSET:
            field_dict["c2st_accuracy"] = c2st_accuracy
        if failing is not UNSET:
            field_dict["failing"] = failing
        if passed is not UNSET:
            field_dict["passed"] = passed
        if seed is not UNSET:
            field_dict["seed"] = seed

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_c2st_accuracy(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        c2st_accuracy = _parse_c2st_accuracy(d.pop("c2st_accuracy", UNSET))


        failing = cast(list[str], d.pop("failing", UNSET))


        def _parse_passed(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        passed = _parse_passed(d.pop("passed", UNSET))


        def _parse_seed(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        seed = _parse_seed(d.pop("seed", UNSET))


        seed_result = cls(
            c2st_accuracy=c2st_accuracy,
            failing=failing,
            passed=passed,
            seed=seed,
        )


        seed_result.additional_properties = d
        return seed_result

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
