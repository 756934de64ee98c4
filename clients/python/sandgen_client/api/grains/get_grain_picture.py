from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.message import Message
from typing import cast



def _get_kwargs(
    grain_id: str,

) -> dict[str, Any]:
    

    

    

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/grains/{grain_id}/picture.png".format(grain_id=quote(str(grain_id), safe=""),),
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Any | Message | None:
    if response.status_code == 304:
        response_304 = cast(Any, None)
        return response_304

    if response.status_code == 404:
        response_404 = cast(Any, None)
        return response_404

    if response.status_code == 410:
        response_410 = cast(Any, None)
        return response_410

    if response.status_code == 422:
        response_422 = cast(Any, None)
        return response_422

    if response.status_code == 503:
        response_503 = Message.from_dict(response.json())



        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Any | Message]:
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

) -> Response[Any | Message]:
    """ Grain Picture

     A small picture of the grain: its mesh seen along one fixed oblique direction (the same for every
    grain), shaded, fitted to the picture (the picture shows the shape; D gives the size). Rendered the
    first time it is asked for, then served from a cache; `ETag` and `Cache-Control` let browsers keep
    it.
    A grain whose mesh is gone is a 410, one whose stored mesh cannot be drawn a 422.

    Args:
        grain_id (str): The grain's id (a UUID).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Message]
     """


    kwargs = _get_kwargs(
        grain_id=grain_id,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    grain_id: str,
    *,
    client: AuthenticatedClient | Client,

) -> Any | Message | None:
    """ Grain Picture

     A small picture of the grain: its mesh seen along one fixed oblique direction (the same for every
    grain), shaded, fitted to the picture (the picture shows the shape; D gives the size). Rendered the
    first time it is asked for, then served from a cache; `ETag` and `Cache-Control` let browsers keep
    it.
    A grain whose mesh is gone is a 410, one whose stored mesh cannot be drawn a 422.

    Args:
        grain_id (str): The grain's id (a UUID).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Message
     """


    return sync_detailed(
        grain_id=grain_id,
client=client,

    ).parsed

async def asyncio_detailed(
    grain_id: str,
    *,
    client: AuthenticatedClient | Client,

) -> Response[Any | Message]:
    """ Grain Picture

     A small picture of the grain: its mesh seen along one fixed oblique direction (the same for every
    grain), shaded, fitted to the picture (the picture shows the shape; D gives the size). Rendered the
    first time it is asked for, then served from a cache; `ETag` and `Cache-Control` let browsers keep
    it.
    A grain whose mesh is gone is a 410, one whose stored mesh cannot be drawn a 422.

    Args:
        grain_id (str): The grain's id (a UUID).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Message]
     """


    kwargs = _get_kwargs(
        grain_id=grain_id,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    grain_id: str,
    *,
    client: AuthenticatedClient | Client,

) -> Any | Message | None:
    """ Grain Picture

     A small picture of the grain: its mesh seen along one fixed oblique direction (the same for every
    grain), shaded, fitted to the picture (the picture shows the shape; D gives the size). Rendered the
    first time it is asked for, then served from a cache; `ETag` and `Cache-Control` let browsers keep
    it.
    A grain whose mesh is gone is a 410, one whose stored mesh cannot be drawn a 422.

    Args:
        grain_id (str): The grain's id (a UUID).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Message
     """


    return (await asyncio_detailed(
        grain_id=grain_id,
client=client,

    )).parsed
