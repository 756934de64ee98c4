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

    With any bound of the box (D, C/F/E, convexity: the filter of `GET /grains`, the C/F/E region as
    c_/f_/e_ bounds or the compact `cfe`), the job is targeted: a conditional model aims every batch at
    the box and keeps only the grains inside it, up to 20 attempts per grain wanted.

        Attributes:
            n (int): Number of grains, 1 to 10000.
            backend (GenerateRequestBackendType0 | None | Unset): Inference backend (default onnx).
            c_max (float | None | Unset): Box: largest C.
            c_min (float | None | Unset): Box: smallest C.
            cfe (None | str | Unset): Box: the C/F/E region as `C_LO:C_HI,F_LO:F_HI,E_LO:E_HI` (an empty side is open),
                instead of c_/f_/e_ bounds.
            convexity_max (float | None | Unset): Box: largest convexity.
            convexity_min (float | None | Unset): Box: smallest convexity V / V(hull).
            d_max (float | None | Unset): Box: largest D, mm (inclusive).
            d_min (float | None | Unset): Box: smallest D, mm (inclusive).
            e_max (float | None | Unset): Box: largest E.
            e_min (float | None | Unset): Box: smallest E.
            f_max (float | None | Unset): Box: largest F.
            f_min (float | None | Unset): Box: smallest F.
            model (None | str | Unset): Model name (default: the served model).
            sampler (GenerateRequestSamplerType0 | None | Unset): Sampler (model default when omitted).
            seed (int | None | Unset): Job seed (random when omitted).
            steps (int | None | Unset): Denoising steps (model default when omitted).
     """

    n: int
    backend: GenerateRequestBackendType0 | None | Unset = UNSET
    c_max: float | None | Unset = UNSET
    c_min: float | None | Unset = UNSET
    cfe: None | str | Unset = UNSET
    convexity_max: float | None | Unset = UNSET
    convexity_min: float | None | Unset = UNSET
    d_max: float | None | Unset = UNSET
    d_min: float | None | Unset = UNSET
    e_max: float | None | Unset = UNSET
    e_min: float | None | Unset = UNSET
    f_max: float | None | Unset = UNSET
    f_min: float | None | Unset = UNSET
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

        c_max: float | None | Unset
        if isinstance(self.c_max, Unset):
            c_max = UNSET
        else:
            c_max = self.c_max

        c_min: float | None | Unset
        if isinstance(self.c_min, Unset):
            c_min = UNSET
        else:
            c_min = self.c_min

        cfe: None | str | Unset
        if isinstance(self.cfe, Unset):
            cfe = UNSET
        else:
            cfe = self.cfe

        convexity_max: float | None | Unset
        if isinstance(self.convexity_max, Unset):
            convexity_max = UNSET
        else:
            convexity_max = self.convexity_max

        convexity_min: float | None | Unset
        if isinstance(self.convexity_min, Unset):
            convexity_min = UNSET
        else:
            convexity_min = self.convexity_min

        d_max: float | None | Unset
        if isinstance(self.d_max, Unset):
            d_max = UNSET
        else:
            d_max = self.d_max

        d_min: float | None | Unset
        if isinstance(self.d_min, Unset):
            d_min = UNSET
        else:
            d_min = self.d_min

        e_max: float | None | Unset
        if isinstance(self.e_max, Unset):
            e_max = UNSET
        else:
            e_max = self.e_max

        e_min: float | None | Unset
        if isinstance(self.e_min, Unset):
            e_min = UNSET
        else:
            e_min = self.e_min

        f_max: float | None | Unset
        if isinstance(self.f_max, Unset):
            f_max = UNSET
        else:
            f_max = self.f_max

        f_min: float | None | Unset
        if isinstance(self.f_min, Unset):
            f_min = UNSET
        else:
            f_min = self.f_min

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
        if c_max is not UNSET:
            field_dict["c_max"] = c_max
        if c_min is not UNSET:
            field_dict["c_min"] = c_min
        if cfe is not UNSET:
            field_dict["cfe"] = cfe
        if convexity_max is not UNSET:
            field_dict["convexity_max"] = convexity_max
        if convexity_min is not UNSET:
            field_dict["convexity_min"] = convexity_min
        if d_max is not UNSET:
            field_dict["d_max"] = d_max
        if d_min is not UNSET:
            field_dict["d_min"] = d_min
        if e_max is not UNSET:
            field_dict["e_max"] = e_max
        if e_min is not UNSET:
            field_dict["e_min"] = e_min
        if f_max is not UNSET:
            field_dict["f_max"] = f_max
        if f_min is not UNSET:
            field_dict["f_min"] = f_min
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


        def _parse_c_max(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        c_max = _parse_c_max(d.pop("c_max", UNSET))


        def _parse_c_min(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        c_min = _parse_c_min(d.pop("c_min", UNSET))


        def _parse_cfe(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        cfe = _parse_cfe(d.pop("cfe", UNSET))


        def _parse_convexity_max(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        convexity_max = _parse_convexity_max(d.pop("convexity_max", UNSET))


        def _parse_convexity_min(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        convexity_min = _parse_convexity_min(d.pop("convexity_min", UNSET))


        def _parse_d_max(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        d_max = _parse_d_max(d.pop("d_max", UNSET))


        def _parse_d_min(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        d_min = _parse_d_min(d.pop("d_min", UNSET))


        def _parse_e_max(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        e_max = _parse_e_max(d.pop("e_max", UNSET))


        def _parse_e_min(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        e_min = _parse_e_min(d.pop("e_min", UNSET))


        def _parse_f_max(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        f_max = _parse_f_max(d.pop("f_max", UNSET))


        def _parse_f_min(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        f_min = _parse_f_min(d.pop("f_min", UNSET))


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
            c_max=c_max,
            c_min=c_min,
            cfe=cfe,
            convexity_max=convexity_max,
            convexity_min=convexity_min,
            d_max=d_max,
            d_min=d_min,
            e_max=e_max,
            e_min=e_min,
            f_max=f_max,
            f_min=f_min,
            model=model,
            sampler=sampler,
            seed=seed,
            steps=steps,
        )

        return generate_request

