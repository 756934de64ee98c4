from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.http_validation_error import HTTPValidationError
from ...models.message import Message
from typing import cast



def _get_kwargs(
    assembly_id: str,

) -> dict[str, Any]:
    

    

    

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/assemblies/{assembly_id}/bundle".format(assembly_id=quote(str(assembly_id), safe=""),),
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Any | HTTPValidationError | Message | None:
    if response.status_code == 401:
        response_401 = Message.from_dict(response.json())



        return response_401

    if response.status_code == 403:
        response_403 = Message.from_dict(response.json())



        return response_403

    if response.status_code == 404:
        response_404 = cast(Any, None)
        return response_404

    if response.status_code == 409:
        response_409 = cast(Any, None)
        return response_409

    if response.status_code == 422:
        response_422 = HTTPValidationError.from_dict(response.json())



        return response_422

    if response.status_code == 429:
        response_429 = Message.from_dict(response.json())



        return response_429

    if response.status_code == 503:
        response_503 = Message.from_dict(response.json())



        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Any | HTTPValidationError | Message]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    assembly_id: str,
    *,
    client: AuthenticatedClient,

) -> Response[Any | HTTPValidationError | Message]:
    """ Get Assembly Bundle

     The bundle zip of a done assembly (409 while it is not done, or when it failed).

    Args:
        assembly_id (str): The assembly's id (a UUID).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | HTTPValidationError | Message]
     """


    kwargs = _get_kwargs(
        assembly_id=assembly_id,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    assembly_id: str,
    *,
    client: AuthenticatedClient,

) -> Any | HTTPValidationError | Message | None:
    """ Get Assembly Bundle

     The bundle zip of a done assembly (409 while it is not done, or when it failed).

    Args:
        assembly_id (str): The assembly's id (a UUID).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | HTTPValidationError | Message
     """


    return sync_detailed(
        assembly_id=assembly_id,
client=client,

    ).parsed

async def asyncio_detailed(
    assembly_id: str,
    *,
    client: AuthenticatedClient,

) -> Response[Any | HTTPValidationError | Message]:
    """ Get Assembly Bundle

     The bundle zip of a done assembly (409 while it is not done, or when it failed).

    Args:
        assembly_id (str): The assembly's id (a UUID).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | HTTPValidationError | Message]
     """


    kwargs = _get_kwargs(
        assembly_id=assembly_id,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    assembly_id: str,
    *,
    client: AuthenticatedClient,

) -> Any | HTTPValidationError | Message | None:
    """ Get Assembly Bundle

     The bundle zip of a done assembly (409 while it is not done, or when it failed).

    Args:
        assembly_id (str): The assembly's id (a UUID).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | HTTPValidationError | Message
     """


    return (await asyncio_detailed(
        assembly_id=assembly_id,
client=client,

    )).parsed
