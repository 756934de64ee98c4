from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="ShapeRange")



@_attrs_define
class ShapeRange:
    """ C, F, E ranges [lo, hi] within [0, 1]; an omitted one is open.

        Attributes:
            c (list[float] | None | Unset):
            e (list[float] | None | Unset):
            f (list[float] | None | Unset):
     """

    c: list[float] | None | Unset = UNSET
    e: list[float] | None | Unset = UNSET
    f: list[float] | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        c: list[float] | None | Unset
        if isinstance(self.c, Unset):
            c = UNSET
        elif isinstance(self.c, list):
            c = []
            for c_type_0_item_data in self.c:
                c_type_0_item: float
                c_type_0_item = c_type_0_item_data
                c.append(c_type_0_item)


        else:
            c = self.c

        e: list[float] | None | Unset
        if isinstance(self.e, Unset):
            e = UNSET
        elif isinstance(self.e, list):
            e = []
            for e_type_0_item_data in self.e:
                e_type_0_item: float
                e_type_0_item = e_type_0_item_data
                e.append(e_type_0_item)


        else:
            e = self.e

        f: list[float] | None | Unset
        if isinstance(self.f, Unset):
            f = UNSET
        elif isinstance(self.f, list):
            f = []
            for f_type_0_item_data in self.f:
                f_type_0_item: float
                f_type_0_item = f_type_0_item_data
                f.append(f_type_0_item)


        else:
            f = self.f


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if c is not UNSET:
            field_dict["C"] = c
        if e is not UNSET:
            field_dict["E"] = e
        if f is not UNSET:
            field_dict["F"] = f

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_c(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                c_type_0 = []
                _c_type_0 = data
                for c_type_0_item_data in (_c_type_0):
                    def _parse_c_type_0_item(data: object) -> float:
                        return cast(float, data)

                    c_type_0_item = _parse_c_type_0_item(c_type_0_item_data)

                    c_type_0.append(c_type_0_item)

                return c_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        c = _parse_c(d.pop("C", UNSET))


        def _parse_e(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                e_type_0 = []
                _e_type_0 = data
                for e_type_0_item_data in (_e_type_0):
                    def _parse_e_type_0_item(data: object) -> float:
                        return cast(float, data)

                    e_type_0_item = _parse_e_type_0_item(e_type_0_item_data)

                    e_type_0.append(e_type_0_item)

                return e_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        e = _parse_e(d.pop("E", UNSET))


        def _parse_f(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                f_type_0 = []
                _f_type_0 = data
                for f_type_0_item_data in (_f_type_0):
                    def _parse_f_type_0_item(data: object) -> float:
                        return cast(float, data)

                    f_type_0_item = _parse_f_type_0_item(f_type_0_item_data)

                    f_type_0.append(f_type_0_item)

                return f_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        f = _parse_f(d.pop("F", UNSET))


        shape_range = cls(
            c=c,
            e=e,
            f=f,
        )

        return shape_range

