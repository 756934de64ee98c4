from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.http_validation_error import HTTPValidationError
from ...models.job_out import JobOut
from ...models.message import Message
from typing import cast



def _get_kwargs(
    job_id: str,

) -> dict[str, Any]:
    

    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/jobs/{job_id}:cancel".format(job_id=quote(str(job_id), safe=""),),
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Any | HTTPValidationError | JobOut | Message | None:
    if response.status_code == 200:
        response_200 = JobOut.from_dict(response.json())



        return response_200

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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Any | HTTPValidationError | JobOut | Message]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    job_id: str,
    *,
    client: AuthenticatedClient,

) -> Response[Any | HTTPValidationError | JobOut | Message]:
    """ Cancel Job

     Cancel a queued or running job (its owner's key or an admin key): unstarted batches are dropped,
    a running batch stops at its next sampling round and stores nothing, so the job's grains and counts
    stay as this answer gives them; the running batch counts against the key's queued work until it
    has stopped.

    Args:
        job_id (str): The job's id (a UUID).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | HTTPValidationError | JobOut | Message]
     """


    kwargs = _get_kwargs(
        job_id=job_id,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    job_id: str,
    *,
    client: AuthenticatedClient,

) -> Any | HTTPValidationError | JobOut | Message | None:
    """ Cancel Job

     Cancel a queued or running job (its owner's key or an admin key): unstarted batches are dropped,
    a running batch stops at its next sampling round and stores nothing, so the job's grains and counts
    stay as this answer gives them; the running batch counts against the key's queued work until it
    has stopped.

    Args:
        job_id (str): The job's id (a UUID).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | HTTPValidationError | JobOut | Message
     """


    return sync_detailed(
        job_id=job_id,
client=client,

    ).parsed

async def asyncio_detailed(
    job_id: str,
    *,
    client: AuthenticatedClient,

) -> Response[Any | HTTPValidationError | JobOut | Message]:
    """ Cancel Job

     Cancel a queued or running job (its owner's key or an admin key): unstarted batches are dropped,
    a running batch stops at its next sampling round and stores nothing, so the job's grains and counts
    stay as this answer gives them; the running batch counts against the key's queued work until it
    has stopped.

    Args:
        job_id (str): The job's id (a UUID).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | HTTPValidationError | JobOut | Message]
     """


    kwargs = _get_kwargs(
        job_id=job_id,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    job_id: str,
    *,
    client: AuthenticatedClient,

) -> Any | HTTPValidationError | JobOut | Message | None:
    """ Cancel Job

     Cancel a queued or running job (its owner's key or an admin key): unstarted batches are dropped,
    a running batch stops at its next sampling round and stores nothing, so the job's grains and counts
    stay as this answer gives them; the running batch counts against the key's queued work until it
    has stopped.

    Args:
        job_id (str): The job's id (a UUID).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | HTTPValidationError | JobOut | Message
     """


    return (await asyncio_detailed(
        job_id=job_id,
client=client,

    )).parsed
