"""A 3D view of Section IV's scene with viser: both arms, the object, the disc, the forces.

The plane of motion OXY of the paper is viser's XY plane (z = 0), with +Y up (gravity along
-Y). The scene holds, under fixed names (see :data:`NODE_NAMES`):

* ``/world`` the world frame OXY, ``/surface`` the circular constraint surface of radius d3
  (37), drawn as a short cylinder (a disc) along Z;
* per robot i (``/robot1``, ``/robot2``): the base and its frame (robot 2's mirrored, x_2 along
  -X), three links (``/roboti/link1..3``, each a frame at its proximal joint, with a cylinder
  ``body`` and a joint sphere ``joint``), and a two-finger ``gripper`` on link 3;
* ``/object`` (a box with its frame) at the pose p = [x, y, theta], ``/desired`` a marker at
  the desired position (38);
* optionally ``/forces/f_n``, the force F_c = J_c^T f_n the object exerts on the surface (9),
  and ``/forces/f_int``, the internal force (f_int,x, f_int,y) (10) rotated to the world frame.

:class:`Scene3D` builds the scene on a server and shows any sample of a
:class:`~dualarm.sim.result.SimResult`; :class:`Replay` adds a play / pause / time-scrub GUI;
:func:`start_server` binds to 127.0.0.1 only, on a free port; :func:`record` writes a
recording (the bytes of a ``.viser`` file) and :func:`recording_html` / :func:`show_recording`
give a self-contained player that replays it in a static page with no server and no network.
The kinematics come from :func:`dualarm.views.drawing.arm_points_world`; nothing is recomputed here.
"""

from __future__ import annotations

import contextlib
import html as _html
import io
import json
import math
import threading

import numpy as np
from IPython.display import HTML, IFrame

from dualarm.base import validate as _validate
from dualarm.model.params import System
from dualarm.sim.result import SimResult
from dualarm.views import style
from dualarm.views.drawing import arm_points_world

__all__ = [
    "NODE_NAMES",
    "FORCE_SCALE",
    "start_server",
    "stop_server",
    "Scene3D",
    "Replay",
    "replay",
    "record",
    "recording_html",
    "show_recording",
    "iframe",
]

#: Metres of arrow per newton: (f_n, f_int).
FORCE_SCALE = (0.004, 0.01)

_LINK_RADIUS = 0.025
_JOINT_RADIUS = 0.04
_DISC_THICKNESS = 0.25
_OBJECT_SIZE = (0.12, 0.06, 0.08)
#: z of the arrows and the desired marker: in front of the disc's face (the camera is on +Z).
_FRONT = 0.5 * _DISC_THICKNESS + 0.03


def _rgb(hex_color: str) -> tuple[int, int, int]:
    h = hex_color.lstrip("#")
    return tuple(int(h[k : k + 2], 16) for k in (0, 2, 4))  # type: ignore[return-value]


def _rotz(angle: float) -> np.ndarray:
    """Quaternion (w, x, y, z) of a rotation by ``angle`` about Z."""
    return np.array([math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2)])


#: The quaternion that turns a cylinder's axis (Z) into the link's x axis: about Y by +90 deg.
_Z_TO_X = np.array([math.cos(math.pi / 4), 0.0, math.sin(math.pi / 4), 0.0])


def _node_names(forces: bool) -> tuple[str, ...]:
    names = ["/world", "/surface", "/object", "/object/body", "/object/frame", "/desired"]
    for i in (1, 2):
        names += [f"/robot{i}/base", f"/robot{i}/base_frame"]
        for j in (1, 2, 3):
            names += [f"/robot{i}/link{j}", f"/robot{i}/link{j}/body", f"/robot{i}/link{j}/joint"]
        names += [f"/robot{i}/link3/gripper/{part}" for part in ("palm", "finger_a", "finger_b")]
    if forces:
        names += ["/forces/f_n", "/forces/f_int"]
    return tuple(names)


#: Every node :class:`Scene3D` adds (with forces shown).
NODE_NAMES: tuple[str, ...] = _node_names(True)


@contextlib.contextmanager
def _quiet(enabled: bool = True):
    """Silence viser's banners (printed with rich, which bypasses sys.stdout in a notebook)."""
    if not enabled:
        yield
        return
    import rich  # with viser: imported when a server starts, not when the module loads

    console = rich.get_console()
    before = console.quiet
    console.quiet = True
    try:
        with contextlib.redirect_stdout(io.StringIO()):
            yield
    finally:
        console.quiet = before


def start_server(port: int = 0, quiet: bool = True):
    """A ``viser.ViserServer`` on 127.0.0.1 only (never 0.0.0.0), ``port=0``: a free one.

    ``quiet`` swallows the banner viser prints. Stop it with :func:`stop_server` (quiet) or
    ``server.stop()``.
    """
    # viser is a large import (a web-server stack): it loads only when a scene is served, so that
    # importing dualarm.views.scene3d stays cheap.
    import viser

    with _quiet(quiet):
        server = viser.ViserServer(host="127.0.0.1", port=port, verbose=not quiet)
    return server


def stop_server(server, quiet: bool = True) -> None:
    """``server.stop()`` without its "Server stopped" line."""
    with _quiet(quiet):
        server.stop()


def _arrow_points(origin: np.ndarray, vec: np.ndarray) -> np.ndarray:
    """(1, 2, 3) start/end of one arrow in the plane z = 0 (a tiny one when vec ~ 0)."""
    v = np.asarray(vec, dtype=float)
    if not np.all(np.isfinite(v)) or np.linalg.norm(v) < 1e-6:
        v = np.array([1e-6, 0.0])
    o = np.array([origin[0], origin[1], _FRONT])
    return np.array([[o, o + np.array([v[0], v[1], 0.0])]])


class Scene3D:
    """The scene of Section IV on a viser server; :meth:`show` moves it to a configuration.

    Parameters
    ----------
    server : viser.ViserServer
    system : System, optional
        Link lengths and geometry; default the paper's.
    forces : bool
        Add the arrows for f_n and f_int.
    """

    def __init__(self, server, system: System | None = None, forces: bool = True):
        self.server = server
        self.system = System() if system is None else system
        self.forces = forces
        self.nodes: dict[str, object] = {}
        self._build()

    def _add(self, name: str, handle) -> None:
        self.nodes[name] = handle

    def _build(self) -> None:
        sc = self.server.scene
        system = self.system
        d1, d2, d3 = system.geometry.d1, system.geometry.d2, system.geometry.d3
        sc.set_up_direction("+y")
        with contextlib.suppress(AttributeError):
            self.server.initial_camera.position = (0.0, 0.3, 2.4)
            self.server.initial_camera.look_at = (0.0, 0.3, 0.0)
        self._add("/world", sc.add_frame("/world", axes_length=0.2, axes_radius=0.008))
        self._add(
            "/surface",
            sc.add_cylinder(
                "/surface",
                radius=d3,
                height=_DISC_THICKNESS,
                color=_rgb(style.ROLE["surface_fill"]),
                radial_segments=96,
                position=(0.0, 0.0, 0.0),
            ),
        )
        for i, xb in ((1, -d1), (2, d2)):
            color = _rgb(style.ROLE[f"robot{i}"])
            self._add(
                f"/robot{i}/base",
                sc.add_box(
                    f"/robot{i}/base",
                    color=_rgb(style.ROLE["world"]),
                    dimensions=(0.18, 0.08, 0.18),
                    position=(xb, -0.04 - _JOINT_RADIUS, 0.0),
                ),
            )
            # Robot 2's frame is mirrored (x_2 along -X): a half turn about Y.
            wxyz = (1.0, 0.0, 0.0, 0.0) if i == 1 else (0.0, 0.0, 1.0, 0.0)
            self._add(
                f"/robot{i}/base_frame",
                sc.add_frame(
                    f"/robot{i}/base_frame",
                    axes_length=0.15,
                    axes_radius=0.006,
                    position=(xb, 0.0, 0.0),
                    wxyz=wxyz,
                ),
            )
            for j in (1, 2, 3):
                length = float(system.lengths[i - 1][j - 1])
                base = f"/robot{i}/link{j}"
                self._add(base, sc.add_frame(base, show_axes=False))
                self._add(
                    f"{base}/body",
                    sc.add_cylinder(
                        f"{base}/body",
                        radius=_LINK_RADIUS,
                        height=length,
                        color=color,
                        position=(length / 2, 0.0, 0.0),
                        wxyz=_Z_TO_X,
                    ),
                )
                self._add(
                    f"{base}/joint",
                    sc.add_icosphere(
                        f"{base}/joint", radius=_JOINT_RADIUS, color=(245, 245, 245), subdivisions=2
                    ),
                )
            l3 = float(system.lengths[i - 1][2])
            gripper = f"/robot{i}/link3/gripper"
            for part, dims, pos in (
                ("palm", (0.02, 0.09, 0.05), (l3 - 0.035, 0.0, 0.0)),
                ("finger_a", (0.05, 0.012, 0.05), (l3 - 0.01, 0.04, 0.0)),
                ("finger_b", (0.05, 0.012, 0.05), (l3 - 0.01, -0.04, 0.0)),
            ):
                name = f"{gripper}/{part}"
                self._add(name, sc.add_box(name, color=color, dimensions=dims, position=pos))
        self._add("/object", sc.add_frame("/object", show_axes=False))
        self._add(
            "/object/body",
            sc.add_box("/object/body", color=_rgb(style.ROLE["object"]), dimensions=_OBJECT_SIZE),
        )
        self._add(
            "/object/frame",
            sc.add_frame("/object/frame", axes_length=0.14, axes_radius=0.006),
        )
        self._add(
            "/desired",
            sc.add_icosphere(
                "/desired", radius=0.015, color=_rgb(style.ROLE["desired"]), subdivisions=2
            ),
        )
        if self.forces:
            for name, key in (("/forces/f_n", "highlight"), ("/forces/f_int", "bound")):
                self._add(
                    name,
                    sc.add_arrows(
                        name,
                        points=_arrow_points(np.zeros(2), np.zeros(2)),
                        colors=_rgb(style.ROLE[key]),
                        shaft_radius=0.01,
                        head_radius=0.025,
                        head_length=0.05,
                    ),
                )

    def show(self, q, p=None, f=None, p_des=None) -> None:
        """Move the scene to joint angles ``q`` (6,), with the object at ``p`` = [x, y, theta]
        (default: robot 1's tip pose), the arrows for ``f`` = [f_int (3); f_n] and the desired
        marker at ``p_des``."""
        q = np.asarray(q, dtype=float)
        system = self.system
        lengths, geom = system.lengths, system.geom
        tips = {}
        for i, qi in ((1, q[:3]), (2, q[3:])):
            pts = arm_points_world(i, qi, lengths[i - 1], geom)
            tips[i] = pts
            for j in (1, 2, 3):
                a, b = pts[j - 1], pts[j]
                ang = math.atan2(b[1] - a[1], b[0] - a[0])
                h = self.nodes[f"/robot{i}/link{j}"]
                h.position = (float(a[0]), float(a[1]), 0.0)
                h.wxyz = _rotz(ang)
        if p is None:
            pts = tips[1]
            p = (pts[3, 0], pts[3, 1], float(np.sum(q[:3])))
        x, y, theta = (float(v) for v in p)
        obj = self.nodes["/object"]
        obj.position = (x, y, 0.0)
        obj.wxyz = _rotz(theta)
        if p_des is not None:
            self.nodes["/desired"].position = (float(p_des[0]), float(p_des[1]), _FRONT)
        if self.forces and f is not None:
            f = np.asarray(f, dtype=float)
            phi = math.atan2(y, x)
            fc = FORCE_SCALE[0] * f[3] * np.array([math.cos(phi), math.sin(phi)])
            c, s = math.cos(theta), math.sin(theta)
            fi = FORCE_SCALE[1] * np.array([c * f[0] - s * f[1], s * f[0] + c * f[1]])
            self.nodes["/forces/f_n"].points = _arrow_points(np.array([x, y]), fc)
            self.nodes["/forces/f_int"].points = _arrow_points(np.array([x, y]), fi)

    def show_sample(self, result: SimResult, k: int) -> None:
        """Show sample ``k`` of ``result``."""
        self.show(result.q[k], result.p[k], result.f[k], result.p_des[k])


def _frame_indices(result: SimResult, fps: float, speed: float = 1.0) -> np.ndarray:
    """Sample indices for a replay at ``fps`` frames per second of wall time."""
    t = result.t
    n_frames = max(1, int(round((t[-1] - t[0]) * fps / speed)) + 1)
    times = np.linspace(t[0], t[-1], n_frames)
    return np.searchsorted(t, times).clip(0, len(t) - 1)


class Replay:
    """A play / pause / time-scrub GUI in viser's panel that replays a SimResult.

    The GUI: a "Play" checkbox (``self.playing``), a time slider ``t [s]`` (``self.time``; moving
    it scrubs), a speed dropdown and a status line. :meth:`close` stops the playback thread.

    Parameters
    ----------
    scene : Scene3D
    result : SimResult
    fps : float
        Redraws per second while playing.
    """

    def __init__(self, scene: Scene3D, result: SimResult, fps: float = 30.0):
        self.scene = scene
        self.result = result
        self.fps = float(fps)
        gui = scene.server.gui
        t = result.t
        self.playing = gui.add_checkbox("Play", initial_value=False)
        self.time = gui.add_slider(
            "t [s]", min=float(t[0]), max=float(t[-1]), step=0.01, initial_value=float(t[0])
        )
        self.speed = gui.add_dropdown("speed", options=("0.25", "0.5", "1", "2"), initial_value="1")
        self.info = gui.add_markdown(self._info(0))
        self.time.on_update(lambda _e: self.seek(self.time.value))
        self._lock = threading.Lock()  # seek() runs from the GUI callbacks and the thread
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True, name="dualarm-replay")
        self.seek(float(t[0]))
        self._thread.start()

    def _info(self, k: int) -> str:
        r = self.result
        f = r.f[k]
        return (
            f"t = {r.t[k]:.3f} s, f_n = {f[3]:.1f} N, |f_int| = {np.hypot(f[0], f[1]):.2f} N; "
            f"run: {r.message}"
        )

    def seek(self, t: float) -> int:
        """Show the sample nearest to time ``t``; returns its index."""
        k = int(np.clip(np.searchsorted(self.result.t, t), 0, len(self.result.t) - 1))
        with self._lock:
            self.scene.show_sample(self.result, k)
            self.info.content = self._info(k)
        return k

    def _run(self) -> None:
        dt = 1.0 / self.fps
        t_end = float(self.result.t[-1])
        while not self._stop.wait(dt):
            if not self.playing.value:
                continue
            t = self.time.value + dt * float(self.speed.value)
            if t > t_end:
                t = float(self.result.t[0])
            self.time.value = round(t, 2)  # triggers seek()

    def close(self) -> None:
        """Stop the playback thread (the server stays up)."""
        self._stop.set()
        self._thread.join(timeout=2.0)

    @property
    def playing_thread_alive(self) -> bool:
        """Whether the playback thread still runs (until :meth:`close`)."""
        return self._thread.is_alive()


def replay(result: SimResult, port: int = 0, forces: bool = True):
    """A live viewer of ``result`` on 127.0.0.1: returns (server, scene, replay).

    Open ``http://127.0.0.1:{server.get_port()}`` or show :func:`iframe` in a notebook; close
    with ``replay.close(); stop_server(server)``.
    """
    server = start_server(port)
    scene = Scene3D(server, result.scenario.system, forces=forces)
    rep = Replay(scene, result)
    return server, scene, rep


def iframe(server, height: int = 480):
    """An IPython IFrame showing the live viewer of ``server`` (on 127.0.0.1)."""

    return IFrame(f"http://127.0.0.1:{server.get_port()}/", width="100%", height=height)


def _recorded(result: SimResult, fps: float, forces: bool, speed: float):
    server = start_server()
    try:
        scene = Scene3D(server, result.scenario.system, forces=forces)
        scene.show_sample(result, 0)
        ser = server.get_scene_serializer()
        for k in _frame_indices(result, fps, speed):
            scene.show_sample(result, int(k))
            ser.insert_sleep(1.0 / fps)
        return ser, server
    except BaseException:
        stop_server(server)
        raise


def record(result: SimResult, fps: float = 25.0, forces: bool = True, speed: float = 1.0) -> bytes:
    """A recording of ``result`` replayed at ``speed`` x real time: the bytes of a .viser file.

    The vendored viser client plays it with ``index.html?playbackPath=<file>`` (over http).
    """
    ser, server = _recorded(result, fps, forces, speed)
    try:
        return ser.serialize()
    finally:
        stop_server(server)


def recording_html(
    result: SimResult, fps: float = 25.0, forces: bool = True, speed: float = 1.0
) -> str:
    """A self-contained HTML player (the viser client with the recording inlined, ~1 MB).

    It needs no Python server and no network, and works from file://.
    """
    ser, server = _recorded(result, fps, forces, speed)
    try:
        return ser.as_html()
    finally:
        stop_server(server)


#: The replay's frame: a small page that carries the player's page (:func:`recording_html`) as
#: a string and starts it, in a frame of its own, when the frame comes into the reader's view
#: (and only then: the player's playback timers run whether it is seen or not). Closing the
#: block around the frame removes the player, which stops it; opening the block again starts it
#: anew once the frame is in view. A fresh observer is made at each opening, as one made
#: before may never have seen the closed frame leave the view.
_PLAYER_ON_VIEW = """<!doctype html><html><head><meta charset="utf-8"><style>
html, body {{ margin: 0; height: 100%; }}
iframe {{ border: 0; width: 100%; height: 100%; display: block; }}
</style></head><body><script>
const player = {page};
let frame = null, watch = null;
function play() {{
  if (frame) return;
  frame = document.createElement('iframe');
  frame.className = 'dualarm-replay-player';
  frame.title = '3D replay player';
  frame.srcdoc = player;
  document.body.append(frame);
}}
function playOnView() {{
  if (watch) watch.disconnect();
  watch = new IntersectionObserver((seen) => {{
    if (!seen.some((e) => e.isIntersecting)) return;
    watch.disconnect();
    play();
  }});
  watch.observe(document.documentElement);
}}
function stop() {{
  if (watch) watch.disconnect();
  if (frame) frame.remove();
  frame = null;
}}
playOnView();
const box = window.frameElement && window.frameElement.closest('details');
if (box) box.addEventListener('toggle', () => (box.open ? playOnView() : stop()));
</script></body></html>"""


def show_recording(result: SimResult, height: int = 460, *, open: bool = False, **kwargs):
    """An IPython HTML object: the 3D replay (:func:`recording_html` of ``result``) in an iframe,
    inside a ``<details>`` block that the reader opens.

    Display it as a cell's last line; the static book keeps it and replays it offline. The
    player plays on timers and draws a WebGL frame at every animation frame, which costs a
    browser without a GPU about half a core or more for as long as it plays. So a small page in
    the frame starts the player only when the frame comes into view, the block is closed until
    the reader opens it (``open=True`` opens it at once), and closing it removes the player: a
    page whose replay is never looked at, or was closed again, plays nothing. Opened again, the
    replay starts from its beginning.
    """
    _validate.instance(open, "open", bool)
    page = recording_html(result, **kwargs)
    # a JavaScript string inside a <script>: "</" would end the script, "<!--" alter its parsing
    literal = json.dumps(page, ensure_ascii=False).replace("</", "<\\/").replace("<!--", "<\\!--")
    frame = _html.escape(_PLAYER_ON_VIEW.format(page=literal), quote=True)
    return HTML(
        f'<details class="dualarm-replay-box"{" open" if open else ""}>'
        "<summary>3D replay of the run (a WebGL player: drag to orbit, scroll to zoom)"
        "</summary>"
        f'<iframe class="dualarm-replay" title="3D replay" srcdoc="{frame}" width="100%" '
        f'height="{height}" style="border:1px solid #ddd"></iframe></details>'
    )
