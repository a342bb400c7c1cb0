"""The viser 3D view (dualarm.views.scene3d).

* the server listens on 127.0.0.1 only (read from the kernel's socket table, /proc/net/tcp*),
  on a free port, and stops cleanly (no listener left);
* the scene holds the expected nodes, and moving it to a sample puts the links on the model's
  kinematics (each link frame at its joint, the tips at the object pose);
* the replay GUI plays (its time advances), scrubs and closes;
* a recording serializes (a .viser payload whose messages and duration match the run) and the
  self-contained HTML player carries it and refers to no network address.
"""

from __future__ import annotations

import html
import json
import math
import re
import socket
import time
from pathlib import Path

import msgspec
import numpy as np
import pytest
import zstandard

from dualarm import paper_scenario, simulate
from dualarm.views.drawing import arm_points_world
from dualarm.views.scene3d import (
    NODE_NAMES,
    Replay,
    Scene3D,
    iframe,
    record,
    recording_html,
    show_recording,
    start_server,
)

T_RUN = 1.0  # s


@pytest.fixture(scope="module")
def result():
    from dataclasses import replace

    r = simulate(replace(paper_scenario(), initial_error=(0.03, 0.0)), T_RUN)
    assert r.success
    return r


@pytest.fixture
def server():
    srv = start_server()
    yield srv
    srv.stop()


def _listeners(port: int) -> list[str]:
    """Local addresses (hex, as in /proc/net/tcp*) listening on ``port``."""
    found = []
    for name in ("/proc/net/tcp", "/proc/net/tcp6"):
        path = Path(name)
        if not path.exists():
            continue
        for line in path.read_text().splitlines()[1:]:
            fields = line.split()
            addr, hexport = fields[1].rsplit(":", 1)
            if int(hexport, 16) == port and fields[3] == "0A":  # 0A: LISTEN
                found.append(addr)
    return found


LOOPBACK = {"0100007F", "0000000000000000FFFF00000100007F"}  # 127.0.0.1, ::ffff:127.0.0.1


def test_server_listens_on_loopback_only(server):
    port = server.get_port()
    assert server.get_host() == "127.0.0.1"
    assert port > 0
    addrs = _listeners(port)
    assert addrs, "nothing listens on the server's port"
    assert set(addrs) <= LOOPBACK, f"listening on {addrs}, not only 127.0.0.1"
    with socket.create_connection(("127.0.0.1", port), timeout=2.0):
        pass


def test_server_stops_cleanly():
    srv = start_server()
    port = srv.get_port()
    assert _listeners(port)
    srv.stop()
    deadline = time.monotonic() + 5.0
    while _listeners(port) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not _listeners(port)


def test_scene_has_the_expected_nodes(server, result):
    scene = Scene3D(server, result.scenario.system)
    assert set(scene.nodes) == set(NODE_NAMES)
    registered = {n for n in NODE_NAMES if server.scene.get_handle_by_name(n) is not None}
    assert set(NODE_NAMES) <= registered
    for i in (1, 2):
        for part in ("base", "link1/body", "link2/joint", "link3/gripper/finger_a"):
            assert f"/robot{i}/{part}" in NODE_NAMES
    assert {"/surface", "/object/body", "/object/frame", "/forces/f_n", "/forces/f_int"} <= set(
        NODE_NAMES
    )


def test_show_follows_the_kinematics(server, result):
    scene = Scene3D(server, result.scenario.system)
    system = result.scenario.system
    k = len(result.t) // 2
    scene.show_sample(result, k)
    for i, qi in ((1, result.q[k, :3]), (2, result.q[k, 3:])):
        pts = arm_points_world(i, qi, system.lengths[i - 1], system.geom)
        for j in (1, 2, 3):
            h = scene.nodes[f"/robot{i}/link{j}"]
            np.testing.assert_allclose(h.position[:2], pts[j - 1], atol=1e-12)
            w, z = h.wxyz[0], h.wxyz[3]
            ang = 2.0 * math.atan2(z, w)
            length = system.lengths[i - 1][j - 1]
            end = pts[j - 1] + length * np.array([math.cos(ang), math.sin(ang)])
            np.testing.assert_allclose(end, pts[j], atol=1e-9)
        # Both grippers hold the object: the tips are at its position.
        np.testing.assert_allclose(pts[3], result.p[k, :2], atol=1e-6)
    np.testing.assert_allclose(scene.nodes["/object"].position[:2], result.p[k, :2])
    # f_n < 0 presses the object into the disc: the arrow points towards the centre.
    seg = np.asarray(scene.nodes["/forces/f_n"].points)[0]
    assert np.dot(seg[1, :2] - seg[0, :2], result.p[k, :2]) < 0


def test_replay_plays_scrubs_and_closes(server, result):
    rep = Replay(Scene3D(server, result.scenario.system), result, fps=50.0)
    try:
        assert rep.time.value == pytest.approx(0.0)
        rep.playing.value = True
        time.sleep(0.6)
        rep.playing.value = False
        # a step the playback thread began before the pause still lands (one frame, 1/fps);
        # a reader's scrub comes later than that
        time.sleep(3.0 / rep.fps)
        assert rep.time.value > 0.1
        rep.time.value = 0.5  # scrub
        k = int(np.searchsorted(result.t, 0.5))
        np.testing.assert_allclose(rep.scene.nodes["/object"].position[:2], result.p[k, :2])
        assert "t = 0.500 s" in rep.info.content
    finally:
        rep.close()
    assert not rep.playing_thread_alive


def _decode(payload: bytes) -> dict:
    inner = zstandard.ZstdDecompressor().decompress(
        payload[8:], max_output_size=int.from_bytes(payload[:8], "little")
    )
    n = int.from_bytes(inner[:8], "little")
    return msgspec.msgpack.decode(inner[8 : 8 + n])


def test_recording_serializes_and_replays(result):
    fps = 20.0
    data = _decode(record(result, fps=fps))
    n_frames = round(T_RUN * fps) + 1
    assert data["durationSeconds"] == pytest.approx(n_frames / fps)
    times = [m[0] for m in data["messages"]]
    assert times == sorted(times)
    text = repr(data["messages"])
    for name in NODE_NAMES:
        assert f"'{name}'" in text, name
    # The link frames are updated at (nearly) every frame of the replay.
    updates = [t for t, m in data["messages"] if "'/robot1/link1'" in repr(m)]
    assert len(updates) >= n_frames - 1
    assert updates[-1] == pytest.approx((n_frames - 1) / fps)


def test_recording_html_is_self_contained(result):
    page = recording_html(result, fps=10.0)
    assert "window.__VISER_EMBED_DATA__" in page
    urls = set(re.findall(r"https?://[a-zA-Z0-9.-]+", page))
    assert all("www.w3.org" in u for u in urls), sorted(urls)[:5]


def test_show_recording_is_a_closed_block_that_plays_on_view(result):
    """The replay sits in a closed <details>, named by its summary; its frame carries the
    player's page as a JavaScript string (no "</" in it, which would end the script), starts
    it when the frame comes into view and removes it when the block is closed (in the browser:
    tests/browser/test_simulation.py)."""
    closed = show_recording(result, height=300, fps=10.0).data
    assert closed.startswith('<details class="dualarm-replay-box">')
    assert re.search(r"<summary>3D replay of the run[^<]+</summary><iframe ", closed)
    assert 'height="300"' in closed
    frame = html.unescape(re.search(r'srcdoc="([^"]*)"', closed).group(1))
    literal = re.search(r"const player = (.*);\nlet frame", frame, re.S).group(1)
    assert "</" not in literal and "<!--" not in literal
    player = json.loads(literal)
    assert "window.__VISER_EMBED_DATA__" in player and player.startswith("<")
    assert "frame.srcdoc = player" in frame and ".isIntersecting" in frame
    assert "addEventListener('toggle'" in frame  # closed again, the player is removed
    opened = show_recording(result, fps=10.0, open=True).data
    assert opened.startswith('<details class="dualarm-replay-box" open>')
    with pytest.raises(TypeError, match="open"):
        show_recording(result, open="yes")


def test_iframe_points_at_the_local_server(server):
    frame = iframe(server, height=300)
    assert frame.src == f"http://127.0.0.1:{server.get_port()}/"
    assert "<iframe" in frame._repr_html_()


@pytest.mark.browser
def test_live_viewer_play_button_in_the_browser(server, result, gl_browser):
    """The viser page from the live server (WebGL: ``gl_browser``): a canvas, and its "Play"
    checkbox starts the replay."""
    rep = Replay(Scene3D(server, result.scenario.system), result, fps=30.0)
    context = gl_browser.new_context(viewport={"width": 1200, "height": 800})
    outside: list[str] = []
    context.on(
        "request",
        lambda r: (
            None
            if r.url.startswith(("http://127.0.0.1", "ws://127.0.0.1", "data:", "blob:"))
            else outside.append(r.url)
        ),
    )
    page = context.new_page()
    try:
        page.goto(f"http://127.0.0.1:{server.get_port()}/", wait_until="domcontentloaded")
        page.locator("canvas").first.wait_for(state="visible", timeout=30_000)
        page.get_by_label("Play").first.check(timeout=30_000)
        deadline = time.monotonic() + 20.0
        while rep.time.value < 0.2 and time.monotonic() < deadline:
            time.sleep(0.1)
        assert rep.playing.value is True
        assert rep.time.value >= 0.2
        assert outside == []
    finally:
        context.close()
        rep.close()
