from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.generate_request_backend_type_0 import GenerateRequestBackendType0
from ..models.generate_request_sampler_type_0 import GenerateRequestSamplerType0
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="GenerateRequest")



@_attrs_define
class GenerateRequest:
    """ Ask for n new grains of a model; they are generated, meshed, measured and catalogued.

        Attributes:
            n (int): Number of grains, 1 to 10000.
            backend (GenerateRequestBackendType0 | None | Unset): Inference backend (default onnx).
            model (None | str | Unset): Model name (default: the served model).
            sampler (GenerateRequestSamplerType0 | None | Unset): Sampler (model default when omitted).
            seed (int | None | Unset): Job seed (random when omitted).
            steps (int | None | Unset): Denoising steps (model default when omitted).
     """

    n: int
    backend: GenerateRequestBackendType0 | None | Unset = UNSET
    model: None | str | Unset = UNSET
    sampler: GenerateRequestSamplerType0 | None | Unset = UNSET
    seed: int | None | Unset = UNSET
    steps: int | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        n = self.n

        backend: None | str | Unset
        if isinstance(self.backend, Unset):
            backend = UNSET
        elif isinstance(self.backend, GenerateRequestBackendType0):
            backend = self.backend.value
        else:
            backend = self.backend

        model: None | str | Unset
        if isinstance(self.model, Unset):
            model = UNSET
        else:
            model = self.model

        sampler: None | str | Unset
        if isinstance(self.sampler, Unset):
            sampler = UNSET
        elif isinstance(self.sampler, GenerateRequestSamplerType0):
            sampler = self.sampler.value
        else:
            sampler = self.sampler

        seed: int | None | Unset
        if isinstance(self.seed, Unset):
            seed = UNSET
        else:
            seed = self.seed

        steps: int | None | Unset
        if isinstance(self.steps, Unset):
            steps = UNSET
        else:
            steps = self.steps


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "n": n,
        })
        if backend is not UNSET:
            field_dict["backend"] = backend
        if model is not UNSET:
            field_dict["model"] = model
        if sampler is not UNSET:
            field_dict["sampler"] = sampler
        if seed is not UNSET:
            field_dict["seed"] = seed
        if steps is not UNSET:
            field_dict["steps"] = steps

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        n = d.pop("n")

        def _parse_backend(data: object) -> GenerateRequestBackendType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                backend_type_0 = GenerateRequestBackendType0(data)



                return backend_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(GenerateRequestBackendType0 | None | Unset, data)

        backend = _parse_backend(d.pop("backend", UNSET))


        def _parse_model(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        model = _parse_model(d.pop("model", UNSET))


        def _parse_sampler(data: object) -> GenerateRequestSamplerType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                sampler_type_0 = GenerateRequestSamplerType0(data)



                return sampler_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(GenerateRequestSamplerType0 | None | Unset, data)

        sampler = _parse_sampler(d.pop("sampler", UNSET))


        def _parse_seed(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        seed = _parse_seed(d.pop("seed", UNSET))


        def _parse_steps(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        steps = _parse_steps(d.pop("steps", UNSET))


        generate_request = cls(
            n=n,
            backend=backend,
            model=model,
            sampler=sampler,
            seed=seed,
            steps=steps,
        )

        return generate_request

