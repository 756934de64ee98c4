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
    name: str,
    file: str,

) -> dict[str, Any]:
    

    

    

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/models/{name}/plots/{file}".format(name=quote(str(name), safe=""),file=quote(str(file), safe=""),),
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Any | Message | None:
    if response.status_code == 404:
        response_404 = cast(Any, None)
        return response_404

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
    name: str,
    file: str,
    *,
    client: AuthenticatedClient | Client,

) -> Response[Any | Message]:
    """ Get Model Plot

     One plot of a model's report card (a PNG of its plots/ folder).

    Args:
        name (str): A model's name (GET /models).
        file (str): A PNG file of the model's plots/ folder.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Message]
     """


    kwargs = _get_kwargs(
        name=name,
file=file,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    name: str,
    file: str,
    *,
    client: AuthenticatedClient | Client,

) -> Any | Message | None:
    """ Get Model Plot

     One plot of a model's report card (a PNG of its plots/ folder).

    Args:
        name (str): A model's name (GET /models).
        file (str): A PNG file of the model's plots/ folder.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Message
     """


    return sync_detailed(
        name=name,
file=file,
client=client,

    ).parsed

async def asyncio_detailed(
    name: str,
    file: str,
    *,
    client: AuthenticatedClient | Client,

) -> Response[Any | Message]:
    """ Get Model Plot

     One plot of a model's report card (a PNG of its plots/ folder).

    Args:
        name (str): A model's name (GET /models).
        file (str): A PNG file of the model's plots/ folder.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Message]
     """


    kwargs = _get_kwargs(
        name=name,
file=file,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    name: str,
    file: str,
    *,
    client: AuthenticatedClient | Client,

) -> Any | Message | None:
    """ Get Model Plot

     One plot of a model's report card (a PNG of its plots/ folder).

    Args:
        name (str): A model's name (GET /models).
        file (str): A PNG file of the model's plots/ folder.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Message
     """


    return (await asyncio_detailed(
        name=name,
file=file,
client=client,

    )).parsed
