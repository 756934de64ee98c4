"""Grain pictures (sandgen.geometry.picture): a valid PNG, the silhouette of the projection, the shading
and the cost."""

import io
import struct
import time
import zlib

import numpy as np
import pytest
from PIL import Image

from sandgen.data.synth import synth_grains
from sandgen.geometry import picture
from sandgen.geometry.template import sphere_template


def decode(png: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(png)))


def test_the_png_is_valid_and_decodes_to_the_rendered_pixels():
    verts, faces = synth_grains(3, seed=1)
    for v in verts:
        rgba = picture.render(v, faces)
        png = picture.encode_png(rgba)
        assert png[:8] == b"\x89PNG\r\n\x1a\n"
        image = Image.open(io.BytesIO(png))
        assert image.mode == "RGBA" and image.size == (picture.PICTURE_SIZE, picture.PICTURE_SIZE)
        np.testing.assert_array_equal(np.asarray(image), rgba)
        assert len(png) < 12_000  # a small picture: what 48 cards load at once
    odd = np.random.default_rng(0).integers(0, 256, (5, 7, 4), dtype=np.uint8)  # any size, any pixel value
    np.testing.assert_array_equal(decode(picture.encode_png(odd)), odd)
    assert [kind for kind, _ in chunks(picture.encode_png(odd))] == [b"IHDR", b"IDAT", b"IEND"]


def chunks(png: bytes) -> list[tuple[bytes, bytes]]:
    """The chunks of a PNG, each CRC checked."""
    out, at = [], 8
    while at < len(png):
        (length,) = struct.unpack(">I", png[at:at + 4])
        kind, data = png[at + 4:at + 8], png[at + 8:at + 8 + length]
        assert struct.unpack(">I", png[at + 8 + length:at + 12 + length])[0] == zlib.crc32(kind + data)
        out.append((kind, data))
        at += 12 + length
    return out


def test_a_sphere_is_a_centred_disc_lit_from_the_upper_left():
    t = sphere_template(600)
    size = 96
    rgba = picture.render(t.directions, t.faces, size)
    alpha = rgba[..., 3] / 255.0
    # the disc's area: pi r^2 with r = FILL * size / 2 (the polyhedron is inscribed: a little less)
    expected = np.pi * (picture.FILL * size / 2) ** 2
    assert 0.95 * expected < alpha.sum() < 1.01 * expected
    ys, xs = np.indices(alpha.shape) + 0.5
    centre = np.array([(xs * alpha).sum(), (ys * alpha).sum()]) / alpha.sum()
    np.testing.assert_allclose(centre, [size / 2, size / 2], atol=0.5)
    assert alpha[0, 0] == alpha[-1, -1] == 0 and rgba[size // 2, size // 2, 3] == 255
    grey = rgba[..., :3].astype(float).mean(axis=2)
    q = size // 4
    upper_left, lower_right = grey[q + 4, q + 4], grey[size - q - 4, size - q - 4]
    assert upper_left > lower_right + 40
    # the colour is the sand colour scaled by the light
    lit = rgba[q + 4, q + 4, :3].astype(float)
    np.testing.assert_allclose(lit / lit.max(), picture.COLOUR / picture.COLOUR.max(), atol=0.02)


def test_the_shading_is_smooth_inside_the_silhouette():
    """No pixel inside a grain is left unlit or lit by a face behind it: neighbours differ by little."""
    verts, faces = synth_grains(4, seed=6)
    assert np.array_equal(faces, sphere_template(600).faces)  # the stand-in's grains are template grains
    for v in [*verts, sphere_template(600).directions]:
        rgba = picture.render(v, faces).astype(float)
        opaque = rgba[..., 3] == 255
        grey = rgba[..., :3].mean(axis=2)
        both = opaque[:, 1:] & opaque[:, :-1]
        steps = np.abs(np.diff(grey, axis=1))[both]
        assert np.percentile(steps, 99) < 25 and steps.max() < 60, (np.percentile(steps, 99), steps.max())
        assert grey[opaque].min() >= picture.AMBIENT * picture.COLOUR.mean() - 1


def test_the_picture_is_the_projection_along_the_view():
    """An elongated grain lying across the picture plane is drawn long; along the view it is drawn round."""
    t = sphere_template(600)
    cam = picture.camera()
    right, view = cam[0], cam[2]
    stretch = lambda axis: t.directions + 2.0 * np.outer(t.directions @ axis, axis)  # noqa: E731
    across = picture.render(stretch(right), t.faces)[..., 3] > 127
    along = picture.render(stretch(view), t.faces)[..., 3] > 127
    width = lambda mask, ax: np.ptp(np.nonzero(mask.any(axis=ax))[0]) + 1  # noqa: E731
    assert width(across, 0) > 2.5 * width(across, 1)  # three times longer than wide, fitted to the picture
    assert abs(width(along, 0) - width(along, 1)) <= 2


def test_the_winding_of_the_faces_as_a_whole_does_not_matter_and_the_scale_does_not_either():
    verts, faces = synth_grains(1, seed=4)
    v = verts[0]
    a = picture.render(v, faces)
    np.testing.assert_array_equal(picture.render(v, faces[:, ::-1]), a)
    b = picture.render(3.0 * v + 1.0, faces)
    assert np.abs(b.astype(int) - a.astype(int)).max() <= 2


def test_rendering_a_600_vertex_grain_takes_milliseconds():
    verts, faces = synth_grains(6, seed=2)
    picture.picture_png(verts[0], faces)
    times = []
    for v in verts:
        t0 = time.perf_counter()
        picture.picture_png(v, faces)
        times.append(time.perf_counter() - t0)
    assert np.median(times) < 0.1, times  # about 10 ms on this shared 2-core machine; a loose bound


@pytest.mark.parametrize("n", [0, 1])
def test_a_degenerate_mesh_gives_an_empty_picture(n):
    v = np.zeros((3, 3)) if n == 0 else np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0]], dtype=float)
    rgba = picture.render(v, np.array([[0, 1, 2]]))
    assert rgba.shape == (picture.PICTURE_SIZE, picture.PICTURE_SIZE, 4) and not rgba[..., 3].any()


@pytest.mark.parametrize("what, vertices, faces", [
    ("faces beyond the vertices", np.eye(3), np.array([[0, 1, 3]])),
    ("negative face index", np.eye(3), np.array([[0, 1, -1]])),
    ("vertices not (n, 3)", np.zeros((3, 2)), np.array([[0, 1, 2]])),
    ("faces not integers", np.eye(3), np.array([[0.0, 1.0, 2.0]])),
    ("no faces", np.eye(3), np.zeros((0, 3), dtype=int)),
    ("a vertex not finite", np.array([[0, 0, 0], [1, 0, 0], [0, np.nan, 0]]), np.array([[0, 1, 2]])),
    ("an extent not finite", np.array([[-1e308, 0, 0], [1e308, 0, 0], [0, 1, 0]]), np.array([[0, 1, 2]])),
    ("too many faces", np.eye(3), np.zeros((picture.MAX_FACES + 1, 3), dtype=int)),
])
def test_a_mesh_that_is_not_drawable_is_refused(what, vertices, faces):
    with pytest.raises(picture.MeshNotDrawable):
        picture.render(vertices, faces)


def test_front_faces_covering_the_picture_many_times_over_are_refused_quickly():
    """Thousands of large overlapping triangles: refused from their row and pixel counts, before the
    buffers of their fragments are made."""
    rng = np.random.default_rng(0)
    v = rng.normal(size=(30_000, 3))
    f = np.arange(30_000).reshape(-1, 3)
    t0 = time.perf_counter()
    with pytest.raises(picture.MeshNotDrawable, match="times over"):
        picture.render(v, f)
    assert time.perf_counter() - t0 < 1.0
    picture.render(v[:300], f[:100])  # a hundred of them are drawn
