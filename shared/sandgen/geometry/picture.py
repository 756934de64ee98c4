"""Small pictures of grains: an orthographic view along one fixed oblique direction, as a PNG.

Every grain is drawn the same way, so that pictures side by side compare shapes: the mesh is seen
along VIEW (from above, the front and the right), fitted to the picture by its projected extent (the
picture shows the shape; the card beside it gives the size), its front faces scan-converted into a
z-buffer, Lambert-shaded per vertex (one light from the upper left, interpolated across each face)
in the sand colour, the edges anti-aliased by 2x2 supersampling, the background transparent. numpy
and zlib only.

    picture_png(vertices, faces, size=PICTURE_SIZE) -> PNG bytes (RGBA, size x size)
    render(vertices, faces, size) -> (size, size, 4) uint8 RGBA
    encode_png(rgba) -> PNG bytes

The faces are taken to be wound consistently (counter-clockwise seen from outside, as every stored
grain is); a mesh wound the other way round as a whole is turned (its signed volume is negative).

The cost is bounded whatever the mesh: a mesh that is not a triangle mesh (wrong shapes, faces naming
vertices it lacks, coordinates that are not finite) or that is larger than MAX_VERTICES / MAX_FACES,
or whose front faces would cover the picture more than MAX_OVERDRAW times over (a closed grain covers
it about once), raises MeshNotDrawable before any buffer of its size is made.
"""

from __future__ import annotations

import struct
import threading
import zlib

import numpy as np

#: Bump when the pictures change: their cache keys and ETags carry it.
RENDERER_VERSION = 1
#: Pixels on a side of a grain picture.
PICTURE_SIZE = 112
#: Direction from the grain towards the viewer (orthographic), and the world's up (the picture's up).
VIEW = np.array([0.55, -0.65, 0.52])
WORLD_UP = np.array([0.0, 0.0, 1.0])
#: Light direction in the camera frame (right, up, towards the viewer).
LIGHT = np.array([-0.45, 0.55, 0.70])
AMBIENT, DIFFUSE = 0.28, 0.72
#: Surface colour (sRGB at full light) and the share of the picture's side the grain spans.
COLOUR = np.array([214.0, 178.0, 122.0])
FILL = 0.92
SUPERSAMPLE = 2
#: Bounds on what is drawn (a stored grain has 600 vertices and about 1,200 faces).
MAX_VERTICES = 200_000
MAX_FACES = 400_000
#: Most pixels the front faces may cover, as a multiple of the (supersampled) picture's pixels.
MAX_OVERDRAW = 32
#: Each thread's z-buffer and light buffer, reused (fresh arrays of this size cost page faults each time).
_buffers = threading.local()


class MeshNotDrawable(ValueError):
    """The mesh is not a drawable triangle mesh, or is beyond the bounds on the cost of drawing it."""


def checked_mesh(vertices, faces) -> tuple[np.ndarray, np.ndarray]:
    """(vertices (n, 3) float64, faces (m, 3) int64) of a drawable mesh; MeshNotDrawable otherwise."""
    try:
        v = np.asarray(vertices, dtype=np.float64)
        f = np.asarray(faces)
    except (TypeError, ValueError) as exc:
        raise MeshNotDrawable(f"not numeric arrays: {exc}") from None
    if v.ndim != 2 or v.shape[1] != 3 or len(v) == 0:
        raise MeshNotDrawable(f"vertices of shape {v.shape}, not (n, 3)")
    if f.ndim != 2 or f.shape[1] != 3 or len(f) == 0 or not np.issubdtype(f.dtype, np.integer):
        raise MeshNotDrawable(f"faces of shape {f.shape} and type {f.dtype}, not (m, 3) integers")
    if len(v) > MAX_VERTICES or len(f) > MAX_FACES:
        raise MeshNotDrawable(f"{len(v)} vertices and {len(f)} faces: more than the {MAX_VERTICES} and "
                              f"{MAX_FACES} a picture is drawn from")
    if f.min() < 0 or f.max() >= len(v):
        raise MeshNotDrawable(f"faces name vertices {f.min()}..{f.max()} of {len(v)}")
    if not np.isfinite(v).all() or not np.isfinite(v.max(axis=0) - v.min(axis=0)).all():
        raise MeshNotDrawable("vertex coordinates that are not finite, or an extent that is not")
    return v, f.astype(np.int64, copy=False)


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def camera() -> np.ndarray:
    """Rows right, up, towards the viewer: world -> camera coordinates."""
    back = _unit(VIEW)
    right = _unit(np.cross(WORLD_UP, back))
    return np.stack([right, np.cross(back, right), back])


def vertex_shades(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Lambert intensity per vertex (camera-frame vertices, faces wound outward) from the
    area-weighted normals of the faces around it."""
    tri = vertices[faces]
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    flat = faces.ravel()
    acc = np.stack([np.bincount(flat, np.repeat(normals[:, k], 3), minlength=len(vertices)) for k in range(3)],
                   axis=1)
    length = np.linalg.norm(acc, axis=1)
    length[length == 0] = 1.0
    return AMBIENT + DIFFUSE * np.clip(acc @ _unit(LIGHT) / length, 0.0, None)


def _buffers_of(n: int) -> tuple[np.ndarray, np.ndarray]:
    """This thread's (z, light) buffers of n * n float32, z at -inf, light at 0."""
    z, light = getattr(_buffers, "arrays", (None, None))
    if z is None or len(z) != n * n:
        z, light = np.empty(n * n, dtype=np.float32), np.empty(n * n, dtype=np.float32)
        _buffers.arrays = (z, light)
    z.fill(-np.inf)
    light.fill(0.0)
    return z, light


def _bound(work: int, n: int, what: str) -> None:
    if work > MAX_OVERDRAW * n * n:
        raise MeshNotDrawable(f"{work} {what}: the front faces cover the picture more than {MAX_OVERDRAW} "
                              "times over")


def _rasterise(xy: np.ndarray, depth: np.ndarray, shade: np.ndarray, faces: np.ndarray, n: int):
    """Scan-convert the front faces into an n x n z-buffer (pixel units, x right, y down; pixel (i, j)
    has its centre at (i + 0.5, j + 0.5) and belongs to a face when the centre lies inside it).

    Returns (z, light): (n*n,) float32 buffers of this thread (valid until its next call) with the
    depth (-inf where nothing is drawn) and the intensity in [0, 1] of the nearest surface per pixel.
    """
    x, y = xy[faces, 0], xy[faces, 1]
    # twice the signed area; y points down, so a face wound counter-clockwise seen from the viewer is < 0
    area = (x[:, 1] - x[:, 0]) * (y[:, 2] - y[:, 0]) - (x[:, 2] - x[:, 0]) * (y[:, 1] - y[:, 0])
    front = faces[area < -1e-6]  # a face of no area in pixels covers no pixel centre
    order = np.argsort(xy[front, 1], axis=1)  # each face's corners top to bottom
    f = np.take_along_axis(front, order, axis=1)
    X, Y, d, s = xy[f, 0], xy[f, 1], depth[f], shade[f]
    ex1, ey1, ex2, ey2 = X[:, 1] - X[:, 0], Y[:, 1] - Y[:, 0], X[:, 2] - X[:, 0], Y[:, 2] - Y[:, 0]
    inv = 1.0 / (ex1 * ey2 - ex2 * ey1)  # non-zero: the face has an area

    def gradient(q):  # d q / d x and d q / d y across the face, for depth and for shade
        q1, q2 = q[:, 1] - q[:, 0], q[:, 2] - q[:, 0]
        return (q1 * ey2 - q2 * ey1) * inv, (q2 * ex1 - q1 * ex2) * inv

    (dgx, dgy), (sgx, sgy) = gradient(d), gradient(s)
    first_row = np.clip(np.ceil(Y[:, 0] - 0.5), 0, n).astype(np.int32)
    last_row = np.clip(np.floor(Y[:, 2] - 0.5), -1, n - 1).astype(np.int32)
    rows = np.maximum(last_row - first_row + 1, 0)
    _bound(int(rows.sum()), n, "face rows")
    t = np.repeat(np.arange(len(f), dtype=np.int32), rows)  # one span per face and row
    row = np.arange(len(t), dtype=np.int32) - np.repeat(np.cumsum(rows, dtype=np.int32) - rows - first_row, rows)
    yc = row + 0.5
    with np.errstate(divide="ignore", invalid="ignore"):
        long_slope = ex2 / ey2
        top_slope = np.where(ey1 > 0, ex1 / ey1, 0.0)
        bottom_slope = np.where(Y[:, 2] > Y[:, 1], (X[:, 2] - X[:, 1]) / (Y[:, 2] - Y[:, 1]), 0.0)
    xa = X[t, 0] + (yc - Y[t, 0]) * long_slope[t]
    xb = np.where(yc >= Y[t, 1], X[t, 1] + (yc - Y[t, 1]) * bottom_slope[t], X[t, 0] + (yc - Y[t, 0]) * top_slope[t])
    c0 = np.clip(np.ceil(np.minimum(xa, xb) - 0.5), 0, n).astype(np.int32)
    c1 = np.clip(np.floor(np.maximum(xa, xb) - 0.5), -1, n - 1).astype(np.int32)
    count = np.maximum(c1 - c0 + 1, 0)
    _bound(int(count.sum()), n, "covered pixels")
    span = np.repeat(np.arange(len(t), dtype=np.int32), count)
    local = np.arange(len(span), dtype=np.int32) - np.repeat(np.cumsum(count, dtype=np.int32) - count, count)
    pix = np.repeat(row * n + c0, count) + local
    # each value at the span's first pixel, from the face's first corner (no cancellation), then along the row
    ox, oy = c0 + 0.5 - X[t, 0], yc - Y[t, 0]
    start_d = (d[t, 0] + dgx[t] * ox + dgy[t] * oy).astype(np.float32)
    start_s = (s[t, 0] + sgx[t] * ox + sgy[t] * oy).astype(np.float32)
    step_d, step_s = dgx.astype(np.float32)[t], sgx.astype(np.float32)[t]  # along a row, per span
    along = local.astype(np.float32)  # (int32 times float32 would be float64)
    dep = start_d[span] + step_d[span] * along
    sha = start_s[span] + step_s[span] * along
    z, light = _buffers_of(n)
    np.maximum.at(z, pix, dep)
    nearest = dep >= z[pix]
    light[pix[nearest]] = np.clip(sha[nearest], 0.0, 1.0)
    return z, light


def render(vertices: np.ndarray, faces: np.ndarray, size: int = PICTURE_SIZE) -> np.ndarray:
    """The grain's picture as a (size, size, 4) uint8 RGBA array (transparent background).

    Raises MeshNotDrawable for a mesh that is not drawn (checked_mesh, MAX_OVERDRAW)."""
    v, f = checked_mesh(vertices, faces)
    v = v @ camera().T
    tri = v[f]
    if np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() < 0:  # wound inward
        f = f[:, ::-1]
    n = size * SUPERSAMPLE
    lo, hi = v[:, :2].min(axis=0), v[:, :2].max(axis=0)
    scale = FILL * n / (float((hi - lo).max()) or 1.0)
    centre = (lo + hi) / 2
    xy = np.empty((len(v), 2))
    xy[:, 0] = (v[:, 0] - centre[0]) * scale + n / 2
    xy[:, 1] = n / 2 - (v[:, 1] - centre[1]) * scale
    z, light = _rasterise(xy, v[:, 2], vertex_shades(v, f), f, n)
    s = SUPERSAMPLE
    covered = (z > -np.inf).reshape(n, n).view(np.uint8)
    light = light.reshape(n, n)
    hits = np.zeros((size, size), dtype=np.float32)
    total = np.zeros((size, size), dtype=np.float32)
    for i in range(s):  # sum each s x s block
        for j in range(s):
            hits += covered[i::s, j::s]
            total += light[i::s, j::s]
    mean = np.divide(total, hits, out=np.zeros_like(total), where=hits > 0)
    rgba = np.empty((size, size, 4), dtype=np.uint8)
    rgba[..., :3] = np.rint(mean[..., None] * COLOUR.astype(np.float32)).astype(np.uint8)
    rgba[..., 3] = np.rint(hits * (255.0 / (s * s))).astype(np.uint8)
    return rgba


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def encode_png(rgba: np.ndarray, level: int = 6) -> bytes:
    """An (h, w, 4) uint8 array as an 8-bit RGBA PNG, every row with the Up filter."""
    h, w, _ = rgba.shape
    rows = np.ascontiguousarray(rgba, dtype=np.uint8).reshape(h, w * 4)
    up = rows.copy()
    up[1:] -= rows[:-1]  # uint8 arithmetic wraps modulo 256, as the filter is defined
    raw = np.concatenate([np.full((h, 1), 2, dtype=np.uint8), up], axis=1).tobytes()
    header = struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0)  # 8 bits, RGBA, deflate, adaptive filters, no interlace
    return (b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", header) + _chunk(b"IDAT", zlib.compress(raw, level))
            + _chunk(b"IEND", b""))


def picture_png(vertices: np.ndarray, faces: np.ndarray, size: int = PICTURE_SIZE) -> bytes:
    """The grain's picture as PNG bytes (render, then encode_png)."""
    return encode_png(render(vertices, faces, size))
