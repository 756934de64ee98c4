"""GET /grains/{id}/picture.png: the grain's picture, rendered once and cached, with ETag and Cache-Control."""

import io

import numpy as np
from PIL import Image

from sandgen.catalog import queries
from sandgen.catalog.db import session_scope
from sandgen.catalog.pictures import picture_path, pictures_dir
from sandgen.catalog.storage import decode_mesh
from sandgen.geometry.picture import PICTURE_SIZE, picture_png


def first_ids(client, n=3):
    return [g["id"] for g in client.get("/grains", params={"limit": n}).json()["items"]]


def test_the_picture_is_the_stored_mesh_rendered_and_is_cached(client, api_catalog):
    settings = api_catalog[0]
    grain_id = first_ids(client, 1)[0]
    cached = picture_path(pictures_dir(settings.sandgen_data_dir), grain_id)
    assert not cached.exists()
    r = client.get(f"/grains/{grain_id}/picture.png")
    assert r.status_code == 200 and r.headers["content-type"] == "image/png"
    image = Image.open(io.BytesIO(r.content))
    assert image.size == (PICTURE_SIZE, PICTURE_SIZE) and image.mode == "RGBA"
    alpha = np.asarray(image)[..., 3]
    assert alpha[0, 0] == 0 and 0.2 < (alpha > 0).mean() < 0.8  # the grain on a transparent ground
    with session_scope(settings) as s:
        grain = queries.get_grain(s, grain_id, with_mesh=True)
        assert r.content == picture_png(*decode_mesh(grain.mesh))
    assert cached.read_bytes() == r.content  # stored once rendered
    cached.write_bytes(b"\x89PNG cached")  # and the cache is what is served from then on
    assert client.get(f"/grains/{grain_id}/picture.png").content == b"\x89PNG cached"
    cached.unlink()


def test_etag_and_cache_control_let_a_browser_keep_it(client):
    grain_id = first_ids(client, 1)[0]
    r = client.get(f"/grains/{grain_id}/picture.png")
    etag = r.headers["etag"]
    assert etag.startswith('"') and grain_id in etag
    assert r.headers["cache-control"] == "public, max-age=86400"
    again = client.get(f"/grains/{grain_id}/picture.png", headers={"If-None-Match": etag})
    assert again.status_code == 304 and again.content == b"" and again.headers["etag"] == etag
    assert client.get(f"/grains/{grain_id}/picture.png", headers={"If-None-Match": '"other"'}).status_code == 200
    # pictures of different grains differ, each with its own tag
    ids = first_ids(client, 3)
    shots = [client.get(f"/grains/{i}/picture.png") for i in ids]
    assert len({s.content for s in shots}) == len({s.headers["etag"] for s in shots}) == 3


def test_an_unknown_grain_has_no_picture(client):
    missing = "00000000-0000-4000-8000-000000000000"
    for path in (f"/grains/{missing}/picture.png", "/grains/not-a-grain/picture.png"):
        r = client.get(path)
        assert r.status_code == 404 and r.json() == {"detail": "no grain with this id"}
    assert client.get(f"/grains/{missing}/picture.png", headers={"If-None-Match": "*"}).status_code == 404


def test_the_picture_is_in_the_openapi_document(client):
    op = client.get("/openapi.json").json()["paths"]["/grains/{grain_id}/picture.png"]["get"]
    assert op["operationId"] == "get_grain_picture" and "image/png" in op["responses"]["200"]["content"]
    assert {"304", "404", "410", "422"} <= set(op["responses"])


def add_reference(settings, target: str) -> str:
    """A grain whose stored mesh is a reference to grain `target` (as bench catalogs share meshes)."""
    from sandgen.catalog.models import Grain, new_id
    from sandgen.catalog.storage import mesh_reference

    grain_id = new_id()
    with session_scope(settings) as s:
        s.add(Grain(id=grain_id, model_version="bench", batch_index=0, sample_index=0, seed=0, d=0.2, c=0.5, f=0.3,
                    e=0.2, volume=0.001, area=0.1, watertight=True, n_vertices=600, mesh=mesh_reference(target)))
    return grain_id


def test_a_mesh_reference_draws_its_grains_mesh_and_a_lost_one_is_a_410(client, api_catalog):
    from sandgen.catalog.models import new_id

    settings = api_catalog[0]
    source = first_ids(client, 1)[0]
    shared = add_reference(settings, source)
    assert client.get(f"/grains/{shared}/picture.png").content == client.get(f"/grains/{source}/picture.png").content
    r = client.get(f"/grains/{add_reference(settings, new_id())}/picture.png")
    assert r.status_code == 410 and "no stored mesh" in r.json()["detail"]


def add_grain(settings, mesh: bytes) -> str:
    """A grain whose stored mesh bytes are `mesh`."""
    from sandgen.catalog.models import Grain, new_id

    grain_id = new_id()
    with session_scope(settings) as s:
        s.add(Grain(id=grain_id, model_version="damaged", batch_index=0, sample_index=0, seed=0, d=0.2, c=0.5,
                    f=0.3, e=0.2, volume=0.001, area=0.1, watertight=True, n_vertices=600, mesh=mesh))
    return grain_id


def test_a_damaged_or_empty_stored_mesh_is_a_clear_error_not_a_500(client, api_catalog):
    import zlib

    from sandgen.catalog.storage import encode_mesh
    from sandgen.data.synth import synth_grains

    settings = api_catalog[0]
    verts, faces = synth_grains(1, seed=2)
    template = encode_mesh(verts[0], faces)
    bad_faces = faces.copy()
    bad_faces[0, 0] = 10_000  # a face naming a vertex the mesh lacks
    damaged = {
        "truncated": template[:40],
        "not zlib": b"\x00\x01 no mesh here",
        "not a PLY": zlib.compress(b"ply\nformat nonsense\n"),
        "a face beyond the vertices": encode_mesh(verts[0], bad_faces),
    }
    for what, blob in damaged.items():
        grain_id = add_grain(settings, blob)
        r = client.get(f"/grains/{grain_id}/picture.png")
        assert r.status_code == 422, (what, r.status_code, r.text)
        assert r.json()["detail"].startswith(f"grain {grain_id}: its stored mesh cannot be drawn: "), what
        assert not picture_path(pictures_dir(settings.sandgen_data_dir), grain_id).exists()  # nothing cached
    r = client.get(f"/grains/{add_grain(settings, b'')}/picture.png")
    assert r.status_code == 410 and "no stored mesh" in r.json()["detail"]


def test_a_damaged_or_empty_stored_mesh_is_no_500_on_the_mesh_route_either(client, api_catalog):
    from sandgen.catalog.storage import encode_mesh
    from sandgen.data.synth import synth_grains

    settings = api_catalog[0]
    verts, faces = synth_grains(1, seed=2)
    bad_faces = faces.copy()
    bad_faces[0, 0] = 10_000
    for what, blob in {"truncated": encode_mesh(verts[0], faces)[:40], "not zlib": b"\x00\x01 no mesh here",
                       "a face beyond the vertices": encode_mesh(verts[0], bad_faces)}.items():
        grain_id = add_grain(settings, blob)
        for fmt in ("stl", "ply", "obj"):
            r = client.get(f"/grains/{grain_id}/mesh", params={"format": fmt})
            assert r.status_code == 422, (what, fmt, r.status_code, r.text)
            assert r.json()["detail"].startswith(f"grain {grain_id}: its stored mesh is damaged: "), what
    r = client.get(f"/grains/{add_grain(settings, b'')}/mesh")
    assert r.status_code == 410 and "no stored mesh" in r.json()["detail"]


def test_concurrent_first_requests_render_the_picture_once(client, api_catalog, caplog):
    import logging
    import threading

    settings = api_catalog[0]
    grain_id = first_ids(client, 8)[-1]
    cached = picture_path(pictures_dir(settings.sandgen_data_dir), grain_id)
    cached.unlink(missing_ok=True)
    caplog.set_level(logging.INFO, logger="sandgen.catalog.pictures")
    start = threading.Barrier(8)
    answers = [None] * 8

    def ask(i):
        start.wait()
        answers[i] = client.get(f"/grains/{grain_id}/picture.png")

    threads = [threading.Thread(target=ask, args=(i,)) for i in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(a.status_code == 200 for a in answers)
    assert len({a.content for a in answers}) == 1 and answers[0].content == cached.read_bytes()
    rendered = [r for r in caplog.records if r.getMessage().startswith(f"grain picture {grain_id} rendered")]
    assert len(rendered) == 1, [r.getMessage() for r in rendered]
    assert sorted(p.name for p in cached.parent.iterdir() if grain_id in p.name) == [cached.name]  # no temporary left


def _store_many(args):
    from sandgen.catalog.pictures import store_picture

    root, grain_id, payload, times = args
    return all(store_picture(root, grain_id, payload) for _ in range(times))


def test_processes_writing_one_picture_at_once_leave_one_whole_copy(tmp_path):
    """As API processes sharing a data folder do: each write is whole (renamed into place), so a reader
    sees one writer's picture or the other's, never a mix or a part."""
    import multiprocessing

    from sandgen.catalog.pictures import cached_picture

    grain_id = "0123abcd-0000-4000-8000-000000000000"
    payloads = [bytes([k]) * 200_000 for k in (1, 2)]
    seen = set()
    with multiprocessing.get_context("fork").Pool(2) as pool:
        done = pool.map_async(_store_many, [(tmp_path, grain_id, p, 40) for p in payloads])
        while not done.ready():
            got = cached_picture(tmp_path, grain_id)
            if got is not None:
                seen.add(got)
        assert done.get() == [True, True]
    assert seen <= set(payloads) and seen
    assert cached_picture(tmp_path, grain_id) in payloads
    assert [p.name for p in picture_path(tmp_path, grain_id).parent.iterdir()] == [f"{grain_id}.png"]
