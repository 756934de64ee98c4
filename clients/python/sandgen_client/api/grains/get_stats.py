from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.http_validation_error import HTTPValidationError
from ...models.message import Message
from ...models.stats_out import StatsOut
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    *,
    d_min: float | None | Unset = UNSET,
    d_max: float | None | Unset = UNSET,
    c_min: float | None | Unset = UNSET,
    c_max: float | None | Unset = UNSET,
    f_min: float | None | Unset = UNSET,
    f_max: float | None | Unset = UNSET,
    e_min: float | None | Unset = UNSET,
    e_max: float | None | Unset = UNSET,
    cfe: None | str | Unset = UNSET,
    convexity_min: float | None | Unset = UNSET,
    convexity_max: float | None | Unset = UNSET,
    model: None | str | Unset = UNSET,
    job: None | str | Unset = UNSET,
    model_version: None | str | Unset = UNSET,

) -> dict[str, Any]:
    

    

    params: dict[str, Any] = {}

    json_d_min: float | None | Unset
    if isinstance(d_min, Unset):
        json_d_min = UNSET
    else:
        json_d_min = d_min
    params["d_min"] = json_d_min

    json_d_max: float | None | Unset
    if isinstance(d_max, Unset):
        json_d_max = UNSET
    else:
        json_d_max = d_max
    params["d_max"] = json_d_max

    json_c_min: float | None | Unset
    if isinstance(c_min, Unset):
        json_c_min = UNSET
    else:
        json_c_min = c_min
    params["c_min"] = json_c_min

    json_c_max: float | None | Unset
    if isinstance(c_max, Unset):
        json_c_max = UNSET
    else:
        json_c_max = c_max
    params["c_max"] = json_c_max

    json_f_min: float | None | Unset
    if isinstance(f_min, Unset):
        json_f_min = UNSET
    else:
        json_f_min = f_min
    params["f_min"] = json_f_min

    json_f_max: float | None | Unset
    if isinstance(f_max, Unset):
        json_f_max = UNSET
    else:
        json_f_max = f_max
    params["f_max"] = json_f_max

    json_e_min: float | None | Unset
    if isinstance(e_min, Unset):
        json_e_min = UNSET
    else:
        json_e_min = e_min
    params["e_min"] = json_e_min

    json_e_max: float | None | Unset
    if isinstance(e_max, Unset):
        json_e_max = UNSET
    else:
        json_e_max = e_max
    params["e_max"] = json_e_max

    json_cfe: None | str | Unset
    if isinstance(cfe, Unset):
        json_cfe = UNSET
    else:
        json_cfe = cfe
    params["cfe"] = json_cfe

    json_convexity_min: float | None | Unset
    if isinstance(convexity_min, Unset):
        json_convexity_min = UNSET
    else:
        json_convexity_min = convexity_min
    params["convexity_min"] = json_convexity_min

    json_convexity_max: float | None | Unset
    if isinstance(convexity_max, Unset):
        json_convexity_max = UNSET
    else:
        json_convexity_max = convexity_max
    params["convexity_max"] = json_convexity_max

    json_model: None | str | Unset
    if isinstance(model, Unset):
        json_model = UNSET
    else:
        json_model = model
    params["model"] = json_model

    json_job: None | str | Unset
    if isinstance(job, Unset):
        json_job = UNSET
    else:
        json_job = job
    params["job"] = json_job

    json_model_version: None | str | Unset
    if isinstance(model_version, Unset):
        json_model_version = UNSET
    else:
        json_model_version = model_version
    params["model_version"] = json_model_version


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/stats",
        "params": params,
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> HTTPValidationError | Message | StatsOut | None:
    if response.status_code == 200:
        response_200 = StatsOut.from_dict(response.json())



        return response_200

    if response.status_code == 422:
        response_422 = HTTPValidationError.from_dict(response.json())



        return response_422

    if response.status_code == 503:
        response_503 = Message.from_dict(response.json())



        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[HTTPValidationError | Message | StatsOut]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    d_min: float | None | Unset = UNSET,
    d_max: float | None | Unset = UNSET,
    c_min: float | None | Unset = UNSET,
    c_max: float | None | Unset = UNSET,
    f_min: float | None | Unset = UNSET,
    f_max: float | None | Unset = UNSET,
    e_min: float | None | Unset = UNSET,
    e_max: float | None | Unset = UNSET,
    cfe: None | str | Unset = UNSET,
    convexity_min: float | None | Unset = UNSET,
    convexity_max: float | None | Unset = UNSET,
    model: None | str | Unset = UNSET,
    job: None | str | Unset = UNSET,
    model_version: None | str | Unset = UNSET,

) -> Response[HTTPValidationError | Message | StatsOut]:
    """ Stats

     The paper's size and shape table (D10 D30 D60 Cu Cc ..., C/F/E mean median std) and the Sand Atlas
    descriptor table (flatness, elongation, sphericity, convexity) of the filtered grains.

    Args:
        d_min (float | None | Unset): Smallest D, mm (inclusive).
        d_max (float | None | Unset): Largest D, mm (inclusive).
        c_min (float | None | Unset):
        c_max (float | None | Unset):
        f_min (float | None | Unset):
        f_max (float | None | Unset):
        e_min (float | None | Unset):
        e_max (float | None | Unset):
        cfe (None | str | Unset): Compact C/F/E region `C_LO:C_HI,F_LO:F_HI,E_LO:E_HI`; an empty
            side is open, e.g. `0.3:0.6,:0.4,0.1:` = C in [0.3, 0.6], F <= 0.4, E >= 0.1. Use either
            cfe or c_/f_/e_ bounds.
        convexity_min (float | None | Unset): Smallest convexity V / V(hull) (inclusive); grains
            without it are left out.
        convexity_max (float | None | Unset): Largest convexity (inclusive).
        model (None | str | Unset): Model name (e.g. `f50-cpu`): the grains that model made, also
            after it was removed from the service. Grains stored before names were kept match
            `model_version` only.
        job (None | str | Unset): Generation job id.
        model_version (None | str | Unset): Model version (a model card's `version`).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[HTTPValidationError | Message | StatsOut]
     """


    kwargs = _get_kwargs(
        d_min=d_min,
d_max=d_max,
c_min=c_min,
c_max=c_max,
f_min=f_min,
f_max=f_max,
e_min=e_min,
e_max=e_max,
cfe=cfe,
convexity_min=convexity_min,
convexity_max=convexity_max,
model=model,
job=job,
model_version=model_version,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    *,
    client: AuthenticatedClient | Client,
    d_min: float | None | Unset = UNSET,
    d_max: float | None | Unset = UNSET,
    c_min: float | None | Unset = UNSET,
    c_max: float | None | Unset = UNSET,
    f_min: float | None | Unset = UNSET,
    f_max: float | None | Unset = UNSET,
    e_min: float | None | Unset = UNSET,
    e_max: float | None | Unset = UNSET,
    cfe: None | str | Unset = UNSET,
    convexity_min: float | None | Unset = UNSET,
    convexity_max: float | None | Unset = UNSET,
    model: None | str | Unset = UNSET,
    job: None | str | Unset = UNSET,
    model_version: None | str | Unset = UNSET,

) -> HTTPValidationError | Message | StatsOut | None:
    """ Stats

     The paper's size and shape table (D10 D30 D60 Cu Cc ..., C/F/E mean median std) and the Sand Atlas
    descriptor table (flatness, elongation, sphericity, convexity) of the filtered grains.

    Args:
        d_min (float | None | Unset): Smallest D, mm (inclusive).
        d_max (float | None | Unset): Largest D, mm (inclusive).
        c_min (float | None | Unset):
        c_max (float | None | Unset):
        f_min (float | None | Unset):
        f_max (float | None | Unset):
        e_min (float | None | Unset):
        e_max (float | None | Unset):
        cfe (None | str | Unset): Compact C/F/E region `C_LO:C_HI,F_LO:F_HI,E_LO:E_HI`; an empty
            side is open, e.g. `0.3:0.6,:0.4,0.1:` = C in [0.3, 0.6], F <= 0.4, E >= 0.1. Use either
            cfe or c_/f_/e_ bounds.
        convexity_min (float | None | Unset): Smallest convexity V / V(hull) (inclusive); grains
            without it are left out.
        convexity_max (float | None | Unset): Largest convexity (inclusive).
        model (None | str | Unset): Model name (e.g. `f50-cpu`): the grains that model made, also
            after it was removed from the service. Grains stored before names were kept match
            `model_version` only.
        job (None | str | Unset): Generation job id.
        model_version (None | str | Unset): Model version (a model card's `version`).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        HTTPValidationError | Message | StatsOut
     """


    return sync_detailed(
        client=client,
d_min=d_min,
d_max=d_max,
c_min=c_min,
c_max=c_max,
f_min=f_min,
f_max=f_max,
e_min=e_min,
e_max=e_max,
cfe=cfe,
convexity_min=convexity_min,
convexity_max=convexity_max,
model=model,
job=job,
model_version=model_version,

    ).parsed

async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    d_min: float | None | Unset = UNSET,
    d_max: float | None | Unset = UNSET,
    c_min: float | None | Unset = UNSET,
    c_max: float | None | Unset = UNSET,
    f_min: float | None | Unset = UNSET,
    f_max: float | None | Unset = UNSET,
    e_min: float | None | Unset = UNSET,
    e_max: float | None | Unset = UNSET,
    cfe: None | str | Unset = UNSET,
    convexity_min: float | None | Unset = UNSET,
    convexity_max: float | None | Unset = UNSET,
    model: None | str | Unset = UNSET,
    job: None | str | Unset = UNSET,
    model_version: None | str | Unset = UNSET,

) -> Response[HTTPValidationError | Message | StatsOut]:
    """ Stats

     The paper's size and shape table (D10 D30 D60 Cu Cc ..., C/F/E mean median std) and the Sand Atlas
    descriptor table (flatness, elongation, sphericity, convexity) of the filtered grains.

    Args:
        d_min (float | None | Unset): Smallest D, mm (inclusive).
        d_max (float | None | Unset): Largest D, mm (inclusive).
        c_min (float | None | Unset):
        c_max (float | None | Unset):
        f_min (float | None | Unset):
        f_max (float | None | Unset):
        e_min (float | None | Unset):
        e_max (float | None | Unset):
        cfe (None | str | Unset): Compact C/F/E region `C_LO:C_HI,F_LO:F_HI,E_LO:E_HI`; an empty
            side is open, e.g. `0.3:0.6,:0.4,0.1:` = C in [0.3, 0.6], F <= 0.4, E >= 0.1. Use either
            cfe or c_/f_/e_ bounds.
        convexity_min (float | None | Unset): Smallest convexity V / V(hull) (inclusive); grains
            without it are left out.
        convexity_max (float | None | Unset): Largest convexity (inclusive).
        model (None | str | Unset): Model name (e.g. `f50-cpu`): the grains that model made, also
            after it was removed from the service. Grains stored before names were kept match
            `model_version` only.
        job (None | str | Unset): Generation job id.
        model_version (None | str | Unset): Model version (a model card's `version`).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[HTTPValidationError | Message | StatsOut]
     """


    kwargs = _get_kwargs(
        d_min=d_min,
d_max=d_max,
c_min=c_min,
c_max=c_max,
f_min=f_min,
f_max=f_max,
e_min=e_min,
e_max=e_max,
cfe=cfe,
convexity_min=convexity_min,
convexity_max=convexity_max,
model=model,
job=job,
model_version=model_version,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    d_min: float | None | Unset = UNSET,
    d_max: float | None | Unset = UNSET,
    c_min: float | None | Unset = UNSET,
    c_max: float | None | Unset = UNSET,
    f_min: float | None | Unset = UNSET,
    f_max: float | None | Unset = UNSET,
    e_min: float | None | Unset = UNSET,
    e_max: float | None | Unset = UNSET,
    cfe: None | str | Unset = UNSET,
    convexity_min: float | None | Unset = UNSET,
    convexity_max: float | None | Unset = UNSET,
    model: None | str | Unset = UNSET,
    job: None | str | Unset = UNSET,
    model_version: None | str | Unset = UNSET,

) -> HTTPValidationError | Message | StatsOut | None:
    """ Stats

     The paper's size and shape table (D10 D30 D60 Cu Cc ..., C/F/E mean median std) and the Sand Atlas
    descriptor table (flatness, elongation, sphericity, convexity) of the filtered grains.

    Args:
        d_min (float | None | Unset): Smallest D, mm (inclusive).
        d_max (float | None | Unset): Largest D, mm (inclusive).
        c_min (float | None | Unset):
        c_max (float | None | Unset):
        f_min (float | None | Unset):
        f_max (float | None | Unset):
        e_min (float | None | Unset):
        e_max (float | None | Unset):
        cfe (None | str | Unset): Compact C/F/E region `C_LO:C_HI,F_LO:F_HI,E_LO:E_HI`; an empty
            side is open, e.g. `0.3:0.6,:0.4,0.1:` = C in [0.3, 0.6], F <= 0.4, E >= 0.1. Use either
            cfe or c_/f_/e_ bounds.
        convexity_min (float | None | Unset): Smallest convexity V / V(hull) (inclusive); grains
            without it are left out.
        convexity_max (float | None | Unset): Largest convexity (inclusive).
        model (None | str | Unset): Model name (e.g. `f50-cpu`): the grains that model made, also
            after it was removed from the service. Grains stored before names were kept match
            `model_version` only.
        job (None | str | Unset): Generation job id.
        model_version (None | str | Unset): Model version (a model card's `version`).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        HTTPValidationError | Message | StatsOut
     """


    return (await asyncio_detailed(
        client=client,
d_min=d_min,
d_max=d_max,
c_min=c_min,
c_max=c_max,
f_min=f_min,
f_max=f_max,
e_min=e_min,
e_max=e_max,
cfe=cfe,
convexity_min=convexity_min,
convexity_max=convexity_max,
model=model,
job=job,
model_version=model_version,

    )).parsed
