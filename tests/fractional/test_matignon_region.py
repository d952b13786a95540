"""The λ-plane regions: principal-sheet poles, region names, the polygons of Fig. 42."""

from __future__ import annotations

import helpers
import numpy as np
import pytest

from pendulab.fractional.matignon import matignon_stable
from pendulab.fractional.matignon_region import (
    REGIONS,
    principal_sheet_poles,
    region_angles,
    region_polygons,
    root_regions,
)
from pendulab.fractional.transfer_function import FractionalTF


def quadratic(angle_deg: float, q: float) -> FractionalTF:
    """1/(λ² - 2cos(angle) λ + 1), λ = s^q: roots e^{±i angle}."""
    c = -2 * np.cos(np.deg2rad(angle_deg))
    return FractionalTF([(1.0, 0.0)], [(1.0, 2 * q), (c, q), (1.0, 0.0)])


@pytest.mark.parametrize(("angle", "q"), [(75.5, 0.7), (100.0, 1.2), (150.0, 1.7), (40.0, 0.5)])
def test_principal_sheet_poles_are_zeros_of_the_denominator(angle, q):
    tf = quadratic(angle, q)
    roots = np.roots(tf.pseudo_polynomial(q))
    poles = principal_sheet_poles(roots, q)
    assert poles.size == 2
    # The denominator evaluated on numpy's principal branch: measured 4e-16.
    denominator = FractionalTF(tf.den, tf.num)(poles)
    assert np.max(np.abs(denominator)) < 2e-15


def test_hyper_damped_roots_have_no_pole_on_the_principal_sheet():
    # q = 0.5, roots at ±144° > qπ = 90°: s = λ² would need |arg s| = 288° > 180°.
    roots = np.roots(quadratic(144.0, 0.5).pseudo_polynomial(0.5))
    assert principal_sheet_poles(roots, 0.5).size == 0
    assert list(root_regions(roots, 0.5)) == ["hyper-damped", "hyper-damped"]


@pytest.mark.parametrize("q", [0.3, 0.5, 0.9, 1.0, 1.2, 1.7])
def test_regions_follow_the_real_part_of_the_pole(q):
    angles = np.linspace(-179.5, 179.5, 360)  # half degrees: no root on a boundary
    roots = np.exp(1j * np.deg2rad(angles)) * 2.0
    regions = root_regions(roots, q)
    assert set(regions) <= set(REGIONS)
    poles = principal_sheet_poles(roots, q)
    physical = regions != "hyper-damped"
    assert poles.size == np.sum(physical)
    # Unstable iff the pole is in the right half-plane, stable iff in the left one.
    np.testing.assert_array_equal(regions[physical] == "unstable", poles.real > 0)
    np.testing.assert_array_equal(regions[physical] == "stable", poles.real < 0)
    verdicts = [matignon_stable(np.poly([r, np.conj(r)]).real, q) for r in roots]
    np.testing.assert_array_equal(verdicts, np.isin(regions, ["stable", "hyper-damped"]))


def test_hyper_damped_roots_do_not_oscillate_and_stable_ones_do():
    t = np.linspace(0.0, 40.0, 401)
    q = 0.5
    hyper = quadratic(160.0, q).impulse_response(t).outputs[1:]
    physical = quadratic(50.0, q).impulse_response(t).outputs[1:]  # s at ±100°
    assert list(root_regions(np.roots(quadratic(50.0, q).pseudo_polynomial(q)), q)) == [
        "stable",
        "stable",
    ]
    assert np.all(hyper > 0)  # monotone relaxation, no sign change
    assert np.sum(np.diff(np.sign(physical)) != 0) >= 3  # a decaying oscillation


def test_boundary_and_origin_are_marginal():
    q = 0.8
    stability, sheet = region_angles(q)
    assert stability == pytest.approx(0.4 * np.pi) and sheet == pytest.approx(0.8 * np.pi)
    assert region_angles(1.5)[1] == np.pi
    regions = root_regions([np.exp(1j * stability), 0.0, -1.0], q)
    assert list(regions) == ["marginal", "marginal", "hyper-damped"]
    assert list(root_regions([-1.0, 1.0], 1.5)) == ["stable", "unstable"]


@pytest.mark.parametrize("q", [0.5, 1.0, 1.5])
def test_region_polygons_tile_the_disc(q):
    polygons = region_polygons(q, radius=2.0, points=33)
    assert (len(polygons["hyper-damped"]) == 1) is (q < 1)
    for wedges in polygons.values():
        for vertices in wedges:
            assert vertices[0] == 0 and vertices[-1] == 0 and vertices.size == 35
            np.testing.assert_allclose(np.abs(vertices[1:-1]), 2.0)
    (unstable,) = polygons["unstable"]
    assert np.max(np.abs(np.angle(unstable[1:-1]))) == pytest.approx(q * np.pi / 2)

    # The wedges' angular spans add up to the whole disc, 2π (shoelace areas).
    def area(z):
        return 0.5 * abs(np.sum(z.real * np.roll(z.imag, -1) - np.roll(z.real, -1) * z.imag))

    total = sum(area(z) for wedges in polygons.values() for z in wedges)
    # 32 chords per wedge instead of arcs: measured 0.09 % to 0.27 % below π r²
    assert total == pytest.approx(np.pi * 4.0, rel=0.008)
    # A root inside each wedge is classified as that wedge's region.
    for region, wedges in polygons.items():
        for vertices in wedges:
            middle = 0.5 * vertices[vertices.size // 2]
            assert root_regions([middle], q)[0] == region


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: region_angles(2.0), r"in \(0, 2\)"),
        (lambda: root_regions([np.nan], 0.5), "finite"),
        (lambda: principal_sheet_poles([1.0], -0.5), r"in \(0, 2\)"),
        (lambda: region_polygons(0.5, radius=0.0), "radius"),
        (lambda: region_polygons(0.5, points=1), "points"),
        (lambda: region_angles("q"), "number"),
    ],
)
def test_bad_input_raises_one_line(call, match):
    with pytest.raises(ValueError, match=match) as error:
        call()
    assert helpers.one_line(str(error.value))
