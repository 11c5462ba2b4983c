"""The fast paths of ``preprocess`` give the straightforward paths' results: per-video depth
lifting, streamed depth stacks, background decoding, and the segmenter's lookup tables."""

from __future__ import annotations

import threading
import zipfile

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gstl.cli import main
from gstl.errors import GstlError
from gstl.resources import data_dir
from gstl.video.camera import read_camera
from gstl.video.detect import Segmenter, segment_reference
from gstl.video.io import DepthSource, prefetch
from gstl.video.lift import MaskLifter, lift_mask
from gstl.video.profile import profile_from_dict, read_profile

DIR = data_dir() / "table_setting"
CAMERA = read_camera(DIR / "camera.json")  # 640x480
PROFILE = read_profile(DIR / "profile.json")


@pytest.fixture(scope="module")
def depth() -> np.ndarray:
    """Five frames of demo 1's depth (320x240, half the colour size)."""
    frames = []
    for image in DepthSource(DIR / "demo1_depth.npz"):
        frames.append(image)
        if len(frames) == 5:
            break
    return np.stack(frames)


# --- depth lifting ------------------------------------------------------------------------------

def _reference_lift(mask, x, y, scale, depth_image, camera, percentiles, jump):
    """Every kept pixel back-projected on its own, percentiles by sorting."""
    import cv2

    h, w = mask.shape
    step = camera.width // depth_image.shape[1]
    cols = np.clip(((np.arange(w) + x + 0.5) / scale).astype(int), 0, camera.width - 1)
    rows = np.clip(((np.arange(h) + y + 0.5) / scale).astype(int), 0, camera.height - 1)
    d = depth_image[np.minimum(rows // step, depth_image.shape[0] - 1)[:, None],
                    np.minimum(cols // step, depth_image.shape[1] - 1)[None, :]]
    d = d.astype(np.float32) * np.float32(camera.depth_scale)
    valid = mask & (d > 0)
    if valid.sum() < 5:
        return None
    k = np.ones((3, 3), np.uint8)
    lo = cv2.erode(np.where(valid, d, np.inf).astype(np.float32), k,
                   borderType=cv2.BORDER_CONSTANT, borderValue=float("inf"))
    hi = cv2.dilate(np.where(valid, d, 0).astype(np.float32), k,
                    borderType=cv2.BORDER_CONSTANT, borderValue=0.0)
    keep = valid & (d <= lo + np.float32(jump)) & (d >= hi - np.float32(jump))
    if keep.sum() < 5:
        keep = valid
    r, c = np.nonzero(keep)
    points = camera.backproject(cols[c], rows[r], d[r, c].astype(float))
    n = len(points)
    ranks = [min(max(round(p / 100 * (n - 1)), 0), n - 1) for p in percentiles]
    ordered = np.sort(points, axis=0)
    return np.array([ordered[i, a] for a in range(3) for i in ranks])


@settings(max_examples=25, deadline=None)
@given(data=st.data(), frame=st.integers(0, 4), factor=st.sampled_from([1, 2]))
def test_mask_lifter_is_lift_mask(depth, data, frame, factor):
    """Also with depth at the colour size (factor 2), where depth pixels are gathered."""
    image = depth[frame]
    if factor == 2:
        image = np.repeat(np.repeat(image, 2, axis=0), 2, axis=1)
    scale = 0.5
    lifter = MaskLifter(CAMERA, scale, (320, 240), image.shape[::-1], (0.5, 99.5), 0.012)
    lifter.frame(image)
    x, y = data.draw(st.integers(0, 300)), data.draw(st.integers(0, 220))
    w, h = data.draw(st.integers(1, 320 - x)), data.draw(st.integers(1, 240 - y))
    seed = data.draw(st.integers(0, 2**32 - 1))
    mask = np.random.default_rng(seed).random((h, w)) < data.draw(st.floats(0.05, 1.0))
    fast = lifter(mask, x, y)
    one = lift_mask(mask, x, y, scale, image, CAMERA, (0.5, 99.5), 0.012)
    reference = _reference_lift(mask, x, y, scale, image, CAMERA, (0.5, 99.5), 0.012)
    surface = lifter.surface(mask, x, y)
    one_surface = lift_mask(mask, x, y, scale, image, CAMERA, (0.5, 99.5), 0.012, "surface")
    assert (surface is None) == (one_surface is None)
    if surface is not None:
        assert np.array_equal(surface.box, one_surface)
    if reference is None:
        assert fast is None and one is None
        return
    assert np.array_equal(fast, one)
    assert np.allclose(fast, reference, rtol=0, atol=1e-12)  # float noise of the ray table


# --- streamed depth stacks ----------------------------------------------------------------------

@pytest.mark.parametrize("layout", ["depth", "depth-compressed", "delta", "npy"])
def test_depth_layouts_stream_the_same_frames(depth, tmp_path, layout):
    path = tmp_path / ("d.npy" if layout == "npy" else "d.npz")
    if layout == "npy":
        np.save(path, depth)
    elif layout == "depth":
        np.savez(path, depth=depth)
    elif layout == "depth-compressed":
        np.savez_compressed(path, depth=depth)
    else:
        np.savez_compressed(path, depth_first=depth[0],
                            depth_delta=np.diff(depth, axis=0).astype(np.uint16))
    source = DepthSource(path)
    assert (len(source), source.height, source.width) == depth.shape
    frames = list(source)
    assert np.array_equal(np.stack(frames), depth)
    assert np.array_equal(np.stack(list(source)), depth)  # iterates again


@pytest.mark.parametrize("layout", ["png8", "png8-one-frame", "npy-float-metres", "npz-int32"])
def test_depth_that_is_not_16_bit_is_refused(depth, tmp_path, layout):
    """Depth is cast to uint16: an 8-bit PNG folder (a visualisation export) was read as
    millimetres, every box 65-92 cm off with exit 0; floats in metres became 0 and 1."""
    import cv2

    if layout.startswith("png8"):
        path = tmp_path / "d"
        path.mkdir()
        for k, image in enumerate(depth, 1):
            eight = layout == "png8" or k == 3
            cv2.imwrite(str(path / f"depth_{k}.png"),
                        (image // 8).clip(0, 255).astype(np.uint8) if eight else image)
    elif layout == "npy-float-metres":
        path = tmp_path / "d.npy"
        np.save(path, depth.astype(np.float32) / 1000)
    else:
        path = tmp_path / "d.npz"
        np.savez(path, depth=depth.astype(np.int32))
    with pytest.raises(GstlError, match="16-bit") as error:
        list(DepthSource(path))
    if layout == "png8-one-frame":
        assert error.value.frame == 3 and "depth_3.png" in str(error.value)


def test_damaged_depth_names_file_and_frame(depth, tmp_path, capsys):
    path = tmp_path / "d.npz"
    np.savez_compressed(path, depth=depth)
    with zipfile.ZipFile(path) as archive:
        info = archive.getinfo("depth.npy")
    data = bytearray(path.read_bytes())
    middle = info.header_offset + 30 + len(info.filename) + info.compress_size // 2
    data[middle:middle + 64] = bytes(64)
    path.write_bytes(bytes(data))
    source = DepthSource(path)  # the header is intact
    with pytest.raises(GstlError) as error:
        list(source)
    assert error.value.file == str(path) and error.value.frame is not None
    assert "cannot read depth stack" in str(error.value)
    cut = tmp_path / "cut.npz"
    cut.write_bytes(bytes(data[: len(data) // 2]))
    code = main(["preprocess", str(DIR / "unset.mp4"), "--depth", str(cut), "--profile",
                 str(DIR / "profile.json"), "-o", str(tmp_path / "out.csv")])
    err = capsys.readouterr().err
    assert code == 2 and "cut.npz" in err and "cannot read depth stack" in err
    assert "Traceback" not in err and not (tmp_path / "out.csv").exists()


# --- background decoding ------------------------------------------------------------------------

def test_prefetch_keeps_order_and_raises_where_the_source_fails():
    assert list(prefetch(range(100), ahead=3)) == list(range(100))

    def failing():
        yield 1
        yield 2
        raise GstlError("bad frame", file="f", frame=3)

    seen = []
    with pytest.raises(GstlError, match="bad frame"):
        for item in prefetch(failing()):
            seen.append(item)
    assert seen == [1, 2]


def test_prefetch_stops_its_thread_when_the_loop_ends_early():
    closed = threading.Event()

    def endless():
        try:
            k = 0
            while True:
                k += 1
                yield k
        finally:
            closed.set()

    before = threading.active_count()
    frames = prefetch(endless(), ahead=2)
    assert next(frames) == 1
    frames.close()
    assert closed.wait(5) and threading.active_count() == before


# --- segmenter lookup tables --------------------------------------------------------------------

@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 10**6),
       cuts=st.lists(st.integers(1, 178), min_size=8, max_size=12, unique=True))
def test_segmenter_with_more_than_eight_ranges(seed, cuts):
    """More than eight HSV ranges need two bytes of range bits; still the reference result."""
    import json

    data = json.loads((DIR / "profile.json").read_text())
    data["camera"] = json.loads((DIR / "camera.json").read_text())
    bounds = sorted(set([0, *cuts, 179]))
    pieces = [[[lo, 60, 40], [hi, 255, 255]] for lo, hi in zip(bounds, bounds[1:], strict=False)]
    assert len(pieces) > 8
    data["objects"] = {name: {"hsv": pieces[k::3]} for k, name in enumerate("abc")}
    data["min_area"] = 3
    profile = profile_from_dict(data)
    rng = np.random.default_rng(seed)
    import cv2

    hsv = np.stack([rng.integers(0, 180, (60, 80)), rng.integers(0, 256, (60, 80)),
                    rng.integers(0, 256, (60, 80))], axis=-1).astype(np.uint8)
    hsv = cv2.resize(hsv, (320, 240), interpolation=cv2.INTER_NEAREST)
    image = cv2.cvtColor(hsv, cv2.COLOR_HSV2BGR)

    def keys(components):
        return sorted((c.key(), c.mask.tobytes()) for c in components)

    assert keys(Segmenter(profile)(image)) == keys(segment_reference(image, profile))
