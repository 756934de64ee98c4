from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.generate_request import GenerateRequest
from ...models.job_out import JobOut
from ...models.message import Message
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    *,
    body: GenerateRequest,
    idempotency_key: None | str | Unset = UNSET,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(idempotency_key, Unset):
        headers["Idempotency-Key"] = idempotency_key



    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/grains:generate",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Any | JobOut | Message | None:
    if response.status_code == 202:
        response_202 = JobOut.from_dict(response.json())



        return response_202

    if response.status_code == 401:
        response_401 = Message.from_dict(response.json())



        return response_401

    if response.status_code == 403:
        response_403 = Message.from_dict(response.json())



        return response_403

    if response.status_code == 413:
        response_413 = Message.from_dict(response.json())



        return response_413

    if response.status_code == 422:
        response_422 = cast(Any, None)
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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Any | JobOut | Message]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: GenerateRequest,
    idempotency_key: None | str | Unset = UNSET,

) -> Response[Any | JobOut | Message]:
    """ Generate

     Queue a generation job of `n` grains (202); poll the returned job URL. With a box (any D, C/F/E or
    convexity bound) the job is targeted: every grain it stores lies in the box, and the job reports its
    attempts, hits and yield. With an `Idempotency-Key`, the same request sent again gets the first
    answer and makes no second job.

    Args:
        idempotency_key (None | str | Unset): Any 1 to 255 visible ASCII characters: a request
            sent again with the same key (and the same body) within 24 h gets the first answer and
            makes no new job; another body gets a 422.
        body (GenerateRequest): Ask for n new grains of a model; they are generated, meshed,
            measured and catalogued.

            With any bound of the box (D, C/F/E, convexity: the filter of `GET /grains`, the C/F/E
            region as
            c_/f_/e_ bounds or the compact `cfe`), the job is targeted: a conditional model aims every
            batch at
            the box and keeps only the grains inside it, up to 20 attempts per grain wanted.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | JobOut | Message]
     """


    kwargs = _get_kwargs(
        body=body,
idempotency_key=idempotency_key,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    *,
    client: AuthenticatedClient,
    body: GenerateRequest,
    idempotency_key: None | str | Unset = UNSET,

) -> Any | JobOut | Message | None:
    """ Generate

     Queue a generation job of `n` grains (202); poll the returned job URL. With a box (any D, C/F/E or
    convexity bound) the job is targeted: every grain it stores lies in the box, and the job reports its
    attempts, hits and yield. With an `Idempotency-Key`, the same request sent again gets the first
    answer and makes no second job.

    Args:
        idempotency_key (None | str | Unset): Any 1 to 255 visible ASCII characters: a request
            sent again with the same key (and the same body) within 24 h gets the first answer and
            makes no new job; another body gets a 422.
        body (GenerateRequest): Ask for n new grains of a model; they are generated, meshed,
            measured and catalogued.

            With any bound of the box (D, C/F/E, convexity: the filter of `GET /grains`, the C/F/E
            region as
            c_/f_/e_ bounds or the compact `cfe`), the job is targeted: a conditional model aims every
            batch at
            the box and keeps only the grains inside it, up to 20 attempts per grain wanted.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | JobOut | Message
     """


    return sync_detailed(
        client=client,
body=body,
idempotency_key=idempotency_key,

    ).parsed

async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: GenerateRequest,
    idempotency_key: None | str | Unset = UNSET,

) -> Response[Any | JobOut | Message]:
    """ Generate

     Queue a generation job of `n` grains (202); poll the returned job URL. With a box (any D, C/F/E or
    convexity bound) the job is targeted: every grain it stores lies in the box, and the job reports its
    attempts, hits and yield. With an `Idempotency-Key`, the same request sent again gets the first
    answer and makes no second job.

    Args:
        idempotency_key (None | str | Unset): Any 1 to 255 visible ASCII characters: a request
            sent again with the same key (and the same body) within 24 h gets the first answer and
            makes no new job; another body gets a 422.
        body (GenerateRequest): Ask for n new grains of a model; they are generated, meshed,
            measured and catalogued.

            With any bound of the box (D, C/F/E, convexity: the filter of `GET /grains`, the C/F/E
            region as
            c_/f_/e_ bounds or the compact `cfe`), the job is targeted: a conditional model aims every
            batch at
            the box and keeps only the grains inside it, up to 20 attempts per grain wanted.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | JobOut | Message]
     """


    kwargs = _get_kwargs(
        body=body,
idempotency_key=idempotency_key,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    *,
    client: AuthenticatedClient,
    body: GenerateRequest,
    idempotency_key: None | str | Unset = UNSET,

) -> Any | JobOut | Message | None:
    """ Generate

     Queue a generation job of `n` grains (202); poll the returned job URL. With a box (any D, C/F/E or
    convexity bound) the job is targeted: every grain it stores lies in the box, and the job reports its
    attempts, hits and yield. With an `Idempotency-Key`, the same request sent again gets the first
    answer and makes no second job.

    Args:
        idempotency_key (None | str | Unset): Any 1 to 255 visible ASCII characters: a request
            sent again with the same key (and the same body) within 24 h gets the first answer and
            makes no new job; another body gets a 422.
        body (GenerateRequest): Ask for n new grains of a model; they are generated, meshed,
            measured and catalogued.

            With any bound of the box (D, C/F/E, convexity: the filter of `GET /grains`, the C/F/E
            region as
            c_/f_/e_ bounds or the compact `cfe`), the job is targeted: a conditional model aims every
            batch at
            the box and keeps only the grains inside it, up to 20 attempts per grain wanted.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | JobOut | Message
     """


    return (await asyncio_detailed(
        client=client,
body=body,
idempotency_key=idempotency_key,

    )).parsed
