from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.get_grain_mesh_format import GetGrainMeshFormat
from ...models.http_validation_error import HTTPValidationError
from ...models.message import Message
from ...types import File, FileTypes
from ...types import UNSET, Unset
from io import BytesIO
from typing import cast



def _get_kwargs(
    grain_id: str,
    *,
    format_: GetGrainMeshFormat | Unset = GetGrainMeshFormat.STL,

) -> dict[str, Any]:
    

    

    params: dict[str, Any] = {}

    json_format_: str | Unset = UNSET
    if not isinstance(format_, Unset):
        json_format_ = format_.value

    params["format"] = json_format_


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/grains/{grain_id}/mesh".format(grain_id=quote(str(grain_id), safe=""),),
        "params": params,
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Any | File | HTTPValidationError | Message | None:
    if response.status_code == 200:
        response_200 = File(
             payload = BytesIO(response.content)
        )



        return response_200

    if response.status_code == 404:
        response_404 = cast(Any, None)
        return response_404

    if response.status_code == 410:
        response_410 = cast(Any, None)
        return response_410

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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Any | File | HTTPValidationError | Message]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    grain_id: str,
    *,
    client: AuthenticatedClient | Client,
    format_: GetGrainMeshFormat | Unset = GetGrainMeshFormat.STL,

) -> Response[Any | File | HTTPValidationError | Message]:
    """ Grain Mesh

     The grain's mesh in mm, in one of the mesh formats (binary STL by default). A grain whose mesh is
    gone is a 410, one whose stored mesh is damaged a 422.

    Args:
        grain_id (str): The grain's id (a UUID).
        format_ (GetGrainMeshFormat | Unset): Mesh file format. Default: GetGrainMeshFormat.STL.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | File | HTTPValidationError | Message]
     """


    kwargs = _get_kwargs(
        grain_id=grain_id,
format_=format_,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    grain_id: str,
    *,
    client: AuthenticatedClient | Client,
    format_: GetGrainMeshFormat | Unset = GetGrainMeshFormat.STL,

) -> Any | File | HTTPValidationError | Message | None:
    """ Grain Mesh

     The grain's mesh in mm, in one of the mesh formats (binary STL by default). A grain whose mesh is
    gone is a 410, one whose stored mesh is damaged a 422.

    Args:
        grain_id (str): The grain's id (a UUID).
        format_ (GetGrainMeshFormat | Unset): Mesh file format. Default: GetGrainMeshFormat.STL.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | File | HTTPValidationError | Message
     """


    return sync_detailed(
        grain_id=grain_id,
client=client,
format_=format_,

    ).parsed

async def asyncio_detailed(
    grain_id: str,
    *,
    client: AuthenticatedClient | Client,
    format_: GetGrainMeshFormat | Unset = GetGrainMeshFormat.STL,

) -> Response[Any | File | HTTPValidationError | Message]:
    """ Grain Mesh

     The grain's mesh in mm, in one of the mesh formats (binary STL by default). A grain whose mesh is
    gone is a 410, one whose stored mesh is damaged a 422.

    Args:
        grain_id (str): The grain's id (a UUID).
        format_ (GetGrainMeshFormat | Unset): Mesh file format. Default: GetGrainMeshFormat.STL.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | File | HTTPValidationError | Message]
     """


    kwargs = _get_kwargs(
        grain_id=grain_id,
format_=format_,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    grain_id: str,
    *,
    client: AuthenticatedClient | Client,
    format_: GetGrainMeshFormat | Unset = GetGrainMeshFormat.STL,

) -> Any | File | HTTPValidationError | Message | None:
    """ Grain Mesh

     The grain's mesh in mm, in one of the mesh formats (binary STL by default). A grain whose mesh is
    gone is a 410, one whose stored mesh is damaged a 422.

    Args:
        grain_id (str): The grain's id (a UUID).
        format_ (GetGrainMeshFormat | Unset): Mesh file format. Default: GetGrainMeshFormat.STL.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | File | HTTPValidationError | Message
     """


    return (await asyncio_detailed(
        grain_id=grain_id,
client=client,
format_=format_,

    )).parsed
