"""The explorables and the 3D player in Chromium, driven by the keyboard.

For every registered explorable, on its chapter's built page: it opens from the keyboard and fetches
its states only then; every control moves with the arrow keys, updates its ``aria-valuetext`` and
changes the drawing; at chosen values the drawn state (the bounds vtk.js computes for each mesh after
applying its matrix, the labels, the message, the data) equals what the scene's own functions compute
from the numeric core for those values (``Explorable.state_at``); at every third value of each parameter no
label covers another or is cut off by the view's edge; nothing plays by itself; print shows the PNG. For the
three explorables of issue 12 the semantics too: the gimbal's lock is said as it happens, r' = q r q̄, the
drawn SLERP/NLERP states are ``qb.slerp``/``qb.nlerp``. For every static 3D scene, "Rotate in
3D" keeps the labels of the picture and fills its frame like it.

Uses ``module_page`` (pages it clicks in) of ``tests/browser/conftest.py``: the tests of one chapter page
run one after another on one load of it (each test opens what it needs and sets the controls it reads).
"""

from __future__ import annotations

import io

import numpy as np
import pytest
from PIL import Image

import quatbook as qb
from quatbook.scenes import SCENES

pytestmark = pytest.mark.browser

#: Bounds and anchors in the states file keep 4 (labels 3) decimals; vtk.js works in float32.
BOUNDS_ATOL = 2e-3
VALUE_ATOL = 2e-4
#: Pixels that must change when a control moves (a 960x640 view; a moved marker changes hundreds).
MIN_CHANGED_PIXELS = 40
READY_TIMEOUT_MS = 60_000

EXPLORABLES = sorted((n for n, s in SCENES.items() if s.kind == "explorable"),
                     key=lambda n: (SCENES[n].chapter, n))
STATIC_3D = sorted((n for n, s in SCENES.items() if s.kind == "3d"),
                   key=lambda n: (SCENES[n].chapter, n))


def _rel(name):
    return f"book/{SCENES[name].chapter}.html"


def _on_page(name):
    """The mark of a test on scene ``name``'s chapter page: the tests of one page form one xdist group, which
    the browser conftest runs page after page, so that they share its load (``module_page``)."""
    return pytest.mark.xdist_group(f"explore-{SCENES[name].chapter}")


def _by_page(names):
    return [pytest.param(name, marks=_on_page(name)) for name in names]


def _pixels(png_bytes):
    return np.asarray(Image.open(io.BytesIO(png_bytes)).convert("RGB"), dtype=int)


def _figure(page, name):
    figure = page.locator(f'.quatbook-scene[data-scene="{name}"]')
    if figure.count() == 0:
        pytest.fail(f"{name!r} is not shown on its chapter page", pytrace=False)
    figure.first.scroll_into_view_if_needed()
    return figure.first


def _open(page, name):
    """Open explorable `name` with the keyboard (Tab focus + Enter) and wait until it has drawn."""
    figure = _figure(page, name)
    if figure.get_attribute("data-ready") != "true":
        button = figure.locator("button.quatbook-explore")
        button.focus()
        page.keyboard.press("Enter")
        page.wait_for_selector(f'.quatbook-explorable[data-scene="{name}"][data-ready="true"]',
                               timeout=READY_TIMEOUT_MS)
        page.wait_for_timeout(300)
    return figure


def _drawn(page, name):
    return page.evaluate("n => window.quatbookPlayers[n].drawn()", name)


def _set_by_keyboard(page, figure, param, index):
    control = figure.locator(f'input[data-param="{param}"]')
    control.focus()
    page.keyboard.press("Home")
    for _ in range(index):
        page.keyboard.press("ArrowRight")
    return control


def _main_view(figure):
    return _pixels(figure.locator(".quatbook-explorable-main").screenshot())


def _explorable(name):
    return SCENES[name].builder()


def _python_bounds(mesh, affine):
    """The bounds vtk.js reports for `mesh` moved by `affine`: like VTK, it moves the 8 corners of
    the mesh's own bounding box and takes their box (a wrong or transposed matrix gives another box)."""
    pts = np.asarray(mesh.points, dtype=float)
    if affine is not None:
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                            for z in (lo[2], hi[2])])
        pts = corners @ affine[:, :3].T + affine[:, 3]
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    return np.array([lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]])


def _chosen_indices(ex):
    """An index per parameter away from its default (so that the check is not of the first state)."""
    return {p.name: (p.default_index + 2 + k) % len(p.values) for k, p in enumerate(ex.parameters)}


@pytest.mark.parametrize("name", _by_page(EXPLORABLES))
def test_explorable_opens_by_keyboard_and_fetches_its_states_only_then(module_page, name):
    loaded = module_page(_rel(name))
    page = loaded.page
    figure = _figure(page, name)
    states = figure.get_attribute("data-states")
    assert states and states.endswith(".states.json.gz"), states
    stem = states.rsplit("/", 1)[-1]
    already = figure.get_attribute("data-ready") == "true"
    if not already:
        assert not any(stem in url for url in loaded.response_sizes), f"{name}: states fetched early"
    _open(page, name)
    assert any(stem in url for url in loaded.response_sizes), f"{name}: states never fetched"
    img = figure.locator("img")
    assert img.get_attribute("alt") == SCENES[name].alt  # the PNG stays, for print and no-JS
    stage = figure.locator(".quatbook-explorable-stage")
    assert stage.get_attribute("aria-label").startswith("Interactive 3D view: ")
    assert _main_view(figure).std() > 5, f"{name}: the 3D view is blank"
    for control in figure.locator("input[type=range]").all():
        label = page.locator(f'label[for="{control.get_attribute("id")}"]')
        assert label.count() == 1 and label.inner_text().strip(), "a control without a label"
        assert control.get_attribute("aria-valuetext")
    rec = loaded.recorder
    assert rec.external_requests == [] and rec.page_errors == [], (rec.external_requests,
                                                                   rec.page_errors)


@pytest.mark.parametrize("name", _by_page(EXPLORABLES))
def test_explorable_each_control_moves_by_keyboard_and_changes_the_drawing(module_page, name):
    page = module_page(_rel(name)).page
    figure = _open(page, name)
    ex = _explorable(name)
    chosen = _chosen_indices(ex)
    for p in ex.parameters:  # away from the defaults, where a control may do nothing (an axis along z)
        _set_by_keyboard(page, figure, p.name, chosen[p.name])
    for p in ex.parameters:
        start = (p.default_index + 1) % (len(p.values) - 1)
        control = _set_by_keyboard(page, figure, p.name, start)
        page.wait_for_timeout(200)
        before, drawn_before = _main_view(figure), _drawn(page, name)
        page.keyboard.press("ArrowRight")
        page.wait_for_timeout(400)
        after, drawn_after = _main_view(figure), _drawn(page, name)
        assert drawn_before["index"][p.name] == start
        assert drawn_after["index"][p.name] == start + 1, f"{name}: ArrowRight did not move {p.name}"
        assert control.get_attribute("aria-valuetext") == p.text(p.values[start + 1])
        changed = int((np.abs(after - before).sum(axis=2) > 30).sum())
        assert changed >= MIN_CHANGED_PIXELS, f"{name}: moving {p.name} changed {changed} pixels"


@pytest.mark.parametrize("name", _by_page(EXPLORABLES))
def test_explorable_drawn_state_at_chosen_values_is_the_numeric_cores(module_page, name):
    page = module_page(_rel(name)).page
    figure = _open(page, name)
    ex = _explorable(name)
    chosen = _chosen_indices(ex)
    for p in ex.parameters:
        _set_by_keyboard(page, figure, p.name, chosen[p.name])
    page.wait_for_timeout(400)
    drawn = _drawn(page, name)
    values = {p.name: p.values[chosen[p.name]] for p in ex.parameters}
    assert drawn["values"] == pytest.approx(values)
    state = ex.state_at(values)
    for key, mesh, opts in state["meshes"]:
        shown = drawn["meshes"][key]
        assert shown["visible"] == (mesh is not None), f"{name}: {key} visibility"
        if mesh is None:
            continue
        affine = state["transforms"][opts["transform"]] if opts["transform"] else None
        np.testing.assert_allclose(shown["bounds"], _python_bounds(mesh, affine), atol=BOUNDS_ATOL,
                                   err_msg=f"{name}: {key} is not where the numeric core puts it")
    anchors = {(tuple(np.round(np.asarray(point, float), 2)), text)
               for _, (point, text), _ in state["labels"]}
    shown_labels = {(tuple(np.round(label["anchor"], 2)), label["text"])
                    for label in drawn["labels"] if not label["hidden"]}
    assert len(shown_labels) == len(anchors)
    for (point, text) in anchors:
        assert any(t == text and np.allclose(p, point, atol=0.011) for p, t in shown_labels), text
    message = figure.locator(".quatbook-explorable-message").inner_text().strip()
    assert message == state["message"].strip()
    for key, value in state["values"].items():
        np.testing.assert_allclose(drawn["data"][key], np.ravel(value), atol=VALUE_ATOL)
    assert _label_faults(figure) == [], f"{name}: labels cut off by the edge of the view or covering each other"


#: In each view of a figure: the shown labels not whole inside the view ("cut off: r"), and the pairs of shown
#: labels whose boxes overlap ("n / θ"). One call per state: the sweeps below check hundreds of states.
LABEL_FAULTS = """figure => {
  const faults = [];
  for (const layer of figure.querySelectorAll('.quatbook-player-labels')) {
    const box = layer.getBoundingClientRect();
    const spans = Array.from(layer.querySelectorAll('.quatbook-player-label:not([hidden])'))
      .filter(span => span.textContent.trim());
    const boxes = spans.map(span => span.getBoundingClientRect());
    boxes.forEach((r, i) => {
      if (r.left < box.left - 0.5 || r.right > box.right + 0.5 || r.top < box.top - 0.5 ||
          r.bottom > box.bottom + 0.5) faults.push("cut off: " + spans[i].textContent);
    });
    for (let i = 0; i < spans.length; i++) for (let j = i + 1; j < spans.length; j++) {
      const a = boxes[i], b = boxes[j];
      if (a.left < b.right - 0.5 && b.left < a.right - 0.5 && a.top < b.bottom - 0.5 && b.top < a.bottom - 0.5)
        faults.push(spans[i].textContent + " / " + spans[j].textContent);
    }
  }
  return faults;
}"""


def _label_faults(figure):
    """The labels cut off by the edge of their view, and the pairs of labels covering each other."""
    return figure.evaluate(LABEL_FAULTS)


def _labels_cut_off(figure):
    """The texts of the shown labels that do not lie whole inside their view."""
    return [fault.removeprefix("cut off: ") for fault in _label_faults(figure) if fault.startswith("cut off: ")]


#: Each index of one parameter set in turn through the player (``set`` draws it at once), the label faults of
#: each state; then the parameter back at ``back``. One call for a whole sweep.
SWEEP = ("(figure, [name, param, indices, back]) => { const faults = " + LABEL_FAULTS + ";\n"
         "  const player = window.quatbookPlayers[name], found = {};\n"
         "  for (const i of indices) { player.set(param, i); const f = faults(figure); if (f.length) found[i] = f; }\n"
         "  player.set(param, back);\n  return found;\n}")


def _sweep_label_faults(figure, name, param, indices, back):
    """``{index: faults}`` for the states of `param` at `indices` (the other parameters where they are)."""
    return {int(i): faults for i, faults in figure.evaluate(SWEEP, [name, param, list(indices), back]).items()}


@pytest.mark.parametrize("name", _by_page(EXPLORABLES))
def test_explorable_labels_stay_clear_of_each_other_and_inside_the_view(module_page, name):
    """Each parameter through every third value, the others at their defaults: no label covers another, none
    is cut off. The player centred every label above its anchor, so that in the Rodrigues explorable "−q"
    covered the sphere's "turns by 180°" and "θ" covered "n" at the default state, and the gimbal's angles
    its axes' names; a label now steps aside to the nearest clear place (explorable.js, ``placeLabels``)."""
    page = module_page(_rel(name)).page
    figure = _open(page, name)
    ex = _explorable(name)
    for p in ex.parameters:
        _set_by_keyboard(page, figure, p.name, p.default_index)
    found = {}
    for p in ex.parameters:
        indices = sorted({*range(0, len(p.values), 3), p.default_index})
        for i, faults in _sweep_label_faults(figure, name, p.name, indices, p.default_index).items():
            found[p.name, p.values[i]] = faults
    assert found == {}, f"{name}: labels overlapping or cut off at (parameter, value): {found}"


@_on_page("hopf-explore")
def test_hopf_labels_stay_whole_inside_the_view_at_every_base_point(module_page):
    """The fibre's label sits above the fibre's top; for base points whose fibre reaches the view's left
    edge it was cut off (stage 3, polar 120-160 degrees at azimuths 180 and 270): the player keeps each label
    inside the view, and clear of the others."""
    name = "hopf-explore"
    page = module_page(_rel(name)).page
    figure = _open(page, name)
    ex = _explorable(name)
    params = {p.name: p for p in ex.parameters}
    _set_by_keyboard(page, figure, "stage", params["stage"].values.index(3))
    cut = {}
    for i, azimuth in enumerate(params["azimuth"].values):
        if i % 3:
            continue
        _set_by_keyboard(page, figure, "azimuth", i)
        polars = params["polar"].values
        for j, faults in _sweep_label_faults(figure, name, "polar", range(len(polars)),
                                             params["polar"].default_index).items():
            cut[polars[j], azimuth] = faults
    assert cut == {}, f"{name}: labels cut off or overlapping at (polar, azimuth): {cut}"


@pytest.mark.parametrize("name", _by_page(EXPLORABLES))
def test_explorable_never_plays_by_itself_and_prints_its_picture(module_page, name):
    page = module_page(_rel(name)).page
    figure = _open(page, name)
    first = _drawn(page, name)["index"]
    page.wait_for_timeout(1200)
    assert _drawn(page, name)["index"] == first, f"{name} moved without the reader"
    page.emulate_media(media="print")
    try:
        assert figure.locator("img.quatbook-explorable-still").is_visible()
        assert not figure.locator(".quatbook-explorable-stage").is_visible()
        assert not figure.locator(".quatbook-explorable-controls").is_visible()
    finally:
        page.emulate_media(media="screen")


# ---------------------------------------------------------------------- the three of issue 12
def _press_to(page, figure, param, ex, value):
    p = next(p for p in ex.parameters if p.name == param)
    _set_by_keyboard(page, figure, param, p.values.index(float(value)))
    page.wait_for_timeout(300)


@_on_page("gimbal-explore")
def test_gimbal_says_lock_as_beta_reaches_90_and_the_axes_coincide(module_page):
    page = module_page(_rel("gimbal-explore")).page
    figure = _open(page, "gimbal-explore")
    ex = _explorable("gimbal-explore")
    message = figure.locator(".quatbook-explorable-message")
    assert message.get_attribute("aria-live") == "polite"
    _press_to(page, figure, "beta", ex, 75)
    assert "Gimbal lock" not in message.inner_text()
    axis = _drawn(page, "gimbal-explore")["meshes"]["axis-inner"]["bounds"]
    assert max(axis[1] - axis[0], axis[3] - axis[2]) > 0.2  # tilted: not along z
    page.keyboard.press("ArrowRight")  # 75° -> 90°
    page.wait_for_timeout(300)
    assert "Gimbal lock" in message.inner_text()
    drawn = _drawn(page, "gimbal-explore")
    inner, outer = drawn["meshes"]["axis-inner"]["bounds"], drawn["meshes"]["axis-outer"]["bounds"]
    for b in (inner, outer):  # both vertical: thin in x and y, long in z
        assert max(b[1] - b[0], b[3] - b[2]) < 0.05 and b[5] - b[4] > 1.0, b
    a, b_, g = (drawn["values"][k] for k in ("alpha", "beta", "gamma"))
    expected = qb.as_matrix(qb.from_euler("lecture", np.deg2rad([a, b_, g])))
    np.testing.assert_allclose(np.reshape(drawn["meshes"]["body-fuselage"]["matrix"], (3, 4))[:, :3],
                               expected, atol=VALUE_ATOL)


@_on_page("rodrigues-explore")
def test_rodrigues_image_is_q_r_qbar_and_q_is_half_the_angle(module_page):
    from quatbook.scenes import rodrigues

    page = module_page(_rel("rodrigues-explore")).page
    figure = _open(page, "rodrigues-explore")
    ex = _explorable("rodrigues-explore")
    for param, value in (("azimuth", 90), ("polar", 120), ("angle", 255)):
        _press_to(page, figure, param, ex, value)
    drawn = _drawn(page, "rodrigues-explore")
    n = np.array([np.sin(np.deg2rad(120)) * np.cos(np.deg2rad(90)),
                  np.sin(np.deg2rad(120)) * np.sin(np.deg2rad(90)), np.cos(np.deg2rad(120))])
    q = qb.from_axis_angle(n, np.deg2rad(255))
    np.testing.assert_allclose(drawn["data"]["q"], q, atol=VALUE_ATOL)
    np.testing.assert_allclose(drawn["data"]["r_rotated"], qb.rotate(q, rodrigues.EXPLORE_R),
                               atol=VALUE_ATOL)
    assert abs(np.rad2deg(np.arccos(drawn["data"]["q"][0])) - 255 / 2) < 0.05
    assert "θ/2 = 127.5°" in figure.locator(".quatbook-explorable-message").inner_text()


@_on_page("slerp-nlerp-explore")
def test_slerp_nlerp_drawn_states_are_the_numeric_cores(module_page):
    from quatbook.scenes import interpolation

    page = module_page(_rel("slerp-nlerp-explore")).page
    figure = _open(page, "slerp-nlerp-explore")
    ex = _explorable("slerp-nlerp-explore")
    _press_to(page, figure, "angle", ex, 180)
    _press_to(page, figure, "t", ex, 0.3)
    drawn = _drawn(page, "slerp-nlerp-explore")
    q0, q1 = interpolation.explore_keys(180.0)
    np.testing.assert_allclose(drawn["data"]["slerp"], qb.slerp(q0, q1, 0.3), atol=VALUE_ATOL)
    np.testing.assert_allclose(drawn["data"]["nlerp"], qb.nlerp(q0, q1, 0.3), atol=VALUE_ATOL)
    plot = figure.locator('svg[data-plot="angle-vs-t"] [data-series="1"]')
    nlerp_curve = plot.get_attribute("points")
    _press_to(page, figure, "angle", ex, 40)
    assert plot.get_attribute("points") != nlerp_curve  # the NLERP curve follows the angle


# ---------------------------------------------------------------------- "Rotate in 3D" of the static scenes
def _ink_box(pixels):
    ys, xs = np.nonzero((pixels < 235).any(axis=2))
    return xs.min(), xs.max(), ys.min(), ys.max()


@pytest.mark.parametrize("name", _by_page(STATIC_3D))
def test_rotate_in_3d_keeps_the_labels_and_fills_the_frame_like_the_picture(module_page, name):
    page = module_page(_rel(name)).page
    figure = _figure(page, name)
    picture = _pixels(figure.locator("img").screenshot())
    if figure.locator("iframe").is_hidden():
        figure.locator("button").first.click()
    frame = figure.locator("iframe")
    frame.wait_for(state="visible")
    inner = frame.element_handle().content_frame()
    inner.wait_for_function("() => Object.keys(window.quatbookPlayers || {}).length > 0",
                            timeout=READY_TIMEOUT_MS)
    page.wait_for_timeout(800)
    labels = inner.eval_on_selector_all(".quatbook-player-label:not([hidden])",
                                        "els => els.map(e => e.textContent)")
    built = SCENES[name].builder()
    expected = [text for _, text, _, _ in getattr(built, "_quatbook_labels", [])]
    built.close()
    assert sorted(labels) == sorted(expected), f"{name}: labels lost in the 3D view"
    view = _pixels(frame.screenshot())
    x0, x1, y0, y1 = _ink_box(picture)
    v0, v1, w0, w1 = _ink_box(view)
    scale = view.shape[1] / picture.shape[1]
    assert (v1 - v0) >= 0.85 * scale * (x1 - x0), f"{name}: the 3D view is zoomed out"
    figure.locator("button").first.click()  # back to the picture
