from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.assembly_request_exports_item import AssemblyRequestExportsItem
from ..models.assembly_request_format import AssemblyRequestFormat
from ..models.assembly_request_source import AssemblyRequestSource
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.container_spec import ContainerSpec
  from ..models.shape_range import ShapeRange
  from ..models.size_range import SizeRange





T = TypeVar("T", bound="AssemblyRequest")



@_attrs_define
class AssemblyRequest:
    """ Pour grains of a targeted size and shape into a container and return the settled assembly.

        Attributes:
            clump_accuracy (float | Unset): Fraction of each grain's volume its inscribed spheres fill before the clump is
                matched to the grain's volume: higher gives more spheres per grain and a closer surface. Default: 0.8.
            container (ContainerSpec | Unset): Closed-bottom cylinder, mm (the paper's defaults).
            exports (list[AssemblyRequestExportsItem] | Unset): DEM decks the bundle carries under dem/<code>/ (SI units):
                lammps (data file, molecule files, input script), liggghts (multisphere templates, insertion file, input
                script), yade (a Python script), spheres (a CSV of every grain's spheres). Each grain becomes a clump of
                spheres.
            format_ (AssemblyRequestFormat | Unset): Mesh format of the bundle. Default: AssemblyRequestFormat.STL.
            model (None | str | Unset): Model name (GET /models): the grains the catalog lacks are generated with it, and
                only its grains are poured. Omitted: any catalog grains, and the default model for the grains they lack.
            seed (int | Unset):  Default: 0.
            shape (None | ShapeRange | Unset):
            size (None | SizeRange | Unset):
            source (AssemblyRequestSource | Unset):  Default: AssemblyRequestSource.CATALOG.
     """

    clump_accuracy: float | Unset = 0.8
    container: ContainerSpec | Unset = UNSET
    exports: list[AssemblyRequestExportsItem] | Unset = UNSET
    format_: AssemblyRequestFormat | Unset = AssemblyRequestFormat.STL
    model: None | str | Unset = UNSET
    seed: int | Unset = 0
    shape: None | ShapeRange | Unset = UNSET
    size: None | SizeRange | Unset = UNSET
    source: AssemblyRequestSource | Unset = AssemblyRequestSource.CATALOG





    def to_dict(self) -> dict[str, Any]:
        from ..models.container_spec import ContainerSpec # noqa: PLC0415
        from ..models.shape_range import ShapeRange # noqa: PLC0415
        from ..models.size_range import SizeRange # noqa: PLC0415
        clump_accuracy = self.clump_accuracy

        container: dict[str, Any] | Unset = UNSET
        if not isinstance(self.container, Unset):
            container = self.container.to_dict()

        exports: list[str] | Unset = UNSET
        if not isinstance(self.exports, Unset):
            exports = []
            for exports_item_data in self.exports:
                exports_item = exports_item_data.value
                exports.append(exports_item)



        format_: str | Unset = UNSET
        if not isinstance(self.format_, Unset):
            format_ = self.format_.value


        model: None | str | Unset
        if isinstance(self.model, Unset):
            model = UNSET
        else:
            model = self.model

        seed = self.seed

        shape: dict[str, Any] | None | Unset
        if isinstance(self.shape, Unset):
            shape = UNSET
        elif isinstance(self.shape, ShapeRange):
            shape = self.shape.to_dict()
        else:
            shape = self.shape

        size: dict[str, Any] | None | Unset
        if isinstance(self.size, Unset):
            size = UNSET
        elif isinstance(self.size, SizeRange):
            size = self.size.to_dict()
        else:
            size = self.size

        source: str | Unset = UNSET
        if not isinstance(self.source, Unset):
            source = self.source.value



        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if clump_accuracy is not UNSET:
            field_dict["clump_accuracy"] = clump_accuracy
        if container is not UNSET:
            field_dict["container"] = container
        if exports is not UNSET:
            field_dict["exports"] = exports
        if format_ is not UNSET:
            field_dict["format"] = format_
        if model is not UNSET:
            field_dict["model"] = model
        if seed is not UNSET:
            field_dict["seed"] = seed
        if shape is not UNSET:
            field_dict["shape"] = shape
        if size is not UNSET:
            field_dict["size"] = size
        if source is not UNSET:
            field_dict["source"] = source

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.container_spec import ContainerSpec # noqa: PLC0415
        from ..models.shape_range import ShapeRange # noqa: PLC0415
        from ..models.size_range import SizeRange # noqa: PLC0415
        d = dict(src_dict)
        clump_accuracy = d.pop("clump_accuracy", UNSET)

        _container = d.pop("container", UNSET)
        container: ContainerSpec | Unset
        if isinstance(_container,  Unset):
            container = UNSET
        else:
            container = ContainerSpec.from_dict(_container)




        _exports = d.pop("exports", UNSET)
        exports: list[AssemblyRequestExportsItem] | Unset = UNSET
        if _exports is not UNSET:
            exports = []
            for exports_item_data in _exports:
                exports_item = AssemblyRequestExportsItem(exports_item_data)



                exports.append(exports_item)


        _format_ = d.pop("format", UNSET)
        format_: AssemblyRequestFormat | Unset
        if isinstance(_format_,  Unset):
            format_ = UNSET
        else:
            format_ = AssemblyRequestFormat(_format_)




        def _parse_model(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        model = _parse_model(d.pop("model", UNSET))


        seed = d.pop("seed", UNSET)

        def _parse_shape(data: object) -> None | ShapeRange | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                shape_type_0 = ShapeRange.from_dict(data)



                return shape_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ShapeRange | Unset, data)

        shape = _parse_shape(d.pop("shape", UNSET))


        def _parse_size(data: object) -> None | SizeRange | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                size_type_0 = SizeRange.from_dict(data)



                return size_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SizeRange | Unset, data)

        size = _parse_size(d.pop("size", UNSET))


        _source = d.pop("source", UNSET)
        source: AssemblyRequestSource | Unset
        if isinstance(_source,  Unset):
            source = UNSET
        else:
            source = AssemblyRequestSource(_source)




        assembly_request = cls(
            clump_accuracy=clump_accuracy,
            container=container,
            exports=exports,
            format_=format_,
            model=model,
            seed=seed,
            shape=shape,
            size=size,
            source=source,
        )

        return assembly_request

